# Two tugs and a dead-end bay 2.8 wide, far narrower than the turn of a car
# (turning radius 3). Tug a is parked nose-in at the end of the bay; tug b must
# park there. With reverse, a backs out of the bay and lets b in; forward
# only, a can never leave (the planners report no plan, never an invalid one).
map:
  bounds: [[0, 0], [30, 14]]
  obstacles:
    - {type: box, min: [0, 0], max: [8, 5.6]}
    - {type: box, min: [0, 8.4], max: [8, 14]}
defaults:
  shape: {type: polygon, vertices: [[2, -1], [2, 1], [-1, 1], [-1, -1]]}
  kinematics: {type: car, turning_radius: 3, reverse: true}
  speed: 1
agents:
  - {name: a, start: [2.5, 7, 180], goal: [24, 3, 0]}
  - {name: b, start: [24, 11, 180], goal: [3.5, 7, 180]}
