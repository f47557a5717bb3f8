#include "src/app/steady_window.hpp"

namespace hw {

RunMark mark_run(const Simulator& sim, double cpu_s) {
  RunMark m;
  m.t = sim.world().time;
  m.cpu_s = cpu_s;
  for (const VehicleRuntime& r : sim.world().vehicles) {
    m.distance += r.active_distance;
    m.active_time += r.active_time;
    m.missions += r.missions;
  }
  return m;
}

void apply_window(nlohmann::json& j, const Simulator& sim, const RunMark& from, double cpu_now) {
  const RunMark now = mark_run(sim, cpu_now);
  j["whole_run"] = {{"avg_speed", j.value("avg_speed", 0.0)},
                    {"missions_completed", j.value("missions_completed", 0L)},
                    {"throughput", j.value("throughput", 0.0)},
                    {"cpu_per_sim_s", j.value("cpu_per_sim_s", 0.0)}};
  const double span = now.t - from.t;
  const double work = now.active_time - from.active_time;
  j["warmup_s"] = from.t;
  j["avg_speed"] = work > 0 ? (now.distance - from.distance) / work : 0.0;
  j["missions_completed"] = now.missions - from.missions;
  j["throughput"] = span > 0 ? (now.missions - from.missions) / span : 0.0;
  j["cpu_per_sim_s"] = span > 0 ? (now.cpu_s - from.cpu_s) / span : 0.0;
}

}  // namespace hw
