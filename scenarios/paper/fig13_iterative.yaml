# Paper Fig. 13: vehicle 0 has two equally short paths (8 cells east or 8 cells west round the 16-torus) and
# plans first; vehicle 1 crosses the one it picks by default. In one pass, 1 has to wait for 0 mid-way; with
# iterative planning (iterative.rounds: 2) 0 sees the crossing in the second round and takes its other path.
grid: {size: 16, wrap: true}
vehicles:
  list:
    - {start: [4, 8], heading: H, targets: [[12, 8]]}   # 0: two equal ways round
    - {start: [8, 5], heading: V, targets: [[8, 11]]}   # 1: crosses row 8 at column 8
planner:
  name: aha
  replan_after: 3
  iterative: {rounds: 2}
seed: 1
duration: 40
