# Issue 15 item 1 (session 9): stall priority release (planner.aha.priority_release, s; 0 = off, the setting) on AHA,
# kiva_33x46 in unit time, 200 / 300 vehicles, 1000 s, TUNING seeds 1-5. Result: worse than off, not enabled
# (docs/warehouse.md, "Joint re-plan of a stall group, and priority release").
#   nice -n 10 highways sweep scenarios/warehouse/kiva_priority_release_tuning_sweep.yaml --out assets/results/warehouse/priority_release_tuning --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: aha}
sweep:
  planner.aha.priority_release: [0, 2, 5]
  vehicles: [200, 300]
  seed: [1, 2, 3, 4, 5]
