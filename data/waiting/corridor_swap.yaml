# corridor_swap: two disks (r = 5) swap ends through a one-lane corridor 12 wide
# and 40 long (x in [50, 90], y in [24, 36]) between two open rooms. The bodies
# cannot pass each other inside it, so one has to wait in its room (or step
# aside there) until the other is through.
map:
  bounds: [[0, 0], [140, 60]]
  obstacles:
    - {min: [50, 0], max: [90, 24]}
    - {min: [50, 36], max: [90, 60]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [20, 30], goal: [120, 30]}
  - {name: a1, start: [120, 30], goal: [20, 30]}
