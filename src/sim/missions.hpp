#pragma once
/// \file Missions: where vehicles start, which target each one drives to next, and what happens on arrival.
#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// Sets every vehicle's start pose at rest: the scenario's list, or distinct random start cells (free cells or
/// homes) with random orientations drawn from `w.rng`.
void place_vehicles(const SimModel& m, WorldState& w);

/// Gives vehicle v its next target: the next of its explicit list, else a uniform endpoint or free cell other than
/// its current one (from `w.rng`). With an exhausted list, `has_target` becomes false.
void draw_target(const SimModel& m, WorldState& w, int v);

/// If vehicle v stands on its target: counts the mission, draws the next target, restarts its stall clock and
/// injects the `faults.inactive_every` failure when due. Returns whether it had arrived.
bool complete_mission_if_arrived(const SimModel& m, WorldState& w, int v);

}  // namespace hw
