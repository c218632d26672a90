# Bad input for test/core/formats/test_scenario_io.cpp: the second agent misspells
# `speed` as `sped`; the loader must name it and suggest the right key.
map:
  bounds: [[0, 0], [540, 540]]
  obstacles:
    - {min: [100, 120], max: [140, 300]}
defaults: {radius: 5}
agents:
  - {name: a0, start: [20, 20], goal: [500, 500], speed: 1}
  - {name: a1, start: [500, 20], goal: [20, 500], sped: 1}
