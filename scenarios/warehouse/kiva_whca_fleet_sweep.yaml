# Issue 15 item 2: WHCA* with the Kiva scenarios' stall priority for 16 vehicles at a time (planner.whca.priority_max 16) on
# kiva_33x46 in unit time against fleet size, 50 ... 400 vehicles, 1000 s, seeds 11-13 (never used for tuning).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_whca_fleet_sweep.yaml --out assets/results/warehouse/whca_fleet --jobs 1
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: whca}
sweep:
  vehicles: [50, 100, 150, 200, 250, 300, 350, 400]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [planner]
