# Issue 15: AHA with and without the lane prior (planner.aha.lane_cost, 2 s, chosen on seeds 1-2 at 200 vehicles)
# on kiva_33x46 in unit time, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning).
#   highways sweep scenarios/warehouse/kiva_lane_prior_sweep.yaml --out assets/results/warehouse/lane_prior --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000}
sweep:
  planner: [aha]
  planner.aha.lane_cost: [0, 2]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner.aha.lane_cost]
