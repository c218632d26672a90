# 8 box robots (12 x 6, heading along the path) swap sides through two aisles
# 16 wide between three shelves.
# Each agent's start and goal on one of four rows, four per side of the
# shelves (data/experiments/README.md, sections 21-22).
map:
  bounds: [[0, 0], [300, 92]]
  obstacles:
    - {min: [100, 0], max: [200, 20]}
    - {min: [100, 36], max: [200, 56]}
    - {min: [100, 72], max: [200, 92]}
defaults: {speed: 1, shape: {type: box, size: [12, 6]}}
agents:
  - {name: l0, start: [20, 10], goal: [280, 10]}
  - {name: l1, start: [20, 35], goal: [280, 35]}
  - {name: l2, start: [20, 57], goal: [280, 57]}
  - {name: l3, start: [20, 82], goal: [280, 82]}
  - {name: r0, start: [250, 10], goal: [50, 10]}
  - {name: r1, start: [250, 35], goal: [50, 35]}
  - {name: r2, start: [250, 57], goal: [50, 57]}
  - {name: r3, start: [250, 82], goal: [50, 82]}
