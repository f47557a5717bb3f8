#pragma once
/// \file The lifelong-MAPF view of a run: throughput over the last half of the run (so that a warm-up does not
/// hide a collapse), the spread of missions over the vehicles (so that starved vehicles show), and the mean number
/// of open stall events over the last half (so that one snapshot at the end is not read as a trend).
#include <nlohmann/json.hpp>
#include <vector>

#include "src/app/steady_window.hpp"
#include "src/sim/simulator.hpp"

namespace hw {

/// Minimum, median and maximum of a list of counts.
struct CountSpread {
  int min = 0;         ///< smallest count
  double median = 0;   ///< middle count; the mean of the two middle counts for an even number of counts
  int max = 0;         ///< largest count
};

/// The spread of `counts` (all zero when empty).
CountSpread count_spread(std::vector<int> counts);

/// Mean number of open stall events over [from, to] (s): each event counts from its detected_s until its
/// cleared_s (until `to` while still open), its time inside the window is summed and divided by the window's
/// length; 0 when the window is empty.
double mean_open_stalls(const std::vector<StallEvent>& events, double from, double to);

/// Adds `throughput_window` (missions/s over [half.t, now]; 0 when that span is empty) and `missions_by_vehicle`
/// ({min, median, max} of the missions each vehicle completed, over the whole run) and `stalls_open_window`
/// (mean_open_stalls over [half.t, now]) to run JSON `j`. `half` is the mark taken at half the run's duration.
void add_lifelong_view(nlohmann::json& j, const Simulator& sim, const RunMark& half);

}  // namespace hw
