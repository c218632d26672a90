status: timeout
message: node budget exhausted
statistics: {runtime_s: 5, high_level_expanded: 100}
settings: {time_limit: 5}
schedule: {}
