{seed: 1, lns_neighbourhood: 4, lns_iterations: 10, spline_degree: 3, samples_per_unit: 2}
