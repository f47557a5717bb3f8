# Issue 15 item 1, final table (session 12), full dynamics on both backends: AHA and WHCA* as the Kiva scenarios set
# them on kiva_33x46, 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning).
#   nice -n 10 highways sweep scenarios/warehouse/kiva_final_dynamics_sweep.yaml --out assets/results/warehouse/final_dynamics --jobs 2
base: kiva_33x46.yaml
set: {duration: 1000}
sweep:
  dynamics: [ideal, box2d]
  planner: [aha, whca]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, stalls_open_window, no_progress_max_s, mission_time_max_s, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.dynamics, sweep.planner]
