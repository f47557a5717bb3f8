# kiva_33x46 in unit-time mode: every cell move takes 1/v_max = 1 s and every 90-degree turn 1 s, no acceleration
# phases (ideal backend only), so missions per second equal the literature's tasks per timestep.
map:
  warehouse: {shelf_rows: 8, blocks: 3, block_length: 10, home_pairs: 2}
missions: {targets: endpoints, starts: free}
vehicles: {count: 100}
limits: {v_max: 1, accel: inf}
dynamics: ideal
planner:
  name: whca
  aha: {lane_cost: 3, lane_cost_rows: 0, priority_max: 2, congestion: {enabled: true, c_max: 3}}   # with --planner aha: the lane prior on the cross-aisles and columns only; stall priority for 2 vehicles at a time; congestion avoidance (paper Sec. 4.5), c_max 3 s (docs/warehouse.md)
  whca: {window: 30, period: 0, priority_max: 16, congestion: {enabled: true, c_max: 3}}   # stall priority for 16 vehicles at a time; congestion avoidance, c_max 3 s (tuned on seeds 1-10 in session 16 among off / 1 / 2 / 3 / 4 s; docs/warehouse.md)
seed: 1
duration: 200
