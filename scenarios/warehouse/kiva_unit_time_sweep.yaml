# Issue 15 item 5: throughput against fleet size on kiva_33x46 in unit-time mode (1 cell/s, 1 s per 90-degree
# turn), every planner, 50..400 vehicles, 1000 s, seeds 11-13 (never used for tuning). Targets are endpoints.
#   highways sweep scenarios/warehouse/kiva_unit_time_sweep.yaml --out assets/results/warehouse/unit_time --jobs 2
# (scenarios/warehouse/warehouse_sweeps.sh runs both and writes the tables of docs/warehouse.md)
base: kiva_33x46_unit_time.yaml
set: {duration: 1000}
sweep:
  planner: [astar, myopic, rba, fha, whca, aha]
  vehicles: {from: 50, to: 400, step: 50}
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
