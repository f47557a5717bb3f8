#pragma once
/// \file Discrete vehicle model: states sigma = (cell, R), decisions D and the transition function F.
#include <cstdint>
#include <optional>

#include "src/core/grid.hpp"

namespace hw {

/// Orientation class R: H when theta < pi/4 (drives along x), else V (drives along y).
enum class Orient : std::uint8_t { H, V };

/// Decisions D = {N, S, E, W, Rot, Wait}.
enum class Decision : std::uint8_t { N, S, E, W, Rot, Wait };

/// Number of decisions.
inline constexpr int kNumDecisions = 6;

/// Discrete state sigma = (cell, R).
struct DiscreteState {
  Cell cell;                 ///< current cell
  Orient r = Orient::H;      ///< orientation class
  /// Equality of cell and orientation.
  friend bool operator==(const DiscreteState&, const DiscreteState&) = default;
};

/// True for N, S, E, W.
constexpr bool is_move(Decision d) { return d <= Decision::W; }
/// Direction of a move decision (d must be a move).
constexpr Dir move_dir(Decision d) { return static_cast<Dir>(static_cast<int>(d)); }
/// The other orientation.
constexpr Orient toggled(Orient r) { return r == Orient::H ? Orient::V : Orient::H; }

/// True if decision d is allowed in orientation r (E/W only in H, N/S only in V; Rot and Wait always).
constexpr bool allowed(Orient r, Decision d) {
  if (!is_move(d)) return true;
  return is_horizontal(move_dir(d)) == (r == Orient::H);
}

/// Transition F(sigma, d); empty if d is not allowed or leads off a bounded grid / into an obstacle.
std::optional<DiscreteState> transition(const Grid& grid, DiscreteState s, Decision d);

}  // namespace hw
