# door_crossing: two rooms separated by a wall 4 thick with a single door 12
# wide (y in [24, 36]); a0 goes from the left room to the right one and a1 the
# other way, both through the door, which fits one body (r = 5) at a time.
map:
  bounds: [[0, 0], [100, 60]]
  obstacles:
    - {min: [48, 0], max: [52, 24]}
    - {min: [48, 36], max: [52, 60]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [30, 40], goal: [70, 20]}
  - {name: a1, start: [70, 40], goal: [30, 20]}
