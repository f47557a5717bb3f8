#pragma once
/// \file Stall priority (a stall group resolved before it is reported): a vehicle that has not got closer to its
/// target for `priority_after` s gets priority, oldest first (then by index). It plans ignoring every vehicle of
/// lower priority (PlanRequest::priority) and keeping clear of those above it; every other vehicle whose published
/// trajectory meets a priority vehicle's within kYieldWindow re-plans at once, with the priority vehicles as hard
/// constraints (PlanRequest::yield_to), and so backs off or waits out of its way. A vehicle that cannot re-plan
/// now (driving, turning) ends its trajectory at its next stop and re-plans there. All of it goes through the
/// hub: plans are published, cells are reserved as always.
#include <span>
#include <vector>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// At most this many vehicles hold priority at once (the oldest stalls).
inline constexpr int kMaxPriority = 4;
/// Meetings with a priority vehicle's published trajectory are looked for this far ahead, s.
inline constexpr double kYieldWindow = 15.0;
/// At most this many vehicles re-plan to yield in one hub round (bounds the planning time of a round).
inline constexpr int kMaxYieldPlans = 8;
/// At most this many vehicles are pushed off priority paths in one hub round.
inline constexpr int kMaxPushes = 16;
/// A vehicle pushed off a priority vehicle's path looks for a free cell off it at most this many cells away.
inline constexpr int kRefugeDepth = 12;
/// A pushed vehicle waits this long in its refuge before it plans again, s.
inline constexpr double kRefugeWait = 2.0;

/// A vehicle that must yield, and the priority vehicle it meets.
struct Yielder {
  int vehicle = -1;  ///< the vehicle that yields
  int to = -1;       ///< the priority vehicle whose trajectory it meets
};

/// True if vehicle v can plan from where it stands now: active, with a target, at rest and not turning (idle,
/// waiting, or held up inside a leg).
bool can_plan_now(const WorldState& w, int v);

/// The priority order of one hub round and the vehicles that must yield.
class StallPriority {
 public:
  /// Recomputes the order from the progress clocks: vehicles without progress for `after` s (active, with a
  /// target), oldest first, then by index, at most kMaxPriority; clears priority_planned of those that lost it.
  void update(const SimModel& m, WorldState& w, double after);
  /// Records the cells (dense) each priority vehicle's published trajectory passes from now to kYieldWindow
  /// ahead, in order, each once (call after the priority vehicles have planned).
  void record_paths(const SimModel& m, const WorldState& w);
  /// The cells recorded for priority vehicle u by record_paths (empty without priority).
  std::span<const int> path(int u) const;
  /// A push (PIBT-like): vehicle x stands at rest on the recorded path of priority vehicle u. Fills `out` with
  /// the trajectory (from now) that takes x by the fewest cells to a free cell on none of the paths of the
  /// vehicles it yields to, moving along u's path only away from u, and through cells nobody else holds or
  /// occupies except further along u's path (those vehicles are pushed on ahead of it), and waits there
  /// kRefugeWait s. Returns false when x is not on u's path or no refuge is within kRefugeDepth.
  bool plan_refuge(const SimModel& m, const WorldState& w, int x, int u, Trajectory& out) const;
  /// The priority vehicles, highest first.
  std::span<const int> order() const { return order_; }
  /// Rank of v in order() (0 = highest), or -1 without priority.
  int rank(int v) const;
  /// The vehicles v yields to: those ranked above it, or all priority vehicles if v has none.
  std::span<const int> yield_to(int v) const;
  /// Vehicles (other than the priority vehicles ranked at or above the one met) whose published stays meet a
  /// priority vehicle's published trajectory within kYieldWindow, in rank order of the vehicle met, then in
  /// order along its trajectory; each listed once.
  void find_yielders(const SimModel& m, const WorldState& w, std::vector<Yielder>& out) const;

 private:
  std::vector<int> order_;
  std::vector<std::vector<int>> paths_;  // per rank: recorded path cells
  std::vector<int> rank_;  // per vehicle, -1 without priority
};

}  // namespace hw
