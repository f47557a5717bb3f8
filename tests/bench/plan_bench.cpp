// Microbenchmarks of one plan() call per planner on a 50x50 torus with 624 other vehicles (and on a 160x160 torus
// with 6399) whose trajectories are published on the hub (their current cells reserved and occupied). Reports the
// median and p99 of single calls in thread CPU time (robust on a shared machine) and the mean nodes expanded.
// Not part of ctest: build/tests/plan_bench [--benchmark_filter=aha]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <vector>

#include "planning/planner_factory.hpp"
#include "planning/search_engine.hpp"
#include "src/core/cpu_clock.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

/// CPU time of this thread, µs (robust to other jobs on a shared machine, unlike wall time).
double thread_cpu_us() { return 1e6 * thread_cpu_s(); }

struct Fleet {
  int size_;
  int vehicles_;
  Grid grid;
  Hub hub;
  std::vector<PlanRequest> requests;  // for the last vehicle
  Fleet(int size, int vehicles) : size_(size), vehicles_(vehicles), grid(size, true), hub(grid, vehicles) {
    Rng rng(42);
    std::vector<int> cells(grid.cells());
    for (int c = 0; c < grid.cells(); ++c) cells[c] = c;
    for (int k = 0; k < vehicles_; ++k) std::swap(cells[k], cells[k + rng.below(cells.size() - k)]);
    std::vector<int> occupant(vehicles_);
    struct Free {
      bool admit(int, int, Decision) const { return true; }
      double penalty(const StepQuery&) const { return 0.0; }
    };
    SearchEngine engine;
    SearchResult sr;
    const Limits lim;
    for (int v = 0; v + 1 < vehicles_; ++v) {
      const DiscreteState s{grid.cell(cells[v]), rng.below(2) ? Orient::V : Orient::H};
      Cell goal = grid.cell(static_cast<int>(rng.below(grid.cells())));
      SearchSpec spec;
      spec.start = s;
      spec.goal = goal;
      engine.search(grid, lim, spec, Free{}, sr);
      // Trajectories planned over the last few seconds, so that the fleet is spread out in time as well.
      hub.publish(v, make_trajectory(grid, s, -3.0 * rng.uniform(), sr.decisions, sr.waits, lim));
      hub.request(v, std::span<const int>(&cells[v], 1));
      occupant[v] = cells[v];
    }
    occupant[vehicles_ - 1] = cells[vehicles_ - 1];
    hub.set_occupants(occupant);
    for (int k = 0; k < 256; ++k) {
      PlanRequest r;
      r.vehicle = vehicles_ - 1;
      r.start = {grid.cell(cells[vehicles_ - 1]), rng.below(2) ? Orient::V : Orient::H};
      do r.goal = grid.cell(static_cast<int>(rng.below(grid.cells())));
      while (r.goal == r.start.cell);
      requests.push_back(r);
    }
  }
};

const Fleet& fleet(int size, int vehicles) {
  static std::map<std::pair<int, int>, std::unique_ptr<Fleet>> fleets;
  auto& f = fleets[{size, vehicles}];
  if (!f) f = std::make_unique<Fleet>(size, vehicles);
  return *f;
}

void plan_once(benchmark::State& state, const char* name, int size, int vehicles) {
  const Fleet& f = fleet(size, vehicles);
  Scenario sc;
  sc.grid_size = size;
  sc.planner.name = name;
  PlannerOptions opt;
  std::unique_ptr<Planner> planner = make_planner(sc, opt);
  std::vector<double> us;
  us.reserve(1 << 16);
  std::size_t k = 0;
  long expanded = 0;
  for (auto _ : state) {
    const PlanRequest& r = f.requests[k++ % f.requests.size()];
    const double t0 = thread_cpu_us();
    PlanResult res = planner->plan(r, f.hub);
    const double t1 = thread_cpu_us();
    benchmark::DoNotOptimize(res);
    expanded += res.expanded;
    us.push_back(t1 - t0);
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
    state.counters["expanded"] = static_cast<double>(expanded) / static_cast<double>(us.size());
  }
}

}  // namespace
}  // namespace hw

using hw::plan_once;
BENCHMARK_CAPTURE(plan_once, astar, "astar", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, myopic, "myopic", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, rba, "rba", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, fha, "fha", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, aha, "aha", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, whca, "whca", 50, 625)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, astar_160, "astar", 160, 6400)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, myopic_160, "myopic", 160, 6400)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, rba_160, "rba", 160, 6400)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, fha_160, "fha", 160, 6400)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, aha_160, "aha", 160, 6400)->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, whca_160, "whca", 160, 6400)->MinTime(1.0);
BENCHMARK_MAIN();
