# 3 planners x 2 backends x 2 seeds = 12 short runs with faults (used by tests/app/sweep_parallel_test.cpp:
# results.csv must be the same with --jobs 1 and --jobs 2, timing columns aside).
base: tiny.yaml
set:
  duration: 12
  vehicles: {count: 10}
  faults: {random_failures: {rate: 0.05, duration: 1}, hub_delay_rounds: 1, lost_grant: 0.1, lost_release: 0.1}
sweep:
  planner: [astar, aha, whca]
  dynamics: [ideal, box2d]
  seed: [1, 2]
