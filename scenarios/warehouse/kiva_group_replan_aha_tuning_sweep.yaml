# Issue 15 item 1 (session 9): the joint windowed re-plan of a stall group (planner.aha.group_replan) on AHA,
# kiva_33x46 in unit time, 200 / 300 vehicles, 1000 s, TUNING seeds 1-5. Result: worse than off, not enabled
# (docs/warehouse.md, "Joint re-plan of a stall group, and priority release").
#   nice -n 10 highways sweep scenarios/warehouse/kiva_group_replan_aha_tuning_sweep.yaml --out assets/results/warehouse/group_replan_tuning_aha --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: aha}
sweep:
  planner.aha.group_replan: [0, 1]
  vehicles: [200, 300]
  seed: [1, 2, 3, 4, 5]
