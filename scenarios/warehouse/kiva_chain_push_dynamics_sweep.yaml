# Issue 15 item 1 with full dynamics: AHA (lane prior 2 s) and WHCA* with stall priority and chain pushes on
# kiva_33x46, ideal backend, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning or diagnosis).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_chain_push_dynamics_sweep.yaml --out assets/results/warehouse/chain_push_dynamics --jobs 1
base: kiva_33x46.yaml
set: {duration: 1000, dynamics: ideal}
sweep:
  planner: [aha, whca]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
