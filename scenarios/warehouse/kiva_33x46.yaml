# The classic 33x46 Kiva warehouse floor of the lifelong MAPF literature: 8 rows of three 10-cell shelf blocks,
# endpoints on both long sides of every block (480), one-cell aisles, home-station columns on both sides (192).
# Targets are endpoints; starts are random free cells (200 vehicles do not fit on the 192 home cells).
map:
  warehouse: {shelf_rows: 8, blocks: 3, block_length: 10, home_pairs: 2}
missions: {targets: endpoints, starts: free}
vehicles: {count: 100}
planner:
  name: aha
  aha: {lane_cost: 3, lane_cost_rows: 0, priority_max: 2, congestion: {enabled: true, c_max: 3}}   # lane prior: +3 s per N/S move against the lanes FHA uses here; aisles (rows) two-way; stall priority for 2 vehicles at a time; congestion avoidance, c_max 3 s (docs/warehouse.md)
  whca: {window: 30, period: 0, priority_max: 16, congestion: {enabled: true, c_max: 3}}   # stall priority for 16 vehicles at a time; congestion avoidance, c_max 3 s (chosen in unit time, checked against off on the ideal backend, seeds 1-5, session 16; docs/warehouse.md)
seed: 1
duration: 200
