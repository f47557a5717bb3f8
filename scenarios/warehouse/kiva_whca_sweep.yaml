# Issue 15: WHCA* with stall priority on kiva_33x46 in unit time, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13,
# measured beside kiva_lane_prior_sweep.yaml (same binary, the route-length stall detector).
#   highways sweep scenarios/warehouse/kiva_whca_sweep.yaml --out assets/results/warehouse/whca --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner: {name: whca}}
sweep:
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
