#pragma once
/// \file Per-cell space-time index of published trajectories: cell -> intervals with vehicle and decision,
/// so a conflict query costs the entries of one cell rather than a scan over all vehicles.
#include <cstdint>
#include <span>
#include <vector>

#include "src/core/trajectory.hpp"

namespace hw {

/// One vehicle's predicted stay in a cell.
struct StayInterval {
  int vehicle = -1;             ///< owner of the trajectory
  float t_in = 0.0f;            ///< estimated entry time, s
  float t_out = 0.0f;           ///< estimated exit time, s (infinity for the final rest)
  Decision d = Decision::Wait;  ///< decision the vehicle takes in that cell
  DiscreteState s;              ///< discrete state in that cell
};

/// Cell -> stays of published trajectories, updated when a trajectory is published.
class SpaceTimeIndex {
 public:
  /// An empty index over `cells` cells for `vehicles` vehicles.
  SpaceTimeIndex(int cells = 0, int vehicles = 0);
  /// Replaces vehicle v's entries with those of trajectory `tr` (cells indexed by `grid`).
  void publish(const Grid& grid, int v, const Trajectory& tr);
  /// Removes vehicle v's entries.
  void clear(int v);
  /// Stays recorded in a cell (dense index).
  std::span<const StayInterval> stays(int cell) const { return cells_[cell]; }

 private:
  std::vector<std::vector<StayInterval>> cells_;
  std::vector<std::vector<int>> touched_;  // per vehicle: cells holding its entries
  std::vector<std::uint64_t> mark_;        // per cell: serial of the last publish that listed it in touched_
  std::uint64_t serial_ = 0;               // publishes so far
};

}  // namespace hw
