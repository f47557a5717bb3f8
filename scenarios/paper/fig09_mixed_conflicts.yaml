# Paper Fig. 9: four vehicles with head-on and head-to-side conflicts. 0 and 1 meet head-on in row 8; 2 and 3
# cross row 8 northwards and southwards. AHA detours to avoid the head-on meeting and waits for side conflicts.
grid: {size: 20, wrap: true}
vehicles:
  list:
    - {start: [3, 8], heading: H, targets: [[11, 8]]}   # 0: east along row 8
    - {start: [12, 8], heading: H, targets: [[4, 8]]}   # 1: west along row 8 (head-on with 0)
    - {start: [6, 4], heading: V, targets: [[6, 12]]}   # 2: north across row 8
    - {start: [9, 12], heading: V, targets: [[9, 4]]}   # 3: south across row 8
planner:
  name: aha
  replan_after: 3
seed: 1
duration: 60
