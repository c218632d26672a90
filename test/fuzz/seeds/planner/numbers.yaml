seed: 7
time_limit: 5
node_limit: 1000
eta_max: 3000
eta_min: 500
min_angle: 30
goal_bias: 0.1
s_schedule: [0, 0.5, 1]
