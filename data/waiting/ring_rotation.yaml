# ring_rotation: a square ring corridor 12 wide (one lane for r = 5) around a
# block [12, 68] x [12, 68]. Three agents stand in a row in its bottom lane and
# rotate: a0 and a1 each move one place right, a2 from the right end to the
# left end. a2 cannot pass the others in the lane (and they park in its way),
# so it goes round the ring, and a1 cannot move into a2's place before a2 has
# left it.
map:
  bounds: [[0, 0], [80, 80]]
  obstacles:
    - {min: [12, 12], max: [68, 68]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [20, 6], goal: [40, 6]}
  - {name: a1, start: [40, 6], goal: [60, 6]}
  - {name: a2, start: [60, 6], goal: [20, 6]}
