#include "src/app/lifelong_view.hpp"

#include <algorithm>

namespace hw {

CountSpread count_spread(std::vector<int> counts) {
  CountSpread s;
  if (counts.empty()) return s;
  std::sort(counts.begin(), counts.end());
  const std::size_t n = counts.size();
  s.min = counts.front();
  s.max = counts.back();
  s.median = n % 2 == 1 ? counts[n / 2] : 0.5 * (counts[n / 2 - 1] + counts[n / 2]);
  return s;
}

double mean_open_stalls(const std::vector<StallEvent>& events, double from, double to) {
  if (!(to > from)) return 0.0;
  double open_time = 0.0;  // s, summed over events
  for (const StallEvent& e : events) {
    const double end = e.cleared_s < 0 ? to : e.cleared_s;
    open_time += std::max(0.0, std::min(end, to) - std::max(e.detected_s, from));
  }
  return open_time / (to - from);
}

void add_lifelong_view(nlohmann::json& j, const Simulator& sim, const RunMark& half) {
  const RunMark now = mark_run(sim, 0.0);
  const double span = now.t - half.t;
  j["throughput_window"] = span > 0 ? (now.missions - half.missions) / span : 0.0;  // missions/s
  std::vector<int> counts;
  counts.reserve(sim.world().vehicles.size());
  for (const VehicleRuntime& r : sim.world().vehicles) counts.push_back(r.missions);
  const CountSpread s = count_spread(std::move(counts));
  j["missions_by_vehicle"] = {{"min", s.min}, {"median", s.median}, {"max", s.max}};
  j["stalls_open_window"] = mean_open_stalls(sim.world().stalls, half.t, now.t);  // events
}

}  // namespace hw
