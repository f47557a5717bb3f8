# Issue 15: WHCA* with stall priority for 16 vehicles at a time (planner.whca.priority_max: 16, the Kiva scenarios'
# setting) against 4 (the default, the setting before), kiva_33x46 in unit time, 100 / 200 / 300 vehicles, 1000 s,
# seeds 11-13 (never used for tuning; chosen on 1-3).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_whca_priority_max_sweep.yaml --out assets/results/warehouse/whca_priority_max --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: whca}
sweep:
  planner.whca.priority_max: [16, 4]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner.whca.priority_max]
