# Issue 15: WHCA* with priority_mission_after 150 s (chosen on tuning seeds 1-3, docs/warehouse.md) in full dynamics
# on both backends, 100 / 200 / 300 vehicles, 1000 s, final seeds 11-13; the runs with it off are the final table's
# (assets/results/warehouse/final_dynamics), same seeds. kiva_33x46.yaml runs on box2d unless dynamics is set.
#   nice -n 10 highways sweep scenarios/warehouse/kiva_whca_mission_priority_dynamics_sweep.yaml --out assets/results/warehouse/whca_mission_priority_dynamics --jobs 2
base: kiva_33x46.yaml
set: {duration: 1000, planner.name: whca}
sweep:
  dynamics: [ideal, box2d]
  planner.whca.priority_mission_after: [150]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, no_progress_max_s, mission_time_max_s, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.dynamics]
