# Issue 15: AHA with and without the lane prior (planner.aha.lane_cost 2 s) on kiva_33x46 with full dynamics, the
# ideal backend, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning). The Box2D backend was run
# for lane_cost 2 on seed 11 only (machine time): add box2d to the dynamics list for the full grid.
#   highways sweep scenarios/warehouse/kiva_lane_prior_dynamics_sweep.yaml --out assets/results/warehouse/lane_prior_dynamics --jobs 2
base: kiva_33x46.yaml
set: {duration: 1000, planner: {name: aha}}
sweep:
  dynamics: [ideal]
  planner.aha.lane_cost: [0, 2]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.dynamics, sweep.planner.aha.lane_cost]
