# Bad input for test/core/formats/test_scenario_io.cpp: the first agent starts inside
# the obstacle; the loader must point at the start on line 9.
map:
  bounds: [[0, 0], [540, 540]]
  obstacles:
    - {min: [100, 120], max: [140, 300]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [120, 200], goal: [500, 500]}
