// Fault injection: failed vehicles, a late hub, lost grants and releases. The invariants must hold under each,
// and with temporary faults the fleet keeps completing missions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/planner_factory.hpp"
#include "src/core/input_error.hpp"
#include "src/sim/faults.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

/// The planner the fleets run under faults: the paper's AHA.
constexpr const char* kPlanner = "aha";

struct FaultCase {
  const char* name;
  const char* faults;  // YAML of the faults section
  bool temporary;      // missions must keep completing
};

class FleetUnderFaults : public ::testing::TestWithParam<std::tuple<FaultCase, int>> {};

}  // namespace

TEST_P(FleetUnderFaults, InvariantsHoldAndMissionsContinue) {
  const auto& [fc, vehicles] = GetParam();
  auto sim = test::sim_from_yaml(std::string("grid: {size: 20}\ndynamics: ideal\nvehicles: {count: ") +
                                     std::to_string(vehicles) + "}\nseed: 3\nduration: 120\nfaults: " + fc.faults + "\n",
                                 {{"planner.name", kPlanner}});
  sim->set_strict(true);
  ASSERT_NO_THROW(sim->run_until(60.0));
  const long before = sim->summary().missions_completed;
  ASSERT_NO_THROW(sim->run_until(120.0));
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.faults_injected, 0) << "the fault was never injected";
  if (fc.temporary) {
    EXPECT_GT(s.missions_completed, before) << "no mission completed in the second minute";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FleetUnderFaults,
    ::testing::Combine(
        ::testing::Values(
            FaultCase{"random_failures", "{random_failures: {rate: 0.01, duration: 5}}", true},
            FaultCase{"permanent_failures", "{random_failures: {rate: 0.002, duration: .inf}}", false},
            FaultCase{"inactive_every", "{inactive_every: {missions: 2, duration: 8}}", true},
            FaultCase{"late_hub", "{hub_delay_rounds: 3}", true},
            FaultCase{"lost_grants", "{lost_grant: 0.3}", true},
            FaultCase{"lost_releases", "{lost_release: 0.3}", true},
            FaultCase{"all", "{random_failures: {rate: 0.005, duration: 5}, hub_delay_rounds: 2, lost_grant: 0.2, "
                             "lost_release: 0.2}",
                      true}),
        ::testing::Values(40, 100, 200)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param).name) + "_" + std::to_string(std::get<1>(info.param));
    });

TEST(Faults, AFailedVehicleStopsInsideItsReservationKeepsItAndComesBack) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 30}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 1], heading: H, targets: [[12, 1]]}
faults:
  failures: [{vehicle: 0, at: 3.0, duration: 5.0}]
duration: 40
)");
  sim->run_until(3.05);
  ASSERT_FALSE(sim->world().vehicles[0].active);
  const std::vector<int> held(sim->hub().reserved(0).begin(), sim->hub().reserved(0).end());
  EXPECT_GT(std::abs(sim->world().states[0].v), 0.5);  // it was driving at cruise when it failed
  sim->run_until(7.9);
  const VehicleState s = sim->world().states[0];
  EXPECT_EQ(s.v, 0.0);  // came to rest...
  const std::vector<int> still(sim->hub().reserved(0).begin(), sim->hub().reserved(0).end());
  EXPECT_EQ(still, held);  // ...keeping exactly the cells it held (it does not talk to the hub)
  EXPECT_NE(std::find(held.begin(), held.end(), sim->grid().index(sim->grid().cell_at(s.x, s.y))), held.end());
  EXPECT_EQ(sim->summary().safety.total(), 0);
  sim->run_until(40.0);
  EXPECT_TRUE(sim->world().vehicles[0].active);
  EXPECT_EQ(sim->world().vehicles[0].missions, 1);  // resumed and delivered
  // 11 cells take 12 s undisturbed; the failure costs at most its 5 s plus a stop and a restart (1 s), and at
  // least the 5 s less the time it took to brake into its last reserved cell (under 2.5 s).
  EXPECT_GT(sim->world().vehicles[0].last_arrival, 12.0 + 2.5);
  EXPECT_LT(sim->world().vehicles[0].last_arrival, 12.0 + 5.0 + 1.0 + 0.2);
}

TEST(Faults, BadFaultSectionsAreLocatedErrors) {
  const char* base = "grid: {size: 10}\nvehicles: {count: 3}\n";
  EXPECT_THROW(test::sim_from_yaml(std::string(base) + "faults: {lost_grant: 1.5}\n"), InputError);
  EXPECT_THROW(test::sim_from_yaml(std::string(base) + "faults: {failures: [{vehicle: 3, at: 1, duration: 1}]}\n"),
               InputError);
  EXPECT_THROW(test::sim_from_yaml(std::string(base) + "faults: {lost_grants: 0.1}\n"), InputError);
}

}  // namespace hw

namespace hw {

class RigidFleetUnderFaults : public ::testing::TestWithParam<int> {};

TEST_P(RigidFleetUnderFaults, NoContactsAndNoViolationsWithBox2D) {
  auto sim = test::sim_from_yaml(std::string("grid: {size: 20}\ndynamics: box2d\nvehicles: {count: ") +
                                     std::to_string(GetParam()) +
                                     "}\nseed: 5\nduration: 60\nfaults: {random_failures: {rate: 0.01, duration: 5}, "
                                     "hub_delay_rounds: 2, lost_grant: 0.2, lost_release: 0.2}\n",
                                 {{"planner.name", kPlanner}});
  sim->set_strict(true);
  ASSERT_NO_THROW(sim->run_until(60.0));
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.vehicle_contacts, 0);
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.faults_injected, 0);
  EXPECT_GT(s.missions_completed, 0);
}

INSTANTIATE_TEST_SUITE_P(Densities, RigidFleetUnderFaults, ::testing::Values(100, 200),
                         [](const auto& info) { return std::to_string(info.param) + "_vehicles"; });

}  // namespace hw

namespace hw {
namespace {

/// A small fleet with every message fault configured, for the fault model's unit tests.
std::unique_ptr<Simulator> lossy_fleet(const std::string& faults) {
  return test::sim_from_yaml("grid: {size: 10}\ndynamics: ideal\nvehicles: {count: 4}\nseed: 2\nfaults: " + faults +
                             "\n");
}

}  // namespace

TEST(FaultModel, FailingAFailedVehicleChangesNothing) {
  auto sim = lossy_fleet("{lost_grant: 0.5}");
  WorldState w = sim->world();
  w.time = 2.0;
  fail_vehicle(sim->model(), w, 1, 3.0);
  EXPECT_FALSE(w.vehicles[1].active);
  EXPECT_EQ(w.vehicles[1].inactive_until, 5.0);
  fail_vehicle(sim->model(), w, 1, 100.0);
  EXPECT_EQ(w.vehicles[1].inactive_until, 5.0);
  EXPECT_EQ(w.vehicles[1].failures, 1);
  EXPECT_EQ(w.faults_injected, 1);
}

TEST(FaultModel, TheLateHubAnswersARequestExactlyWhenItIsDue) {
  auto sim = lossy_fleet("{hub_delay_rounds: 2}");
  WorldState w = sim->world();
  const Grid& g = sim->grid();
  // A free cell.
  int cell = -1;
  for (int c = 0; c < g.cells() && cell < 0; ++c)
    if (w.hub.owner(c) < 0) cell = c;
  ASSERT_GE(cell, 0);
  w.round = 5;
  send_request(sim->model(), w, 0, std::span<const int>(&cell, 1));
  EXPECT_FALSE(w.hub.holds(0, cell));
  ASSERT_EQ(w.pending.size(), 1u);
  w.round = 6;
  process_due_requests(w);
  EXPECT_FALSE(w.hub.holds(0, cell));
  w.round = 7;
  process_due_requests(w);
  EXPECT_TRUE(w.hub.holds(0, cell));
  EXPECT_TRUE(w.pending.empty());
}

TEST(FaultModel, WithoutAHubDelayARequestIsGrantedAtOnce) {
  auto sim = lossy_fleet("{lost_grant: 0.5}");
  WorldState w = sim->world();
  int cell = -1;
  for (int c = 0; c < sim->grid().cells() && cell < 0; ++c)
    if (w.hub.owner(c) < 0) cell = c;
  send_request(sim->model(), w, 2, std::span<const int>(&cell, 1));
  EXPECT_TRUE(w.hub.holds(2, cell));
  EXPECT_TRUE(w.pending.empty());
}

TEST(FaultModel, LostMessagesAreDrawnFromTheFaultStreamWithTheirProbability) {
  auto sim = lossy_fleet("{lost_grant: 0.3, lost_release: 0.6}");
  WorldState w = sim->world();
  int grants = 0, releases = 0;
  constexpr int kDraws = 20000;
  for (int k = 0; k < kDraws; ++k) {
    grants += grant_reply_lost(sim->model(), w);
    releases += release_lost(sim->model(), w);
  }
  // Binomial: 4 standard deviations are about 0.013 of kDraws here.
  EXPECT_NEAR(grants / double(kDraws), 0.3, 0.015);
  EXPECT_NEAR(releases / double(kDraws), 0.6, 0.015);
  EXPECT_EQ(w.faults_injected, grants + releases);
  EXPECT_EQ(w.rng.state(), sim->world().rng.state());  // the mission stream is untouched
}

TEST(FaultModel, WithoutLossesNoFaultDrawIsMade) {
  auto sim = lossy_fleet("{hub_delay_rounds: 1}");
  WorldState w = sim->world();
  EXPECT_FALSE(grant_reply_lost(sim->model(), w));
  EXPECT_FALSE(release_lost(sim->model(), w));
  EXPECT_EQ(w.fault_rng.state(), sim->world().fault_rng.state());  // runs without losses draw nothing
  EXPECT_EQ(w.faults_injected, 0);
}

}  // namespace hw

// Rogue vehicles (faults.rogue): faults the hub's guarantee does not cover. The safety monitor must see them.
namespace hw {
namespace {

/// Vehicle 0 drives east from (1, 1) to `target` on a 20x20 torus; vehicle 1 is parked at (5, 1) when `blocker`.
std::unique_ptr<Simulator> rogue_pair(const std::string& rogue, int target, bool blocker,
                                      const std::string& dynamics = "ideal") {
  std::string yaml = "grid: {size: 20}\ndynamics: " + dynamics + "\nplanner: {name: astar}\nvehicles:\n  list:\n" +
                     "    - {start: [1, 1], heading: H, targets: [[" + std::to_string(target) + ", 1]]}\n";
  yaml += blocker ? "    - {start: [5, 1], heading: H, targets: []}\n" : "    - {start: [15, 15], heading: H, targets: []}\n";
  yaml += "duration: 30\n";
  if (!rogue.empty()) yaml += "faults:\n  rogue: [" + rogue + "]\n";
  return test::sim_from_yaml(yaml);
}

/// Runs to `t` in strict mode; returns the abort message ("" if the run stayed safe).
std::string strict_abort(Simulator& sim, double t) {
  sim.set_strict(true);
  try {
    sim.run_until(t);
  } catch (const SafetyAbort& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RogueVehicles, TurnRogueAtTheirTimeAndCountAsInjectedFaults) {
  auto sim = rogue_pair("{vehicle: 0, at: 2.5, kind: stuck_throttle}", 9, false);
  sim->run_until(2.49);
  EXPECT_EQ(rogue_kind(sim->world(), 0), RogueKind::None);
  EXPECT_EQ(sim->world().faults_injected, 0);
  sim->run_until(2.51);
  EXPECT_EQ(rogue_kind(sim->world(), 0), RogueKind::StuckThrottle);
  EXPECT_EQ(rogue_kind(sim->world(), 1), RogueKind::None);
  EXPECT_EQ(sim->world().faults_injected, 1);
  EXPECT_EQ(sim->goals()[0].kind, MotionGoal::Kind::Throttle);
  // Without the key nothing is rogue and no per-vehicle rogue state exists (the state hash is unchanged).
  auto plain = rogue_pair("", 9, false);
  plain->run_until(3.0);
  EXPECT_TRUE(plain->world().rogue.empty());
}

TEST(RogueVehicles, NoBrakesHandsItsBrakeFractionToTheDynamicsOnlyForTheRogue) {
  auto sim = rogue_pair("{vehicle: 0, at: 0, kind: no_brakes, brake_fraction: 0.1}", 9, false);
  sim->run_until(0.5);
  EXPECT_EQ(sim->goals()[0].brake_fraction, 0.1);
  EXPECT_EQ(sim->goals()[1].brake_fraction, 1.0);
  auto dflt = rogue_pair("{vehicle: 1, at: 0, kind: no_brakes}", 9, false);
  dflt->run_until(0.5);
  EXPECT_EQ(dflt->goals()[0].brake_fraction, 1.0);
  EXPECT_EQ(dflt->goals()[1].brake_fraction, kDefaultBrakeFraction);
  EXPECT_EQ(kDefaultBrakeFraction, 0.25);  // as docs/reliability.md says
}

TEST(RogueVehicles, NoBrakesOverrunsItsTargetAndBreaksI3ThenI2) {
  // Control: the same drive with intact brakes ends at rest on the target, safely.
  auto ok = rogue_pair("", 6, false);
  EXPECT_EQ(strict_abort(*ok, 12.0), "");
  EXPECT_EQ(ok->world().states[0].x, 6.5);
  auto sim = rogue_pair("{vehicle: 0, at: 0, kind: no_brakes, brake_fraction: 0.25}", 6, false);
  const std::string first = strict_abort(*sim, 12.0);
  EXPECT_EQ(first.rfind("I3 violated at t=", 0), 0u) << first;
  EXPECT_NE(first.find("vehicle 0"), std::string::npos) << first;
  EXPECT_NE(first.find("would stop over cells [6,1] [7,1]"), std::string::npos) << first;
  auto free_run = rogue_pair("{vehicle: 0, at: 0, kind: no_brakes, brake_fraction: 0.25}", 6, false);
  free_run->run_until(12.0);
  const SafetyCounts& s = free_run->world().safety;
  EXPECT_GT(s.cannot_stop, 0);
  EXPECT_GT(s.footprint_outside, 0);
  EXPECT_EQ(s.reservation_overlaps, 0);  // the hub itself never double-books
  EXPECT_EQ(free_run->world().vehicles[0].missions, 0);  // it never came to rest on its target
}

TEST(RogueVehicles, IgnoresReservationsDrivesIntoTheParkedVehicleTheOthersWaitFor) {
  // Control: vehicle 0 waits behind the parked vehicle 1 (the hub never grants it (5, 1)).
  auto ok = rogue_pair("", 8, true);
  EXPECT_EQ(strict_abort(*ok, 20.0), "");
  EXPECT_LE(ok->world().states[0].x, 4.5);  // at most the centre of (4, 1)
  auto sim = rogue_pair("{vehicle: 0, at: 0, kind: ignores_reservations}", 8, true);
  sim->run_until(0.5);
  // It aims at its leg's break point (8, 1) although the hub holds (5, 1) for vehicle 1.
  EXPECT_EQ(sim->goals()[0].x, 8.5);
  EXPECT_FALSE(sim->hub().holds(0, sim->grid().index({5, 1})));
  const std::string first = strict_abort(*sim, 20.0);
  EXPECT_EQ(first.rfind("I3 violated at t=", 0), 0u) << first;
  EXPECT_NE(first.find("vehicle 0"), std::string::npos) << first;
  EXPECT_NE(first.find("[5,1]"), std::string::npos) << first;
  // With rigid bodies it hits the parked vehicle.
  auto rigid = rogue_pair("{vehicle: 0, at: 0, kind: ignores_reservations}", 8, true, "box2d");
  rigid->run_until(20.0);
  EXPECT_GE(rigid->world().safety.vehicle_contacts, 1);
  EXPECT_GT(rigid->world().safety.footprint_outside, 0);
}

TEST(RogueVehicles, StuckThrottleKeepsDrivingAtVBarPastItsTarget) {
  auto sim = rogue_pair("{vehicle: 0, at: 1.0, kind: stuck_throttle}", 4, false);
  sim->run_until(8.0);
  const VehicleState& s = sim->world().states[0];
  EXPECT_NEAR(s.v, 1.0, 1e-12);  // v-bar, eastwards, for good
  EXPECT_GT(s.x, 4.5 + 3.0);
  EXPECT_EQ(s.y, 1.5);
  EXPECT_EQ(sim->world().vehicles[0].missions, 0);
  EXPECT_GT(sim->world().safety.cannot_stop, 0);
  EXPECT_GT(sim->world().safety.footprint_outside, 0);
}

TEST(RogueVehicles, BadRogueEntriesAreLocatedErrors) {
  const char* base = "grid: {size: 10}\nvehicles: {count: 3}\nfaults:\n  rogue: [";
  for (const char* bad : {"{vehicle: 0, at: 1, kind: reckless}", "{vehicle: 3, at: 1, kind: no_brakes}",
                          "{vehicle: 0, at: -0.5, kind: no_brakes}", "{vehicle: 0, at: 1}",
                          "{vehicle: 0, at: 1, kind: no_brakes, brake_fraction: 1}",
                          "{vehicle: 0, at: 1, kind: stuck_throttle, brake_fraction: 0.5}",
                          "{vehicle: 0, at: 1, kind: no_brakes}, {vehicle: 0, at: 2, kind: stuck_throttle}",
                          "{vehicle: 0, at: 1, kind: no_brakes, speed: 2}"}) {
    SCOPED_TRACE(bad);
    try {
      test::sim_from_yaml(std::string(base) + bad + "]\n");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_GT(e.col(), 10) << e.what();
    }
  }
  EXPECT_THROW(test::sim_from_yaml("grid: {size: 10}\nvehicles: {count: 3}\nlimits: {accel: inf}\nfaults:\n"
                                   "  rogue: [{vehicle: 0, at: 1, kind: no_brakes}]\n"),
               InputError);
  EXPECT_NO_THROW(test::sim_from_yaml(std::string(base) + "{vehicle: 2, at: 0, kind: ignores_reservations}]\n"));
}

// The shipped scenarios (scenarios/faults/rogue_*.yaml) on both backends: the first violation is vehicle 3's, at or
// after its `at` (20 s), and the run without the rogue is safe.
class ShippedRogueScenario : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(ShippedRogueScenario, FirstViolationIsTheRoguesAndRigidBodiesCollide) {
  const auto& [kind, dynamics] = GetParam();
  const std::string file = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/faults/rogue_" + kind + ".yaml";
  auto sim = make_simulator(load_scenario(file, planner_catalog(), {{"dynamics", dynamics}}));
  const std::string first = strict_abort(*sim, 40.0);
  EXPECT_NE(first.find("vehicle 3 "), std::string::npos) << first;
  EXPECT_GE(sim->world().time, 20.0);
  EXPECT_TRUE(first.rfind("I2 violated", 0) == 0 || first.rfind("I3 violated", 0) == 0) << first;
  auto full = make_simulator(load_scenario(file, planner_catalog(), {{"dynamics", dynamics}}));
  full->run_until(40.0);
  const SafetyCounts& s = full->world().safety;
  EXPECT_GT(s.footprint_outside, 0);
  EXPECT_GT(s.cannot_stop, 0);
  if (std::string(dynamics) == "box2d") {
    EXPECT_GT(s.vehicle_contacts, 0) << "Box2D saw no contact";
  }
  auto control = make_simulator(load_scenario(file, planner_catalog(), {{"dynamics", dynamics}, {"faults.rogue", "[]"}}));
  EXPECT_EQ(strict_abort(*control, 40.0), "");
}

INSTANTIATE_TEST_SUITE_P(Kinds, ShippedRogueScenario,
                         ::testing::Combine(::testing::Values("no_brakes", "ignores_reservations", "stuck_throttle"),
                                            ::testing::Values("ideal", "box2d")),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                         });

}  // namespace hw

namespace hw {
namespace {

/// One vehicle driving 14 cells east on an empty torus, failing for good at 3 s (mid-leg), with the given
/// visibility.
std::unique_ptr<Simulator> failing_driver(const std::string& visibility) {
  return test::sim_from_yaml(
      "grid: {size: 20}\ndynamics: ideal\nplanner: {name: aha}\nseed: 1\nduration: 30\n"
      "vehicles:\n  list:\n    - {start: [2, 5], heading: H, targets: [[16, 5]]}\n    - {start: [9, 12], heading: V, "
      "targets: [[9, 12]]}\n"
      "faults: {visibility: " + visibility + ", failures: [{vehicle: 0, at: 3, duration: .inf}]}\n");
}

}  // namespace

TEST(SilentFailures, TheHubKeepsTheLastPublishedTrajectoryExactlyAsPublished) {
  auto sim = failing_driver("silent");
  sim->run_until(3.05);  // the failure fired in the round at 3 s
  ASSERT_FALSE(sim->world().vehicles[0].active);
  ASSERT_EQ(sim->world().vehicles[0].mode, Mode::Moving) << "the test needs a vehicle that fails mid-leg";
  const Trajectory before = sim->world().hub.trajectory(0);
  const std::vector<int> held(sim->world().hub.reserved(0).begin(), sim->world().hub.reserved(0).end());
  sim->run_until(20.0);
  const Trajectory& after = sim->world().hub.trajectory(0);
  ASSERT_EQ(after.steps.size(), before.steps.size());
  for (std::size_t k = 0; k < after.steps.size(); ++k) EXPECT_EQ(after.steps[k].t, before.steps[k].t) << "step " << k;
  EXPECT_EQ(std::vector<int>(sim->world().hub.reserved(0).begin(), sim->world().hub.reserved(0).end()), held)
      << "the hub must keep a silent vehicle's reservations (safety)";
  EXPECT_DOUBLE_EQ(sim->world().hub.silent_since(0), 3.0);
  EXPECT_TRUE(std::isinf(sim->world().hub.silent_since(1)));
}

TEST(SilentFailures, AVisibleFailedVehicleIsRetimedFromNow) {
  auto sim = failing_driver("visible");
  sim->run_until(3.05);
  ASSERT_FALSE(sim->world().vehicles[0].active);
  const double first_before = sim->world().hub.trajectory(0).steps.front().t;
  sim->run_until(20.0);
  EXPECT_GT(sim->world().hub.trajectory(0).steps.front().t, first_before + 10.0)
      << "under visible failures the held-up trajectory is re-published timed from now";
  EXPECT_TRUE(std::isinf(sim->world().hub.silent_since(0)));
}

TEST(SilentFailures, ARecoveredVehicleIsHeardAgain) {
  auto sim = test::sim_from_yaml(
      "grid: {size: 20}\ndynamics: ideal\nseed: 1\nduration: 30\nvehicles: {count: 6}\n"
      "faults: {failures: [{vehicle: 2, at: 3, duration: 4}]}\n");
  sim->run_until(5.0);
  EXPECT_DOUBLE_EQ(sim->world().hub.silent_since(2), 3.0);
  sim->run_until(8.0);
  EXPECT_TRUE(sim->world().vehicles[2].active);
  EXPECT_TRUE(std::isinf(sim->world().hub.silent_since(2)));
}

TEST(InactiveEvery, AtRandomFailsEveryVehicleOncePerCycle) {
  // Cycles of 3 missions, failures of 2 s: the first cycle's failure comes within 3 x 2 s of the start (or when
  // the cycle ends, if sooner), so by 6.1 s every vehicle has failed once, whatever its missions.
  const std::string base =
      "grid: {size: 12}\ndynamics: ideal\nplanner: {name: aha}\nseed: 4\nduration: 200\nvehicles: {count: 10}\n";
  auto sim = test::sim_from_yaml(base + "faults: {inactive_every: {missions: 3, duration: 2, at: random}}\n");
  sim->run_until(6.1);
  for (int v = 0; v < 10; ++v) EXPECT_EQ(sim->world().vehicles[v].failures, 1) << "vehicle " << v;
  sim->run_until(200.0);
  for (int v = 0; v < 10; ++v) {
    const VehicleRuntime& r = sim->world().vehicles[v];
    ASSERT_GE(r.missions, 6) << "vehicle " << v;
    EXPECT_GE(r.failures, r.missions / 3) << "vehicle " << v << ": one failure per completed cycle";
    EXPECT_LE(r.failures, r.missions / 3 + 1) << "vehicle " << v << ": at most one in the open cycle";
  }
  // With `at: after` a failure only follows every 3rd mission: at 6.1 s nobody has done 3 missions yet.
  auto after = test::sim_from_yaml(base + "faults: {inactive_every: {missions: 3, duration: 2}}\n");
  after->run_until(6.1);
  for (int v = 0; v < 10; ++v) EXPECT_EQ(after->world().vehicles[v].failures, after->world().vehicles[v].missions / 3);
}

}  // namespace hw
