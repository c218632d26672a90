map:
  bounds: [[0, 0], [60, 40]]
  obstacles:
    - {type: circle, center: [30, 20], radius: 3}
defaults: {speed: 1, kinematics: {type: car, turning_radius: 4}}
agents:
  - {name: c0, start: [5, 5, 0], goal: [50, 30, 90], shape: {type: polygon, vertices: [[2, -1], [2, 1], [-1, 1], [-1, -1]]}, kinematics: {type: car, turning_radius: 3, reverse: true}}
  - {name: c1, start: [5, 30, -90], goal: [50, 8], radius: 1}
  - {name: d, start: [30, 35], goal: [30, 5], radius: 1, kinematics: {type: holonomic}}
