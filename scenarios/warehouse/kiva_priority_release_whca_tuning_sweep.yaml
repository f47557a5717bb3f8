# Issue 15 item 1 (session 9): stall priority release (planner.whca.priority_release, s; 0 = off, the setting) on
# WHCA* (priority_max 16), kiva_33x46 in unit time, 200 / 300 vehicles, 1000 s, TUNING seeds 1-3. Result: level with
# off within the spread, not enabled (docs/warehouse.md, "Joint re-plan of a stall group, and priority release").
# (The committed results ran 2 only; the rows with 0 are the group_replan=0 rows of
# assets/results/warehouse/group_replan_tuning_whca, the same plans.)
#   nice -n 10 highways sweep scenarios/warehouse/kiva_priority_release_whca_tuning_sweep.yaml --out DIR --jobs 2
base: kiva_33x46_unit_time.yaml
set: {duration: 1000, planner.name: whca}
sweep:
  planner.whca.priority_release: [0, 2]
  vehicles: [200, 300]
  seed: [1, 2, 3]
