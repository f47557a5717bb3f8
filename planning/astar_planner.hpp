#pragma once
/// \file Plain time-optimal A* over discrete states (cell, R) that ignores other vehicles (baseline).
#include <vector>

#include "src/core/planner.hpp"

namespace hw {

/// Reusable A* search over sigma = (cell, R) with cost tau_min(sigma, d) (+ an optional per-cell penalty).
class GridAStar {
 public:
  /// Extra cost (s) of entering `cell` (dense index) with decision d from `from` (dense index); >= 0.
  using Penalty = double (*)(const void* ctx, int from, int cell, Decision d);
  /// Searches from `start` to any state in `goal`; on success fills decisions; returns nodes expanded or -1.
  long search(const Grid& grid, const Limits& lim, DiscreteState start, Cell goal, std::vector<Decision>& out,
              Penalty penalty = nullptr, const void* ctx = nullptr, long max_expansions = -1);

 private:
  struct Node {
    double f;
    double g;
    int id;
  };
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> closed_;
  std::vector<Node> heap_;
  std::uint32_t gen_ = 0;
};

/// Admissible heuristic: torus Manhattan distance / v-bar, plus one turn if the route needs one, s.
double grid_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal);

/// The baseline planner "astar": shortest time, no conflict costs.
class AStarPlanner final : public Planner {
 public:
  /// "astar".
  std::string_view name() const override { return "astar"; }
  /// A time-optimal path ignoring every other vehicle.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;

 private:
  GridAStar search_;
  std::vector<Decision> decisions_;
};

}  // namespace hw
