# Paper Fig. 8: four vehicles in a 2x2 block, each blocking the way of its counter-clockwise neighbour
# (0 wants 1's cell, 1 wants 2's, 2 wants 3's, 3 wants 0's). A plain shortest-path planner deadlocks for good;
# AHA resolves it by timing (backing off one cell and waiting), RBA/FHA by detours.
grid: {size: 16, wrap: true}
vehicles:
  list:
    - {start: [6, 6], heading: H, targets: [[10, 6]]}   # 0: east, through 1's cell
    - {start: [7, 6], heading: V, targets: [[7, 10]]}   # 1: north, through 2's cell
    - {start: [7, 7], heading: H, targets: [[3, 7]]}    # 2: west, through 3's cell
    - {start: [6, 7], heading: V, targets: [[6, 3]]}    # 3: south, through 0's cell
planner:
  name: aha
  replan_after: 3
seed: 1
duration: 60
