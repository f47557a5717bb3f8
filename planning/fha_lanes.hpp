#pragma once
/// \file The one-way lanes of the fixed highways (FHA). On a torus or an obstacle-free floor: the paper's rule,
/// direction by the parity of the row or column. On a floor with obstacles: lanes derived from the map (aisles in
/// alternating directions), checked when the planner is made so that every target stays reachable.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "src/core/discrete.hpp"
#include "src/core/grid.hpp"

namespace hw {

/// True if a move d out of cell `from` (dense index) follows the paper's lanes: rows with even j run E, odd j run
/// W; columns with even i run N, odd i run S. On a bounded grid the outermost rows and columns run both ways
/// (a ring road). Rot and Wait are always allowed.
bool lane_allows(const Grid& grid, int from, Decision d);

/// Which one-way lane layout FHA uses.
enum class LaneRule : std::uint8_t {
  Parity,      ///< the paper's rule (lane_allows), with the two-way outer ring on a bounded grid
  Aisles,      ///< derived from the map: see FhaLanes
  AislesRing,  ///< Aisles, with the free cells of the outermost rows and columns two-way along the edge
};

/// Name of a rule as in docs/planners.md ("parity", "aisles", "aisles+ring").
std::string_view lane_rule_name(LaneRule rule);

/// The allowed move directions of every cell under one rule (a bit per Dir, per dense cell index).
///
/// Aisles (rows are the aisles, columns the cross-aisles): a row or column "holds an obstacle" if any of its cells
/// is blocked; adjacent obstacle-free lines form a band; a band of at most kNarrowBand lines is narrow, a wider one
/// an open area.
/// - Horizontal: a narrow band of obstacle-free rows (an aisle with the endpoint rows along it) runs one way as a
///   whole, so no two adjacent rows of an aisle run opposite ways; bands alternate E, W, E, ... from j = 0 and
///   W, E, W, ... from the top down, meeting in the middle, so the bottom and top aisles run opposite ways (the
///   corners of the floor then need no two-way edge: the E-running aisle turns N at the east edge, the W-running
///   one S at the west edge, with the open areas' outer halves running that way); an
///   open area of rows runs W in its lower half and E in its upper half; rows holding obstacles keep the paper's
///   parity, except where they cross an open area of columns, which has no horizontal move there.
/// - Vertical: an open area of columns (the home-station sides) runs S in its lower half and N in its upper half;
///   a narrow band of obstacle-free columns (a cross-aisle between shelf blocks, band c counted from i = 0) links
///   row band k to k + 1 through the gap between them, that link running N iff k + c is odd, so each row band can
///   go up and down at its downstream end (in the band's own cells the column leads to the links that leave it:
///   its bottom row down, the rows above up; no vertical move where links only arrive); columns holding obstacles
///   keep parity.
/// AislesRing adds two-way traffic along the free cells of the outermost rows and columns.
class FhaLanes {
 public:
  /// Obstacle-free lines in a band up to this many run one way together (Aisles), lines.
  static constexpr int kNarrowBand = 3;

  /// The lanes of `rule` on `grid`.
  FhaLanes(const Grid& grid, LaneRule rule);

  /// True if move d out of cell `from` (dense index) follows the lanes; Rot and Wait always are.
  bool allows(int from, Decision d) const {
    return !is_move(d) || (mask_[static_cast<std::size_t>(from)] >> static_cast<int>(move_dir(d)) & 1u) != 0;
  }
  /// The rule these lanes follow.
  LaneRule rule() const { return rule_; }

 private:
  LaneRule rule_;
  std::vector<std::uint8_t> mask_;  // per dense cell: bit Dir set if that move is allowed
};

/// The lanes of one rule for the grid a planner last planned on: built on first use, rebuilt when the grid (or the
/// rule) changes. FHA and AHA's lane prior each keep one.
class LaneCache {
 public:
  /// The lanes of `rule` on `grid`.
  const FhaLanes& get(const Grid& grid, LaneRule rule) {
    if (!lanes_ || grid_ != grid.id() || lanes_->rule() != rule) {
      lanes_.emplace(grid, rule);
      grid_ = grid.id();
    }
    return *lanes_;
  }

 private:
  std::optional<FhaLanes> lanes_;
  std::uint64_t grid_ = 0;
};

/// A free cell that cannot reach one of the targets under `lanes` (moves onto free cells only).
struct LaneGap {
  int from = -1;    ///< dense index of the free cell
  int target = -1;  ///< dense index of the target it cannot reach
};

/// A gap if some free cell of `grid` cannot reach every cell of `targets` (dense indices of free cells) moving
/// only along `lanes` (the lowest free cell that cannot reach targets[0], else targets[0] and a target it cannot
/// reach); nullopt when all can. Two breadth-first searches from
/// targets[0], one forward and one backward: O(cells).
std::optional<LaneGap> find_lane_gap(const Grid& grid, const FhaLanes& lanes, std::span<const int> targets);

/// The rule FHA uses on `grid`: Parity on an obstacle-free grid (torus or bounded); with obstacles the first of Aisles, AislesRing,
/// Parity under which every free cell reaches every target. nullopt (and `gap` set to the gap under Aisles) if
/// none does.
std::optional<LaneRule> choose_lane_rule(const Grid& grid, std::span<const int> targets, LaneGap* gap = nullptr);

}  // namespace hw
