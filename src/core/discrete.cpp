#include "src/core/discrete.hpp"

namespace hw {

std::optional<DiscreteState> transition(const Grid& grid, DiscreteState s, Decision d) {
  if (!allowed(s.r, d)) return std::nullopt;
  if (d == Decision::Rot) return DiscreteState{s.cell, toggled(s.r)};
  if (d == Decision::Wait) return s;
  Cell n;
  if (!grid.neighbor(s.cell, move_dir(d), n)) return std::nullopt;
  return DiscreteState{n, s.r};
}

}  // namespace hw
