# A libMultiRobotPlanning grid instance, 6 x 3 cells, y up: the cell [x, y] of
# an obstacle or a start is the square [x, x+1] x [y, y+1] of the scenario.
map:
  dimensions: [6, 3]
  obstacles:
    - [1, 1]
    - [2, 1]
    - [4, 1]
    - !!python/tuple [5, 2]
agents:
  - name: agent0
    start: [0, 0]
    goal: [5, 0]
  - name: agent1
    start: [0, 2]
    goal: [3, 0]
