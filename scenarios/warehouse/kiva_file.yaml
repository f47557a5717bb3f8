# The same 33x46 floor read from an RHCR Kiva map file (kiva_33x46.map, relative to this file), robots starting
# on the home cells ('r').
map: {file: kiva_33x46.map}
missions: {targets: endpoints, starts: homes}
vehicles: {count: 60}
planner: {name: aha, aha: {lane_cost: 3, lane_cost_rows: 0, priority_max: 2}}   # lane prior on the columns, stall priority for 2 at a time (docs/warehouse.md)
seed: 1
duration: 100
