// The paper's small scenarios (method.md Sec. 9) through the whole stack: planner, hub, reservations, ideal
// dynamics. Each test checks the outcome the paper describes, or what our model really does (see docs/planners.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

struct Outcome {
  std::vector<double> arrival;  // per vehicle, s (-1: not delivered)
  std::vector<long> plans;      // per vehicle
  std::vector<double> odometer; // per vehicle, cells
  std::vector<Trajectory> first;  // first trajectory each vehicle executed
  std::vector<bool> turned, reversed, waited;  // anything it executed contained a turn / reversal / planned wait
  long violations = 0;
  int delivered() const { return static_cast<int>(std::count_if(arrival.begin(), arrival.end(), [](double a) { return a >= 0; })); }
  double last() const { return *std::max_element(arrival.begin(), arrival.end()); }
  double total() const { double s = 0; for (double a : arrival) s += a; return s; }
  long all_plans() const { long s = 0; for (long p : plans) s += p; return s; }
};

Outcome run(const std::string& file, std::vector<Override> o) {
  o.push_back({"dynamics", "ideal"});  // fast and exact; the files themselves use the default backend
  const Scenario sc = load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/paper/" + file, planner_catalog(), o);
  auto sim = make_simulator(sc);
  sim->set_strict(true);
  const int n = sc.vehicle_count;
  Outcome out;
  out.turned.assign(n, false);
  out.reversed.assign(n, false);
  out.waited.assign(n, false);
  out.first.resize(n);
  std::vector<const void*> seen(n, nullptr);
  std::vector<std::size_t> seen_size(n, 0);
  std::vector<long> plans_seen(n, 0);
  while (sim->world().time < sc.duration) {
    sim->step();
    bool all = true;
    for (int v = 0; v < n; ++v) {
      const VehicleRuntime& r = sim->world().vehicles[v];
      all = all && r.missions > 0;
      if (r.plans == plans_seen[v]) continue;
      plans_seen[v] = r.plans;
      if (out.first[v].steps.empty()) out.first[v] = r.traj;
      const auto& st = r.traj.steps;
      for (std::size_t k = 0; k + 1 < st.size(); ++k) {
        out.turned[v] = out.turned[v] || st[k].d == Decision::Rot;
        out.waited[v] = out.waited[v] || (st[k].d == Decision::Wait && st[k].wait > 0);
        if (k > 0 && is_move(st[k].d) && is_move(st[k - 1].d))
          out.reversed[v] = out.reversed[v] || move_dir(st[k].d) == opposite(move_dir(st[k - 1].d));
      }
    }
    if (all) break;
  }
  for (int v = 0; v < n; ++v) {
    const VehicleRuntime& r = sim->world().vehicles[v];
    out.arrival.push_back(r.missions > 0 ? r.last_arrival : -1.0);
    out.plans.push_back(r.plans + r.failed_plans);
    out.odometer.push_back(r.odometer);
  }
  out.violations = sim->summary().safety.total();
  return out;
}

}  // namespace

TEST(PaperFig06, MyopicOscillatesAndNeverDelivers) {
  const Outcome m = run("fig06_myopic_oscillation.yaml", {});
  EXPECT_EQ(m.delivered(), 0);
  EXPECT_GE(m.all_plans(), 10);  // they keep re-planning...
  for (double d : m.odometer) EXPECT_GT(d, 10.0);  // ...and keep moving: an oscillation, not a standstill
  EXPECT_EQ(m.violations, 0);
}

TEST(PaperFig06, RbaAndAhaDeliverTheSameMeeting) {
  for (const char* p : {"rba", "aha"}) {
    const Outcome o = run("fig06_myopic_oscillation.yaml", {{"planner.name", p}});
    EXPECT_EQ(o.delivered(), 2) << p;
    EXPECT_EQ(o.violations, 0) << p;
  }
}

TEST(PaperFig07, AhaAvoidsTheHeadOnStopAndArrivesNoLaterThanRba) {
  const Outcome rba = run("fig07_head_on.yaml", {{"planner.name", "rba"}});
  const Outcome aha = run("fig07_head_on.yaml", {{"planner.name", "aha"}});
  ASSERT_EQ(rba.delivered(), 2);
  ASSERT_EQ(aha.delivered(), 2);
  EXPECT_GT(rba.all_plans(), 2);  // RBA: a head-on stop, then re-planning resolves it
  EXPECT_EQ(aha.all_plans(), 2);  // AHA: one plan each, never stalled
  EXPECT_FALSE(aha.turned[0]);    // the first planner goes straight...
  EXPECT_TRUE(aha.turned[1] || aha.odometer[1] > 7.5);  // ...the second detours in advance (7 cells straight)
  EXPECT_LE(aha.last(), rba.last());
  EXPECT_LT(aha.total(), rba.total());
}

TEST(PaperFig08, AhaResolvesTheFourCycleByTiming) {
  const Outcome aha = run("fig08_four_cycle.yaml", {});
  EXPECT_EQ(aha.delivered(), 4);
  EXPECT_EQ(aha.violations, 0);
  // Resolved by timing: somebody backs off (reverses) and nobody detours (turns).
  EXPECT_TRUE(std::find(aha.reversed.begin(), aha.reversed.end(), true) != aha.reversed.end());
  EXPECT_TRUE(std::find(aha.turned.begin(), aha.turned.end(), true) == aha.turned.end());
  // The plain planner stays deadlocked.
  EXPECT_EQ(run("fig08_four_cycle.yaml", {{"planner.name", "astar"}, {"duration", "30"}}).delivered(), 0);
}

TEST(PaperFig08, RbaAndFhaResolveItWithDetours) {
  for (const char* p : {"rba", "fha"}) {
    const Outcome o = run("fig08_four_cycle.yaml", {{"planner.name", p}});
    EXPECT_EQ(o.delivered(), 4) << p;
    EXPECT_TRUE(std::find(o.turned.begin(), o.turned.end(), true) != o.turned.end()) << p;
  }
}

TEST(PaperFig09, AhaDetoursForHeadOnAndWaitsForSideConflicts) {
  const Outcome aha = run("fig09_mixed_conflicts.yaml", {});
  EXPECT_EQ(aha.delivered(), 4);
  EXPECT_EQ(aha.violations, 0);
  // Every trip is 8 cells. One of the head-on pair travels farther (a turn or the other way round the torus)...
  EXPECT_TRUE(aha.odometer[0] > 8.5 || aha.odometer[1] > 8.5 || aha.turned[0] || aha.turned[1]);
  // ...while the crossing vehicles keep to their shortest paths and a side conflict is resolved by a wait.
  EXPECT_NEAR(aha.odometer[2], 8.0, 0.01);
  EXPECT_NEAR(aha.odometer[3], 8.0, 0.01);
  EXPECT_TRUE(aha.waited[2] || aha.waited[3]);
  EXPECT_EQ(aha.all_plans(), 4);  // nobody stalls
}

TEST(PaperFig13, IterativePlanningMakesThePairArriveSooner) {
  const Outcome once = run("fig13_iterative.yaml", {{"planner.iterative.rounds", "1"}});
  const Outcome iter = run("fig13_iterative.yaml", {});
  ASSERT_EQ(once.delivered(), 2);
  ASSERT_EQ(iter.delivered(), 2);
  EXPECT_TRUE(once.waited[1]);  // one pass: the second vehicle waits mid-way
  EXPECT_FALSE(iter.waited[0] || iter.waited[1]);  // iterative: neither waits
  EXPECT_LT(iter.total(), once.total());
}

}  // namespace hw
