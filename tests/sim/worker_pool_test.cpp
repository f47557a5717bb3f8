// The worker pool (contiguous slices, each index once) and what it is for: a simulator stepping its per-vehicle work
// on two threads ends in the same state, bit for bit, as on one thread (state_hash, safety counts, summary).
#include "src/sim/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "src/sim/simulator.hpp"
#include "src/sim/state_hash.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

TEST(WorkerPool, EveryIndexOnceInContiguousSlicesInPartOrder) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    for (int n : {0, 1, 2, 5, 7, 100, 101}) {
      std::vector<int> owner(static_cast<std::size_t>(n), -1);
      std::vector<int> first(static_cast<std::size_t>(threads), -1), last(static_cast<std::size_t>(threads), -1);
      std::atomic<int> calls{0};
      pool.run(n, [&](int b, int e, int part) {
        ++calls;
        first[part] = b;
        last[part] = e;
        for (int i = b; i < e; ++i) owner[i] = owner[i] == -1 ? part : -2;  // -2: seen twice
      });
      for (int i = 0; i < n; ++i) EXPECT_GE(owner[i], 0) << "n " << n << " index " << i;
      EXPECT_EQ(calls.load(), n >= threads ? threads : 1) << "n " << n;
      for (int i = 1; i < n; ++i) EXPECT_LE(owner[i - 1], owner[i]) << "slices are in part order";
    }
  }
}

TEST(WorkerPool, FewItemsPerPartRunOnTheCallingThread) {
  WorkerPool pool(2);
  int calls = 0;
  pool.run(10, [&](int b, int e, int part) {
    ++calls;
    EXPECT_EQ(b, 0);
    EXPECT_EQ(e, 10);
    EXPECT_EQ(part, 0);
  }, 6);
  EXPECT_EQ(calls, 1);
}

// 301 vehicles (odd: the two slices differ by one) on a 30x30 torus, AHA, a rogue vehicle so that the monitor
// counts I2/I3 violations, random failures; on each backend.
std::string threads_fleet(const std::string& backend) {
  return R"(
grid: {size: 30}
vehicles: {count: 301}
dynamics: )" + backend + R"(
planner: {name: aha, replan_after: 2}
faults:
  random_failures: {rate: 0.01, duration: 2}
  rogue: [{vehicle: 5, at: 1, kind: stuck_throttle}, {vehicle: 300, at: 1.5, kind: no_brakes}]
seed: 9
duration: 6
)";
}

void expect_same_with_two_threads(const std::string& backend, double seconds) {
  auto one = test::sim_from_yaml(threads_fleet(backend));
  auto two = test::sim_from_yaml(threads_fleet(backend));
  two->set_threads(2);
  ASSERT_EQ(two->threads(), 2);
  one->run_until(seconds);
  two->run_until(seconds);
  const SafetyCounts& a = one->world().safety;
  const SafetyCounts& b = two->world().safety;
  EXPECT_GT(a.footprint_outside + a.cannot_stop, 0) << "the rogues must make the monitor count";
  EXPECT_EQ(a.footprint_outside, b.footprint_outside);
  EXPECT_EQ(a.cannot_stop, b.cannot_stop);
  EXPECT_EQ(a.vehicle_contacts, b.vehicle_contacts);
  for (int v = 0; v < 301; ++v) EXPECT_EQ(one->monitor().violating(v), two->monitor().violating(v)) << v;
  EXPECT_EQ(one->summary().missions_completed, two->summary().missions_completed);
  EXPECT_EQ(state_hash(*one), state_hash(*two));
}

// One thread on the ideal backend runs the step's per-vehicle work block by block (controllers, dynamics,
// executors and the monitor's I2/I3 for 32 vehicles at a time); two threads run it as separate passes over all
// vehicles. Both must agree at every step: the counts, which vehicles the monitor flags, the state (301 vehicles:
// the last block has 13; vehicle 300, a rogue, is in it), and in strict mode the step and text of the abort.
TEST(SimulatorThreads, TheBlockedStepAgreesWithThePassesAtEveryStep) {
  auto one = test::sim_from_yaml(threads_fleet("ideal"));
  auto two = test::sim_from_yaml(threads_fleet("ideal"));
  two->set_threads(2);
  long flagged = 0;
  for (int k = 1; k <= 400; ++k) {
    one->step();
    two->step();
    const SafetyCounts& a = one->world().safety;
    const SafetyCounts& b = two->world().safety;
    ASSERT_EQ(a.footprint_outside, b.footprint_outside) << "step " << k;
    ASSERT_EQ(a.cannot_stop, b.cannot_stop) << "step " << k;
    ASSERT_EQ(a.reservation_overlaps, b.reservation_overlaps) << "step " << k;
    for (int v = 0; v < 301; ++v) {
      ASSERT_EQ(one->monitor().violating(v), two->monitor().violating(v)) << "step " << k << " vehicle " << v;
      flagged += one->monitor().violating(v) ? 1 : 0;
    }
    if (k % 20 == 0) {
      ASSERT_EQ(state_hash(*one), state_hash(*two)) << "step " << k;
    }
  }
  EXPECT_GT(flagged, 0) << "the rogues must make the monitor flag vehicles";
  auto strict_abort = [](int threads) {
    auto s = test::sim_from_yaml(threads_fleet("ideal"));
    s->set_threads(threads);
    s->set_strict(true);
    try {
      s->run_until(6.0);
    } catch (const SafetyAbort& e) {
      return std::to_string(s->world().step) + ": " + e.what();
    }
    return std::string("no abort");
  };
  const std::string first = strict_abort(1);
  EXPECT_NE(first, "no abort");
  EXPECT_EQ(first, strict_abort(2));
}

TEST(SimulatorThreads, TwoThreadsEndInTheSameStateAsOneOnTheIdealBackend) { expect_same_with_two_threads("ideal", 6.0); }

TEST(SimulatorThreads, TwoThreadsEndInTheSameStateAsOneOnBox2d) { expect_same_with_two_threads("box2d", 3.0); }

}  // namespace
}  // namespace hw
