# Issue 15: AHA with stall priority for 2 vehicles at a time (the Kiva scenarios' setting) in full dynamics, ideal
# backend, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (the rows with 4 are those of kiva_column_lanes_dynamics_sweep).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_priority_max_dynamics_sweep.yaml --out assets/results/warehouse/priority_max_dynamics --jobs 2
base: kiva_33x46.yaml
set: {duration: 1000, planner.name: aha, dynamics: ideal}
sweep:
  planner.aha.priority_max: [2]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner.aha.priority_max]
