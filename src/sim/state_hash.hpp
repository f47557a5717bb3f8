#pragma once
/// \file A hash of the whole mutable state of a run (WorldState plus the dynamics backend's own state), for
/// determinism checks (as Box2D's determinism test). Wall-time measurements are left out.
#include <cstdint>

#include "src/core/dynamics.hpp"
#include "src/sim/simulator.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// FNV-1a hash over exact bits of every field of `w` (clock, vehicles' states and executive, hub reservations,
/// published trajectories, the space-time index in its stored order, occupants and congestion levels, pending
/// requests, publish offsets, RNG streams, safety counts, stalls, timeline, fault count) and of `dyn`'s own state
/// (Dynamics::hash_state). Not covered: wall-time measurements (plan times), the planners' statistics counters
/// (WHCA's fallbacks) and lazily built tables that are functions of the grid alone (WHCA's distance tables), the
/// safety monitor's memo of its last answers, and scratch buffers of the simulator's parts, none of which changes
/// what a later step does.
std::uint64_t state_hash(const WorldState& w, const Dynamics& dyn);

/// state_hash(sim.world(), sim.dynamics()).
std::uint64_t state_hash(const Simulator& sim);

}  // namespace hw
