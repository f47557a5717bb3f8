# Issue 15 items 2 and 5: AHA and WHCA* with stall priority (planner.NAME.priority_after, default 10 s) on kiva_33x46
# in unit time, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning); the subset of
# kiva_unit_time_sweep.yaml re-run after stall priority landed (docs/warehouse.md, "Warehouse sweep").
#   highways sweep scenarios/warehouse/kiva_stall_priority_sweep.yaml --out assets/results/warehouse/unit_time_stall_priority --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000}
sweep:
  planner: [aha, whca]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
