# Issue 15 item 1: AHA (lane prior 2 s) and WHCA* with stall priority and chain pushes (docs/warehouse.md, "Stalls")
# on kiva_33x46 in unit time, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning or diagnosis).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_chain_push_sweep.yaml --out assets/results/warehouse/chain_push --jobs 1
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
