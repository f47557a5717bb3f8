# Issue 15 item 5, full dynamics: kiva_33x46 with the default acceleration limits (ideal backend), the planners
# that deliver on this floor (and rba), 100..300 vehicles, 1000 s, seeds 11-13 (never used for tuning). Targets are endpoints.
#   highways sweep scenarios/warehouse/kiva_dynamics_sweep.yaml --out assets/results/warehouse/dynamics --jobs 2
base: kiva_33x46.yaml
set: {duration: 1000, dynamics: ideal}
sweep:
  planner: [rba, fha, whca, aha]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
