// Microbenchmarks of one Box2D backend step (Box2dDynamics::step: tracking law, seam scan, b2World::Step, contact
// bookkeeping, read-back) at 625 vehicles on 50x50 and 10,000 on 200x200 (density 0.25), and of Box2D alone
// (box2d_alone.hpp: a bare b2World with the same number of boxes, all cruising) at the same sizes.
// The fleet: one vehicle per random cell, heading east; in half of the rows (random) every vehicle drives 20 cells
// east and again (all of a row in lock step, so nobody touches), in the other rows they hold their cells.
// backend_step/L/sleep:0 is the backend with sleeping off (every body integrated every step, as before).
// Reports the median and p99 CPU time of single steps (this thread's CPU clock) and, per step, the fraction of bodies Box2D integrated (awake).
// Not part of ctest: build/tests/box2d_bench [--benchmark_filter=10000]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "physics/box2d_alone.hpp"
#include "physics/box2d_dynamics.hpp"
#include "src/core/cpu_clock.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

constexpr double kLeg = 20.0;  // cells a moving vehicle drives before it is sent on again

/// CPU time of this thread, µs (robust to other jobs on a shared machine, unlike wall time).
double thread_cpu_us() { return 1e6 * thread_cpu_s(); }

struct Fleet {
  DynamicsDef def;
  std::vector<VehicleState> states;
  std::vector<MotionGoal> goals;
  std::vector<bool> moving;
  Fleet(int size, long vehicles) {
    def.grid = Grid(size, true);
    Rng rng(7);
    std::vector<int> cells(def.grid.cells());
    std::iota(cells.begin(), cells.end(), 0);
    for (long k = 0; k < vehicles; ++k) std::swap(cells[k], cells[k + rng.below(cells.size() - k)]);
    std::vector<bool> row_moves(size);
    for (int j = 0; j < size; ++j) row_moves[j] = rng.below(2) == 1;
    for (long k = 0; k < vehicles; ++k) {
      const Cell c = def.grid.cell(cells[k]);
      states.push_back({c.i + 0.5, c.j + 0.5, 0.0, 0.0, 0.0});
      moving.push_back(row_moves[c.j]);
      goals.push_back({row_moves[c.j] ? MotionGoal::Kind::Translate : MotionGoal::Kind::Hold, Orient::H, 1,
                       c.i + 0.5, c.j + 0.5, 0.0});
    }
  }
  /// Sends every moving vehicle that rests on its goal kLeg cells further east.
  void retarget(double tol) {
    const double l = def.grid.size();
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (!moving[i] || states[i].v != 0.0 || std::abs(def.grid.delta(states[i].x, goals[i].x)) > tol) continue;
      goals[i].x = std::fmod(goals[i].x + kLeg, l);
    }
  }
};

void backend_step(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  Fleet f(size, static_cast<long>(std::lround(0.25 * size * size)));
  ParamSet params;
  params.values["sleep"] = {static_cast<double>(state.range(1)), 0, 0};
  Box2dDynamics dyn(f.def, params);
  dyn.reset(f.states);
  f.retarget(dyn.arrive_tol());
  for (int k = 0; k < 300; ++k) {  // warm-up: the movers accelerate, the holders settle and sleep
    dyn.step(f.goals, f.def.dt, f.states);
    f.retarget(dyn.arrive_tol());
  }
  const long awake0 = dyn.awake_body_steps();
  std::vector<double> us;
  us.reserve(1 << 16);
  for (auto _ : state) {
    const double t0 = thread_cpu_us();
    dyn.step(f.goals, f.def.dt, f.states);
    us.push_back(thread_cpu_us() - t0);
    f.retarget(dyn.arrive_tol());
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["median_cpu_us"] = us[us.size() / 2];
    state.counters["p99_cpu_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
    state.counters["awake"] = static_cast<double>(dyn.awake_body_steps() - awake0) /
                              (static_cast<double>(us.size()) * static_cast<double>(f.states.size()));
    state.counters["pairs"] = static_cast<double>(dyn.contact_pairs());
    state.counters["contacts"] = static_cast<double>(dyn.vehicle_contacts());
  }
}

void box2d_alone_step(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  Box2dAloneDef def;
  def.grid = size;
  def.boxes = std::lround(0.25 * size * size);
  std::vector<double> us;
  for (auto _ : state) {
    const double t0 = thread_cpu_us();
    const long n = box2d_alone_run(def, 1.0);  // world built once per 100 steps (about one step's cost)
    us.push_back((thread_cpu_us() - t0) / static_cast<double>(n));
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) state.counters["median_cpu_us_per_step"] = us[us.size() / 2];
}

}  // namespace
}  // namespace hw

BENCHMARK(hw::backend_step)->ArgsProduct({{50, 200}, {0, 1}})->ArgNames({"L", "sleep"})->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(hw::box2d_alone_step)->Arg(50)->Arg(200)->MinTime(2.0)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
