#include "src/app/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "planning/planner_factory.hpp"
#include "src/app/lifelong_view.hpp"
#include "src/app/run_json.hpp"
#include "src/app/setup.hpp"
#include "src/app/steady_window.hpp"
#include "src/app/sweep_progress.hpp"
#include "src/core/cpu_clock.hpp"

namespace hw {
namespace {

nlohmann::json run_with(const RunJob& job, const std::function<void(double)>& frac) {
  const Scenario sc = load_scenario(job.scenario, planner_catalog(), job.overrides);
  auto sim = make_simulator(sc);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_s();
  const auto progress = [&](const Simulator& s) {
    if (frac) frac(s.world().time / sc.duration);
  };
  MarkedRun marked(*sim, sc.warmup, sc.duration, [&] { return thread_cpu_s() - cpu0; });
  marked.run_to(sc.duration, progress);
  const double cpu = thread_cpu_s() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j = run_json(*sim, wall);
  add_lifelong_view(j, *sim, marked.half());
  j["cpu_time_s"] = cpu;  // CPU time of this run's thread, s
  j["cpu_per_sim_s"] = sc.duration > 0 ? cpu / sc.duration : 0.0;
  if (sc.warmup > 0) apply_window(j, *sim, marked.warm(), cpu);
  if (!job.json_out.empty()) write_file_atomic(job.json_out, j.dump(2) + "\n");
  return j;
}

}  // namespace

int default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }


std::vector<RunOutcome> run_jobs(const std::vector<RunJob>& jobs, int threads, const std::string& label,
                                 bool progress) {
  std::vector<RunOutcome> out(jobs.size());
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  SweepProgress bar(label, static_cast<int>(jobs.size()), n, progress);
  std::atomic<std::size_t> next{0};
  auto worker = [&](int slot) {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= jobs.size()) return;
      try {
        out[k].json = run_with(jobs[k], [&](double f) { bar.partial(slot, f); });
        out[k].ok = true;
      } catch (const std::exception& e) {
        out[k].error = e.what();
      }
      bar.done(slot);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  bar.finish();
  return out;
}

}  // namespace hw
