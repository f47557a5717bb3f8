#pragma once
/// \file Stall detector (`monitor.stall_after`): groups of neighbouring vehicles that have not got closer to their
/// targets for a while, reported as StallEvents in `w.stalls` and cleared when the last member progresses.
#include <vector>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// The detector looks at the fleet once every this many hub rounds (1 s at the default 0.1 s hub period).
inline constexpr long kStallCheckRounds = 10;
/// At most this many stall events are recorded (bounds the run report).
inline constexpr std::size_t kMaxStallEvents = 10000;

/// How far a vehicle at `from` still has to go to `target`: the route length (breadth-first, around obstacles) on a
/// map with obstacles, the Manhattan distance on an open grid; grid.cells() when unreachable, cells.
int distance_to_go(const Grid& grid, Cell from, Cell target);

/// Restarts vehicle v's progress clock: its current distance to its target is the best so far.
void note_progress(const SimModel& m, WorldState& w, int v);

/// Updates each vehicle's progress, closes events whose members all progressed again, and groups newly stalled
/// vehicles with their stalled neighbours (by the hub's occupant map) into new or existing events; keeps the
/// longest wait without progress of any working vehicle so far (w.no_progress_max_s) and the longest time on one
/// mission (w.mission_time_max_s; a vehicle not working restarts its mission clock).
void update_stalls(const SimModel& m, WorldState& w);

/// Open stall events in which every vehicle still in the event is within one cell (Manhattan) of the cell where it
/// last got closer to its target: vehicles standing or shuffling in place, not driving a detour.
long standing_stalls_open(const SimModel& m, const WorldState& w);

/// Keeps the longest time on one mission: vehicle v has worked on its current one for w.time - mission_since.
void note_mission_time(WorldState& w, int v);

}  // namespace hw
