# swap2_among_obstacles: the radius experiment's scene (issue 5, experiment 3).
# Two agents exchange start and goal along the middle line of a 240 x 120 map:
# each one's start is the other's goal, so their straight paths meet head on at
# the centre. Two blocks narrow the middle to a passage 50 wide (y in [35, 85]):
#   +-----------[###]-----------+
#   | a0 ->                <- a1|
#   +-----------[###]-----------+
# tools/experiments/radius_sweep.sh copies this file with `radius` set to 1..10.
map:
  bounds: [[0, 0], [240, 120]]
  obstacles:
    - {min: [100, 0], max: [140, 35]}
    - {min: [100, 85], max: [140, 120]}
    - {min: [40, 15], max: [60, 30]}
    - {min: [180, 90], max: [200, 105]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [20, 60], goal: [220, 60]}
  - {name: a1, start: [220, 60], goal: [20, 60]}
