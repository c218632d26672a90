# room4x4_obstacle_4: four agents swap opposite corners of a 4 x 4 room with a 2 x 1 obstacle.
# The 4 x 4 grid of the paper's comparison with SMT-CBS, as a continuous room:
# bounds [[0, 0], [4, 4]] of unit cells, agents at cell centres with radius
# sqrt(2)/4 (a quarter of a cell's diagonal; 0.3535533905932738 is the double
# nearest to it), speed 1.
# A 2 x 1 obstacle fills the two middle cells of the second row (x in [1, 3],
# y in [1, 2]); the corner agents get round it through the free outer columns.
map:
  bounds: [[0, 0], [4, 4]]
  obstacles:
    - {min: [1, 1], max: [3, 2]}
defaults: {radius: 0.3535533905932738, speed: 1}
agents:
  - {name: a0, start: [0.5, 0.5], goal: [3.5, 3.5]}
  - {name: a1, start: [3.5, 3.5], goal: [0.5, 0.5]}
  - {name: a2, start: [0.5, 3.5], goal: [3.5, 0.5]}
  - {name: a3, start: [3.5, 0.5], goal: [0.5, 3.5]}
