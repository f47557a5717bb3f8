#pragma once
/// \file WHCA* (windowed hierarchical cooperative A*, Silver 2005): each vehicle, in hub order, plans a space-time
/// path that treats the other vehicles' published trajectories as hard constraints within a window W and ignores
/// them beyond it, with a true-distance heuristic; it re-plans at the first break point after the re-plan period.
#include "planning/passage_rule.hpp"
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// Parameters of WHCA*.
struct WhcaParams {
  double window = 30.0;         ///< W: other vehicles' trajectories are hard constraints this far ahead, s
  double period = 0.0;          ///< re-plan period: the plan ends at its first break point after this long, s (0: off)
  double margin = 0.5;          ///< two stays in one cell conflict when they overlap after widening by this, s
  double wait_step = 1.0;       ///< length of one Wait decision (and of the search's time buckets), s
  double final_hold = 2.0;      ///< a vehicle at the end of its trajectory is assumed to stay this long, s
  double reserved_hold = 1.0;   ///< cells reserved by others at planning time count as taken this long, s
  long max_expansions = 20000;  ///< search bound; beyond it the vehicle takes the plain shortest path
  double passage_rule = 0.0;    ///< admission rule of one-cell passages: a step into a passage run that another
                                ///< vehicle's trajectory uses against it within this long costs kPassageBlocked, s
                                ///< (0: off; planning/passage_rule.hpp)
};

/// "whca": windowed cooperative space-time A* with reservation-table (published trajectory) constraints.
class WhcaPlanner final : public Planner {
 public:
  /// A WHCA* planner with the given parameters.
  explicit WhcaPlanner(const WhcaParams& p) : p_(p) {}
  /// "whca".
  std::string_view name() const override { return "whca"; }
  /// A conflict-free path within the window (the fewest-conflict path when boxed in), cut at the re-plan period.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;
  /// Plans whose search exhausted its bound and fell back to the plain shortest path.
  long fallbacks() const { return fallbacks_; }
  /// Plans that were boxed in within the window and took the path with the fewest conflicts.
  long boxed() const { return boxed_; }
  /// True if the last plan() was boxed in or fell back (its path may meet others within the window).
  bool fell_back() const { return fell_back_; }

 private:
  WhcaParams p_;
  SearchEngine engine_;
  SearchResult result_;
  PassageCache passages_;  // one-cell passages of the hub's grid (passage_rule > 0)
  long fallbacks_ = 0;
  bool fell_back_ = false;
  long boxed_ = 0;
};

/// True if vehicle `self` staying in cell q.to over the step q (times relative to `now`, s) meets another
/// vehicle's published stay there (or a cell reserved by another) within the window.
bool whca_conflict(const Hub& hub, const WhcaParams& p, const Limits& lim, int self, double now, const StepQuery& q);

/// Length of `decisions` to keep so the trajectory ends at its first break point at or after now + period
/// (all of them if there is none): `tr` is the full trajectory built from them.
std::size_t whca_cut(const Trajectory& tr, double now, double period);

}  // namespace hw
