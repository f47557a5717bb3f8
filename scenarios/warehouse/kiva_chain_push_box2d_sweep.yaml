# Issue 15 item 1 with full dynamics on the Box2D backend: AHA (lane prior 2 s) and WHCA* with stall priority and
# chain pushes on kiva_33x46, 100 / 200 / 300 vehicles, 1000 s, final seed 11 only (machine time).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_chain_push_box2d_sweep.yaml --out assets/results/warehouse/chain_push_box2d --jobs 1
base: kiva_33x46.yaml
set: {duration: 1000, dynamics: box2d}
sweep:
  planner: [aha, whca]
  vehicles: [100, 200, 300]
  seed: [11]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
