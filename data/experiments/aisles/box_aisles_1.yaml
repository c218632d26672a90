# 8 box robots (12 x 6, heading along the path) swap sides through two aisles
# 16 wide between three shelves.
# Starts and goals on the aisles' and shelves' middle lines, two per row
# inside the rows' ends (data/experiments/README.md, sections 21-22).
map:
  bounds: [[0, 0], [300, 92]]
  obstacles:
    - {min: [100, 0], max: [200, 20]}
    - {min: [100, 36], max: [200, 56]}
    - {min: [100, 72], max: [200, 92]}
defaults: {speed: 1, shape: {type: box, size: [12, 6]}}
agents:
  - {name: l0, start: [20, 15], goal: [280, 15]}
  - {name: l1, start: [20, 46], goal: [280, 46]}
  - {name: l2, start: [20, 77], goal: [280, 77]}
  - {name: l3, start: [50, 46], goal: [250, 46]}
  - {name: r0, start: [280, 30], goal: [20, 30]}
  - {name: r1, start: [280, 62], goal: [20, 62]}
  - {name: r2, start: [250, 15], goal: [50, 15]}
  - {name: r3, start: [250, 77], goal: [50, 77]}
