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

std::string_view decision_name(Decision d) {
  switch (d) {
    case Decision::N: return "N";
    case Decision::S: return "S";
    case Decision::E: return "E";
    case Decision::W: return "W";
    case Decision::Rot: return "Rot";
    case Decision::Wait: return "Wait";
  }
  return "?";
}

}  // namespace hw
