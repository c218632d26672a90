agents:
  - start: [10, 10, 0]
    name: agent0
    goal: [40, 20, -1.57]
  - start: [30, 48, 1.57]
    name: agent1
    goal: [5, 30, 3.14]
map:
  dimensions: [50, 50]
  obstacles:
    - [25.5, 25.25]
    - [-1, -1]
