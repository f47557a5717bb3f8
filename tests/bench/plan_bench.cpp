// Microbenchmarks of one plan() call per planner on a 50x50 torus with 624 other vehicles whose trajectories are
// published on the hub (their current cells reserved and occupied). Reports the median and p99 of single calls.
// Not part of ctest: build/tests/plan_bench [--benchmark_filter=aha]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "planning/planner_factory.hpp"
#include "planning/search_engine.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

constexpr int kSize = 50;
constexpr int kVehicles = 625;

struct Fleet {
  Grid grid{kSize, true};
  Hub hub{grid, kVehicles};
  std::vector<PlanRequest> requests;  // for the last vehicle
  Fleet() {
    Rng rng(42);
    std::vector<int> cells(grid.cells());
    for (int c = 0; c < grid.cells(); ++c) cells[c] = c;
    for (int k = 0; k < kVehicles; ++k) std::swap(cells[k], cells[k + rng.below(cells.size() - k)]);
    std::vector<int> occupant(kVehicles);
    struct Free {
      bool admit(int, int, Decision) const { return true; }
      double penalty(const StepQuery&) const { return 0.0; }
    };
    SearchEngine engine;
    SearchResult sr;
    const Limits lim;
    for (int v = 0; v + 1 < kVehicles; ++v) {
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
    occupant[kVehicles - 1] = cells[kVehicles - 1];
    hub.set_occupants(occupant);
    for (int k = 0; k < 256; ++k) {
      PlanRequest r;
      r.vehicle = kVehicles - 1;
      r.start = {grid.cell(cells[kVehicles - 1]), rng.below(2) ? Orient::V : Orient::H};
      do r.goal = grid.cell(static_cast<int>(rng.below(grid.cells())));
      while (r.goal == r.start.cell);
      requests.push_back(r);
    }
  }
};

const Fleet& fleet() {
  static const Fleet f;
  return f;
}

void plan_once(benchmark::State& state, const char* name) {
  const Fleet& f = fleet();
  Scenario sc;
  sc.grid_size = kSize;
  sc.planner.name = name;
  PlannerOptions opt;
  std::unique_ptr<Planner> planner = make_planner(sc, opt);
  std::vector<double> us;
  us.reserve(1 << 16);
  std::size_t k = 0;
  long expanded = 0;
  for (auto _ : state) {
    const PlanRequest& r = f.requests[k++ % f.requests.size()];
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult res = planner->plan(r, f.hub);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(res);
    expanded += res.expanded;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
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
BENCHMARK_CAPTURE(plan_once, astar, "astar")->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, myopic, "myopic")->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, rba, "rba")->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, fha, "fha")->MinTime(1.0);
BENCHMARK_CAPTURE(plan_once, aha, "aha")->MinTime(1.0);
BENCHMARK_MAIN();
