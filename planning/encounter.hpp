#pragma once
/// \file Types of predicted encounters between two vehicles in one cell, read from their two decisions.
#include <cstdint>

#include "src/core/discrete.hpp"

namespace hw {

/// How two vehicles meet in a cell.
enum class Encounter : std::uint8_t {
  HeadToHead,  ///< opposite directions of travel
  HeadToSide,  ///< perpendicular directions of travel (a crossing)
  HeadToBack,  ///< the same direction of travel (following)
  Block,       ///< one of them stands, waits or turns there (a hard block rather than a crossing)
};

/// Encounter type of a vehicle taking decision `mine` in a cell with another taking `theirs` there.
constexpr Encounter classify_encounter(Decision mine, Decision theirs) {
  if (!is_move(mine) || !is_move(theirs)) return Encounter::Block;
  if (mine == theirs) return Encounter::HeadToBack;
  if (move_dir(mine) == opposite(move_dir(theirs))) return Encounter::HeadToHead;
  return Encounter::HeadToSide;
}

}  // namespace hw
