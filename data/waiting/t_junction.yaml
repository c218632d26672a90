# t_junction: a one-lane corridor (12 wide, y in [44, 56]) runs across the map,
# with a one-lane branch (x in [54, 66]) down from its middle. a0 drives from
# the left end to the right end; a1 from the right end down the branch. They
# meet in the right half of the corridor, where neither can pass: a0 has to let
# a1 turn into the branch first.
map:
  bounds: [[0, 0], [120, 56]]
  obstacles:
    - {min: [0, 0], max: [54, 44]}
    - {min: [66, 0], max: [120, 44]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [6, 50], goal: [114, 50]}
  - {name: a1, start: [112, 50], goal: [60, 6]}
