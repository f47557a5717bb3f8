# Paper Fig. 7: the head-on meeting of Fig. 6 with RBA (resolved after a head-on stop) and AHA (the second
# planner detours in advance). Run with --planner rba or --planner aha.
grid: {size: 16, wrap: true}
vehicles:
  list:
    - {start: [4, 8], heading: H, targets: [[11, 8]]}    # red: drives east
    - {start: [11, 8], heading: H, targets: [[4, 8]]}    # orange: drives west
planner:
  name: aha
  replan_after: 3
  myopic: {delta: 6}
seed: 1
duration: 60
