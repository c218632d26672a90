status: solved
message: "all agents planned"
statistics:
  sum_of_costs: 12.5
  makespan: 7.25
  flowtime: 12.5
  sum_of_lengths: 11
  total_wait: 1.5
  runtime_s: 0.01
  seed: 3
  high_level_expanded: 2
  cost_curve: [[0.5, 13], [1, 12.5]]
settings:
  eta_max: 5000
  at_goal: park
  s_schedule: [0, 0.5]
schedule:
  a0:
    - {x: 1, y: 1, t: 0}
    - {x: 1, y: 1, t: 1.5}
    - {x: 6, y: 1, t: 6.5}
  "b 1":
    - {x: 9, y: 9, t: 0, theta: 0}
    - {x: 9, y: 4, t: 5, theta: -1.5707963267948966}
splines:
  a0:
    degree: 3
    knots: [0, 0, 0, 0, 1, 1, 1, 1]
    control_points: [[1, 1], [2, 1], [4, 1], [6, 1]]
raw_paths:
  a0: [[1, 1], [6, 1]]
  "b 1": [[9, 9], [9, 4]]
