# Issue 15: AHA's lane prior on the columns only (lane_cost 3, lane_cost_rows 0: aisles two-way, the Kiva scenarios'
# setting) against rows and columns (lane_cost 2, lane_cost_rows -1 = lane_cost: the earlier setting), 2 x 2, on
# kiva_33x46 with full dynamics (ideal backend), 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning; chosen on 1-5).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_column_lanes_dynamics_sweep.yaml --out assets/results/warehouse/column_lanes_dynamics --jobs 1
base: kiva_33x46.yaml
set: {duration: 1000, planner.name: aha, dynamics: ideal}
sweep:
  planner.aha.lane_cost: [2, 3]
  planner.aha.lane_cost_rows: [-1, 0]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner.aha.lane_cost, sweep.planner.aha.lane_cost_rows]
