#pragma once
/// \file Steady-state figures over [warm-up, end]: a mark of the fleet's totals at the end of the warm-up, and
/// the run JSON fields (avg_speed, throughput, missions, CPU per simulated second) over the window after it.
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

/// Rewrites the averages of run JSON `j` to cover [from.t, now] only: avg_speed (distance over working time),
/// missions_completed, throughput (per simulated second of the window) and cpu_per_sim_s; the whole-run values
/// move to j["whole_run"] and j["warmup_s"] records from.t. `cpu_now` is the thread CPU time now, s.
void apply_window(nlohmann::json& j, const Simulator& sim, const RunMark& from, double cpu_now);

}  // namespace hw
