# Issue 15 item 1 (session 9): the joint windowed re-plan of a stall group (planner.whca.group_replan) on WHCA*
# (priority_max 16, the scenario's), kiva_33x46 in unit time, 200 / 300 vehicles, 1000 s, TUNING seeds 1-3.
# Result: worse than off, not enabled (docs/warehouse.md, "Joint re-plan of a stall group, and priority release").
#   nice -n 10 highways sweep scenarios/warehouse/kiva_group_replan_whca_tuning_sweep.yaml --out assets/results/warehouse/group_replan_tuning_whca --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: whca}
sweep:
  planner.whca.group_replan: [0, 1]
  vehicles: [200, 300]
  seed: [1, 2, 3]
