#include "src/app/steady_window.hpp"

#include <utility>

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

MarkedRun::MarkedRun(Simulator& sim, double warmup, double duration, std::function<double()> cpu)
    : sim_(sim), cpu_(std::move(cpu)), warm_at_(warmup), half_at_(0.5 * duration), warm_taken_(!(warmup > 0)) {}

void MarkedRun::run_to(double t, const std::function<void(const Simulator&)>& progress) {
  for (;;) {
    const bool warm_due = !warm_taken_ && warm_at_ <= t;
    const bool half_due = !half_taken_ && half_at_ <= t;
    if (!warm_due && !half_due) break;
    const bool warm_first = warm_due && (!half_due || warm_at_ <= half_at_);
    const double at = warm_first ? warm_at_ : half_at_;
    sim_.run_until(at, progress);
    const RunMark m = mark_run(sim_, cpu_());
    if (warm_first) {
      warm_ = m;
      warm_taken_ = true;
    }
    if (half_due && half_at_ <= at) {  // also taken when both marks fall on the same time
      half_ = m;
      half_taken_ = true;
    }
  }
  sim_.run_until(t, progress);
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
