# Paper Fig. 6: two vehicles meet head-on in one row; each is the other's way to its target.
# With the myopic planner they stall, re-plan around each other's current cell the same way, and meet again.
grid: {size: 16, wrap: true}
vehicles:
  list:
    - {start: [4, 8], heading: H, targets: [[11, 8]]}    # red: drives east
    - {start: [11, 8], heading: H, targets: [[4, 8]]}    # orange: drives west
planner:
  name: myopic
  replan_after: 3
  myopic: {delta: 6}
seed: 1
duration: 60
