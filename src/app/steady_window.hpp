#pragma once
/// \file Steady-state figures over [warm-up, end]: a mark of the fleet's totals at the end of the warm-up, and
/// the run JSON fields (avg_speed, throughput, missions, CPU per simulated second) over the window after it.
#include <functional>
#include <nlohmann/json.hpp>

#include "src/sim/simulator.hpp"

namespace hw {

/// The fleet's running totals at one instant.
struct RunMark {
  double t = 0.0;             ///< simulated time, s
  double distance = 0.0;      ///< distance travelled by working vehicles, cells
  double active_time = 0.0;   ///< vehicle-seconds spent working, s
  long missions = 0;          ///< missions completed
  double cpu_s = 0.0;         ///< CPU time of the running thread, s
};

/// The totals of `sim` now, with the thread CPU time `cpu_s`.
RunMark mark_run(const Simulator& sim, double cpu_s);

/// Runs a simulator while taking the marks its run JSON needs: at the end of the warm-up (when there is one) and at
/// half the run's duration (for `throughput_window`). Stopping at a mark does not change the run.
class MarkedRun {
 public:
  /// Marks for `sim` at `warmup` (s; none unless > 0) and at duration / 2 (s); `cpu` returns the thread CPU time
  /// since the run began, s.
  MarkedRun(Simulator& sim, double warmup, double duration, std::function<double()> cpu);
  /// Steps to simulated time `t` (s), stopping on the way to take every mark due at or before `t`.
  void run_to(double t, const std::function<void(const Simulator&)>& progress = {});
  /// The totals at the end of the warm-up (all zero if there is none or it has not been reached).
  const RunMark& warm() const { return warm_; }
  /// The totals at half the duration (all zero until it has been reached).
  const RunMark& half() const { return half_; }

 private:
  Simulator& sim_;
  std::function<double()> cpu_;
  double warm_at_, half_at_;
  bool warm_taken_, half_taken_ = false;
  RunMark warm_, half_;
};

/// Rewrites the averages of run JSON `j` to cover [from.t, now] only: avg_speed (distance over working time),
/// missions_completed, throughput (per simulated second of the window) and cpu_per_sim_s; the whole-run values
/// move to j["whole_run"] and j["warmup_s"] records from.t. `cpu_now` is the thread CPU time now, s.
void apply_window(nlohmann::json& j, const Simulator& sim, const RunMark& from, double cpu_now);

}  // namespace hw
