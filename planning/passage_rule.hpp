#pragma once
/// \file The one-cell passages of a bounded floor and the admission rule for them (issue 15 item 1): a vehicle
/// does not enter a passage that another vehicle's published trajectory is about to use in the opposite direction.
/// A passage cell is a free cell whose only free neighbours are the two on one axis (N and S, or E and W); a run is
/// a maximal chain of passage cells along that axis (on the Kiva floor the single gaps between shelf blocks).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "planning/search_engine.hpp"
#include "src/core/hub.hpp"

namespace hw {

/// Extra cost of a step into a passage that breaks the admission rule, s: above any real path and below the hard
/// constraints of WHCA* (1e6) and stall priority (kYieldBlocked), so the rule gives way to those when boxed in.
inline constexpr double kPassageBlocked = 1e5;

/// The passage runs of a grid, found once (a torus has none: every cell there has four neighbours).
class PassageMap {
 public:
  /// The passages of `grid`: O(cells).
  explicit PassageMap(const Grid& grid);
  /// Run of cell `cell` (dense index), -1 when it is no passage cell.
  int run(int cell) const { return run_of_[static_cast<std::size_t>(cell)]; }
  /// Cells of run `r` (dense indices), in order along its axis (increasing i or j).
  std::span<const int> cells(int r) const {
    return {cells_.data() + first_[static_cast<std::size_t>(r)],
            first_[static_cast<std::size_t>(r) + 1] - first_[static_cast<std::size_t>(r)]};
  }
  /// Number of runs.
  int runs() const { return static_cast<int>(first_.size()) - 1; }
  /// Id of the grid the map was built for.
  std::uint64_t grid_id() const { return grid_id_; }

 private:
  std::vector<int> run_of_;           // per cell: run id or -1
  std::vector<int> cells_;            // the runs' cells, back to back
  std::vector<std::size_t> first_;    // run r's cells are cells_[first_[r], first_[r + 1])
  std::uint64_t grid_id_ = 0;
};

/// The passages of the last grid asked for (rebuilt when a grid with another id() comes).
class PassageCache {
 public:
  /// The passages of `grid`.
  const PassageMap& get(const Grid& grid) {
    if (!map_ || map_->grid_id() != grid.id()) map_.emplace(grid);
    return *map_;
  }

 private:
  std::optional<PassageMap> map_;
};

/// True if vehicle `self`, taking the move q (times relative to `now`, s), enters a passage run from outside while
/// another vehicle's published trajectory uses that run in the opposite direction (a stay in one of its cells with
/// the opposite move, or a stay in the cell beyond the run's far end moving into it) from one cell-time before q
/// enters until `window` s after it would have crossed the whole run at 1/v_max per cell. Steps starting later
/// than `horizon` after the plan's start never break the rule. Turns, waits and moves within a run never do.
bool passage_conflict(const Hub& hub, const PassageMap& passages, const Limits& lim, double window, double horizon,
                      int self, double now, const StepQuery& q);

}  // namespace hw
