# 2 vehicle counts x 2 seeds = 4 short runs (used by tests/app/sweep_parallel_test.cpp).
base: tiny.yaml
set: {duration: 15}
sweep:
  vehicles: [4, 8]
  seed: [1, 2]
