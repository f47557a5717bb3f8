# Issue 15: stall priority for 2 vehicles at a time (planner.aha.priority_max: 2, the Kiva scenarios' setting) against
# 4 (the default, the setting before), AHA on kiva_33x46 in unit time, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13
# (never used for tuning; chosen on 1-5).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_priority_max_sweep.yaml --out assets/results/warehouse/priority_max --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: aha}
sweep:
  planner.aha.priority_max: [2, 4]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner.aha.priority_max]
