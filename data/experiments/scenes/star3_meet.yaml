# star3_meet: the eta_max and minimum-angle experiments' scene (issue 5, experiments 1-2).
# Three agents on a circle of radius 220 about the centre (270, 270) of a 540 x 540 map,
# 60 degrees apart, each heading for the opposite point: the three straight lines meet at
# the centre, and each agent reaches it at t = 220, so the shortest plans collide there and
# the high level must separate them. Six 40 x 40 squares sit between the lines, 120 from the
# centre (clear of every straight line by more than 30), so detours are not free.
map:
  bounds: [[0, 0], [540, 540]]
  obstacles:
    - {min: [370, 250], max: [410, 290]}
    - {min: [310, 353.92], max: [350, 393.92]}
    - {min: [190, 353.92], max: [230, 393.92]}
    - {min: [130, 250], max: [170, 290]}
    - {min: [190, 146.08], max: [230, 186.08]}
    - {min: [310, 146.08], max: [350, 186.08]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [270, 490], goal: [270, 50]}
  - {name: a1, start: [79.47, 160], goal: [460.53, 380]}
  - {name: a2, start: [460.53, 160], goal: [79.47, 380]}
