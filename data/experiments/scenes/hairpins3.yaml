# hairpins3: the minimum-angle experiment's second scene (issue 5, experiment 2), where the
# shortest paths turn sharply. Two thin walls on 540 x 540; a0 and a1 must turn round a wall's
# end (a hairpin: the shortest raw path bends by almost 180 degrees there), a2 runs from the
# top left to the bottom right in an S round both ends, past the other two.
#   +-------------------+
#   | a2    |   a1 <-   |      wall 1: x in [178, 182], y in [0, 400]
#   |   |   |     |     |      wall 2: x in [358, 362], y in [140, 540]
#   | a0 -> |     a2    |
#   +-------------------+
map:
  bounds: [[0, 0], [540, 540]]
  obstacles:
    - {min: [178, 0], max: [182, 400]}
    - {min: [358, 140], max: [362, 540]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [90, 60], goal: [270, 60]}
  - {name: a1, start: [450, 480], goal: [270, 480]}
  - {name: a2, start: [90, 480], goal: [450, 60]}
