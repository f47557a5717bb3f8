#pragma once
/// \file Discrete trajectories zeta = [(sigma_k, t_k, d_k)] with the timing model's estimates.
#include <vector>

#include "src/core/discrete.hpp"
#include "src/core/limits.hpp"

namespace hw {

/// One layer of a discrete trajectory: the state, when it is reached, and the decision taken there.
struct TrajStep {
  DiscreteState s;                ///< discrete state sigma_k
  double t = 0.0;                 ///< estimated time of reaching sigma_k, s (simulation clock)
  Decision d = Decision::Wait;    ///< decision d_k taken in sigma_k (the last one is Wait = stop)
  double wait = 0.0;              ///< for a Wait that is not the last step: how long to wait, s
};

/// A planned discrete trajectory; the last step's decision is Wait (stop).
struct Trajectory {
  std::vector<TrajStep> steps;  ///< layers in order
  /// True when there is nothing to execute (empty or a single stop).
  bool trivial() const { return steps.size() <= 1; }
  /// Estimated arrival time at the last state, s.
  double arrival() const { return steps.empty() ? 0.0 : steps.back().t; }
};

/// Time of one 90-degree turn in place with the given limits (bang-bang on the heading), s.
double turn_time(const Limits& lim);

/// True if step k (a move) is the last move of its leg: the next decision differs (a break point follows).
bool ends_leg(const Trajectory& tr, std::size_t k);

/// Builds a trajectory from a start state and decisions (Wait entries carry their durations in `waits`),
/// filling the time estimates: 1/v-bar a cell at cruise, +v-bar/(2 u-bar) per acceleration and per
/// deceleration, a turn per turn_time, waits as given. A final Wait (stop) is appended.
Trajectory make_trajectory(const Grid& grid, DiscreteState start, double t0, const std::vector<Decision>& decisions,
                           const std::vector<double>& waits, const Limits& lim);

/// Re-computes every t_k of `tr` from t0 with the timing model (decisions and waits kept).
void retime(Trajectory& tr, double t0, const Limits& lim);

}  // namespace hw
