# pillars: four robots cross a hall of round pillars and slanted walls.
# Two disks swap places west-east and a box robot (heading: tangent) drives
# south to north through the middle, where a round pillar stands; a triangle
# and a slanted wall (convex polygons) narrow the way on either side, and a box
# sits in a corner. Every obstacle is exact: the planner, the validator, the
# guide and the lower bound see the circles and polygons as they are.
map:
  bounds: [[0, 0], [200, 200]]
  obstacles:
    - {type: circle, center: [100, 100], radius: 18}
    - {type: circle, center: [55, 140], radius: 10}
    - {type: circle, center: [150, 60], radius: 12}
    - {type: polygon, vertices: [[40, 40], [80, 45], [50, 75]]}
    - {type: polygon, vertices: [[130, 120], [175, 150], [168, 160], [123, 130]]}
    - {min: [170, 10], max: [190, 30]}
defaults: {speed: 1, radius: 6}
agents:
  - {name: w, start: [15, 100], goal: [185, 100]}
  - {name: e, start: [185, 100], goal: [15, 100], radius: 5}
  - {name: n, start: [100, 15], goal: [100, 185], shape: {type: box, size: [14, 6]}}
  - {name: s, start: [20, 180], goal: [165, 42]}
