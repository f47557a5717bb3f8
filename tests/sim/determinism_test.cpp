// Determinism in the style of Box2D's test: a fixed scenario's final state hashes to a recorded value, for every
// planner on both backends (a small faulty fleet) and for a warehouse floor. Each case runs twice in this process
// (the two runs must agree) and compares with its recorded value.
// If a deliberate change of behaviour (or of what state_hash covers) moves a hash, the failure prints the new row;
// `HIGHWAYS_RECORD_HASHES=1 build/tests/sim_tests --gtest_filter='*Determinism*'` prints every row. Paste them over
// the old ones and say why in the commit message.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/sim/state_hash.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

bool recording() {
  const char* e = std::getenv("HIGHWAYS_RECORD_HASHES");
  return e && std::string(e) == "1";
}

std::string hex(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016llxull", static_cast<unsigned long long>(h));
  return buf;
}

// --- the original case: astar, ideal, 60 s ------------------------------------------------------------------------

constexpr const char* kScenario = R"(
grid: {size: 16}
dynamics: ideal
vehicles: {count: 48}
planner: {name: astar, replan_after: 2}
faults: {random_failures: {rate: 0.01, duration: 3}, lost_grant: 0.1}
seed: 2024
duration: 60
)";

std::uint64_t final_hash() {
  auto sim = test::sim_from_yaml(kScenario);
  sim->run_until(60.0);
  return state_hash(*sim);
}

// --- every planner on both backends: a small faulty fleet --------------------------------------------------------

// 20 vehicles on a 10x10 torus (density 0.2; even side for FHA's lanes) with a scheduled failure, random failures,
// a late hub and lost grant and release messages; 10 s simulated.
constexpr const char* kFaultyFleet = R"(
grid: {size: 10}
vehicles: {count: 20}
planner: {name: astar, replan_after: 1, congestion: {enabled: true}}
faults:
  failures: [{vehicle: 3, at: 0.5, duration: 1.5}]
  random_failures: {rate: 0.05, duration: 1}
  hub_delay_rounds: 1
  lost_grant: 0.1
  lost_release: 0.1
seed: 77
duration: 10
)";
constexpr double kFaultyFleetSeconds = 10.0;

struct Recorded {
  const char* planner;
  const char* backend;
  std::uint64_t hash;
};

// Recorded final-state hashes of kFaultyFleet (see the file comment for re-recording).
constexpr Recorded kFleetHashes[] = {
    {"astar", "ideal", 0x5a7527d0291aeaa6ull},
    {"astar", "box2d", 0xdbbe9d9dc2112986ull},
    {"myopic", "ideal", 0xed99f72ece86e223ull},
    {"myopic", "box2d", 0x3ad03c319769440dull},
    {"rba", "ideal", 0x798bfa57092a6b49ull},
    {"rba", "box2d", 0x32d48d503a3b09efull},
    {"fha", "ideal", 0xfdb5c2bcc5fdc6e2ull},
    {"fha", "box2d", 0x5ff88aef57586743ull},
    {"aha", "ideal", 0xfa1dbee8536e0e03ull},
    {"aha", "box2d", 0xadb268e7df84276dull},
    {"whca", "ideal", 0x273fc13c362f68a1ull},
    {"whca", "box2d", 0xd883e6679d468bf1ull},
};

struct FleetRun {
  std::uint64_t hash;
  long faults;
  long missions;
};

FleetRun run_fleet(const Recorded& c) {
  auto sim = test::sim_from_yaml(kFaultyFleet, {{"planner.name", c.planner}, {"dynamics", c.backend}});
  sim->run_until(kFaultyFleetSeconds);
  return {state_hash(*sim), sim->summary().faults_injected, sim->summary().missions_completed};
}

/// Compares a hash computed twice with its recorded row; prints the row to paste on a mismatch or when recording.
void check_recorded(const std::string& row_name, const std::string& row, std::uint64_t first, std::uint64_t second,
                    std::uint64_t recorded) {
  EXPECT_EQ(first, second) << row_name << ": two runs of the same scenario in one process end in different states";
  if (recording()) std::printf("    %s\n", row.c_str());
  EXPECT_EQ(first, recorded) << row_name << ": the final state changed (recorded " << hex(recorded) << ", now "
                             << hex(first) << "). If the change is deliberate, replace its row in "
                             << "tests/sim/determinism_test.cpp with\n    " << row
                             << "\n(HIGHWAYS_RECORD_HASHES=1 prints every row) and say why in the commit message";
}

class DeterminismFleet : public testing::TestWithParam<Recorded> {};

/// Shown by gtest for a failing case (instead of the row's bytes).
void PrintTo(const Recorded& r, std::ostream* os) { *os << r.planner << " on " << r.backend; }

std::string case_name(const testing::TestParamInfo<Recorded>& info) {
  return std::string(info.param.planner) + "_" + info.param.backend;
}

}  // namespace

TEST(Determinism, SameRunSameHash) {
  const std::uint64_t a = final_hash();
  const std::uint64_t b = final_hash();
  EXPECT_EQ(a, b);
  auto other = test::sim_from_yaml(kScenario, {{"seed", "2025"}});
  other->run_until(60.0);
  EXPECT_NE(state_hash(*other), a);
}

TEST(Determinism, FinalStateHashesToTheRecordedValue) {
  // Re-recorded when state_hash grew to cover the whole WorldState and the backend's state (the run itself did not
  // change: the old subset of fields still hashes to the old value 0xac0de551324294c0), and again when it grew to
  // cover the space-time index in its stored order, and again when it grew to cover Hub::silent_since and the
  // inactive_every cycle state (the run itself did not change), and again when it grew to cover the stall-priority
  // fields of VehicleRuntime (priority_planned, yield_after), and again when the stall-priority push marks, the
  // priority-release clocks and the group re-plan's seed times moved into VehicleRuntime and were hashed (the run
  // did not change: before they were hashed every recorded value still held), and again when the stall detector's
  // longest wait (WorldState::no_progress_max_*) was added and hashed (the runs' JSON, the new fields and timings
  // aside, equal the old binary's for the six planners on both backends and on the Kiva floors), and again when the
  // mission clock (VehicleRuntime::mission_since, WorldState::mission_time_max_*) was added and hashed (the same
  // check: the runs' JSON equal the old binary's apart from the new fields and timings).
  constexpr std::uint64_t kRecorded = 0x6bfdd8b04bf03755ull;
  const std::uint64_t h = final_hash();
  std::printf("final state hash: %s\n", hex(h).c_str());
  EXPECT_EQ(h, kRecorded) << "the final state changed. If the change of behaviour (or of what state_hash covers) is "
                             "deliberate, set kRecorded to the value printed above and say why in the commit message";
}

TEST_P(DeterminismFleet, FinalStateHashesToTheRecordedValue) {
  const Recorded& c = GetParam();
  const FleetRun a = run_fleet(c);
  const FleetRun b = run_fleet(c);
  // The fleet must exercise what the hash guards: faults were injected and vehicles completed missions.
  EXPECT_GT(a.faults, 0);
  EXPECT_GT(a.missions, 0);
  if (recording()) std::printf("    (%s on %s: %ld faults injected, %ld missions)\n", c.planner, c.backend, a.faults, a.missions);
  const std::string row = "{\"" + std::string(c.planner) + "\", \"" + c.backend + "\", " + hex(a.hash) + "},";
  check_recorded(std::string(c.planner) + " on " + c.backend, row, a.hash, b.hash, c.hash);
}

INSTANTIATE_TEST_SUITE_P(EveryPlannerBothBackends, DeterminismFleet, testing::ValuesIn(kFleetHashes), case_name);

// --- a warehouse floor: the 33x46 Kiva map (shelves, endpoints), AHA, both backends -------------------------------

const std::string kKiva = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/warehouse/kiva_33x46.yaml";
constexpr double kKivaSeconds = 20.0;

// Recorded final-state hashes of kiva_33x46.yaml with 60 vehicles after kKivaSeconds (20 s: with the lane prior
// the first mission ends after 10 s). Re-recorded when the Kiva scenarios set planner.aha.priority_max: 2, and when
// the stall fields moved into VehicleRuntime were hashed, and when it turned on congestion avoidance for AHA
// (session 15).
constexpr Recorded kKivaHashes[] = {
    {"aha", "ideal", 0x5dc0e4ec8d3e2bcdull},
    {"aha", "box2d", 0x420859f4fbb9cc5bull},
};

class DeterminismWarehouse : public testing::TestWithParam<Recorded> {};

TEST_P(DeterminismWarehouse, FinalStateHashesToTheRecordedValue) {
  const Recorded& c = GetParam();
  auto run = [&] {
    auto sim = make_simulator(load_scenario(
        kKiva, planner_catalog(), {{"planner.name", c.planner}, {"dynamics", c.backend}, {"vehicles.count", "60"}}));
    sim->run_until(kKivaSeconds);
    EXPECT_GT(sim->summary().missions_completed, 0);
    return state_hash(*sim);
  };
  const std::uint64_t a = run();
  const std::uint64_t b = run();
  const std::string row = "{\"" + std::string(c.planner) + "\", \"" + c.backend + "\", " + hex(a) + "},";
  check_recorded("kiva_33x46 " + std::string(c.planner) + " on " + c.backend, row, a, b, c.hash);
}

INSTANTIATE_TEST_SUITE_P(Kiva, DeterminismWarehouse, testing::ValuesIn(kKivaHashes), case_name);

}  // namespace hw
