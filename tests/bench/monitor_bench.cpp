// Microbenchmark of one safety-monitor step (SafetyMonitor::check: I1-I3 for every vehicle) on the poses and
// reservations of a running fleet: scenarios/paper/table2_50x50.yaml (625 vehicles, AHA, ideal dynamics) and the
// same at 200x200 with 10,000 vehicles, after 10 s of warm-up. Each iteration advances the simulator by one physics
// step (not timed) and times one check of a separate monitor on the new state, so every check sees poses that moved
// as they do in a run. Reports the median and p99 CPU time of single checks (this thread's CPU clock).
// Not part of ctest: build/tests/monitor_bench [--benchmark_filter=10000]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "src/app/setup.hpp"
#include "src/core/cpu_clock.hpp"
#include "src/sim/safety_monitor.hpp"
#include "src/sim/simulator.hpp"

namespace hw {
namespace {

/// CPU time of this thread, µs (robust to other jobs on a shared machine, unlike wall time).
double thread_cpu_us() { return 1e6 * thread_cpu_s(); }

/// The table-2 fleet on an L x L torus at density 0.25, run for 10 s (one per size, shared by the benchmarks).
Simulator& fleet(int size) {
  static std::map<int, std::unique_ptr<Simulator>> sims;
  auto& s = sims[size];
  if (!s) {
    RunOptions o;
    o.vehicles = static_cast<long>(size) * size / 4;
    o.dynamics = "ideal";
    o.sets = {"grid.size=" + std::to_string(size)};
    const Scenario sc = load_with_options(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/paper/table2_50x50.yaml", o);
    s = make_simulator(sc);
    s->run_until(10.0);
  }
  return *s;
}

void monitor_step(benchmark::State& state) {
  Simulator& sim = fleet(static_cast<int>(state.range(0)));
  const Scenario& sc = sim.scenario();
  SafetyMonitor monitor(sim.grid(), sc.footprint, sc.limits, sc.vehicle_count);
  SafetyCounts counts;
  monitor.check(sim.hub(), sim.world().states, sim.world().time, counts);  // first check: builds its tables
  std::vector<double> us;
  us.reserve(1 << 14);
  for (auto _ : state) {
    state.PauseTiming();
    sim.step();
    state.ResumeTiming();
    const double t0 = thread_cpu_us();
    const std::string first = monitor.check(sim.hub(), sim.world().states, sim.world().time, counts);
    us.push_back(thread_cpu_us() - t0);
    benchmark::DoNotOptimize(first);
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["median_cpu_us"] = us[us.size() / 2];
    state.counters["p99_cpu_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
    state.counters["ns_per_vehicle"] = 1e3 * us[us.size() / 2] / sc.vehicle_count;
    state.counters["violations"] = static_cast<double>(counts.total());
  }
}

}  // namespace
}  // namespace hw

// Fixed iteration counts: the untimed simulator step dominates the wall time (about 10 ms at 10,000 vehicles).
BENCHMARK(hw::monitor_step)->Arg(50)->ArgName("L")->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(hw::monitor_step)->Arg(200)->ArgName("L")->Iterations(300)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
