# Issue 15 item 1, final table (session 12): AHA and WHCA* as the Kiva scenarios set them (stall priority with chain
# pushes; AHA's columns-only lane prior, priority_max 2; WHCA* priority_max 16) on kiva_33x46 in unit time,
# 100 / 200 / 300 vehicles, 1000 s, seeds 11-13 (never used for tuning). Adds the longest wait without progress
# (no_progress_max_s) to tell locks from queues.
#   nice -n 10 highways sweep scenarios/warehouse/kiva_final_unit_time_sweep.yaml --out assets/results/warehouse/final_unit_time --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000}
sweep:
  planner: [aha, whca]
  vehicles: [100, 200, 300]
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [throughput, throughput_window, stalls_open, stalls_open_window, no_progress_max_s, mission_time_max_s, missions_by_vehicle.min, plan_time_mean_us]
  series: [sweep.planner]
