#pragma once
/// \file A hash of the full simulation state, for determinism checks (as Box2D's determinism test).
#include <cstdint>

#include "src/sim/simulator.hpp"

namespace hw {

/// FNV-1a hash of time, every vehicle's continuous state (exact bits), mode, mission count and reserved cells.
std::uint64_t state_hash(const Simulator& sim);

}  // namespace hw
