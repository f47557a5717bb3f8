// Fault injection: failed vehicles, a late hub, lost grants and releases. The invariants must hold under each,
// and with temporary faults the fleet keeps completing missions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/core/input_error.hpp"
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

TEST(StallDetector, ReportsAHeadOnDeadlockOfThePlainPlanner) {
  // The plain planner ignores the other vehicle: two vehicles meeting head-on never get past each other.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [2, 5], heading: H, targets: [[9, 5]]}
    - {start: [9, 5], heading: H, targets: [[2, 5]]}
planner: {name: astar, replan_after: 2}
monitor: {stall_after: 10}
duration: 60
)");
  sim->run_until(60.0);
  const auto& stalls = sim->world().stalls;
  ASSERT_EQ(stalls.size(), 1u);
  auto v = stalls[0].vehicles;
  std::sort(v.begin(), v.end());
  EXPECT_EQ(v, (std::vector<int>{0, 1}));
  EXPECT_LT(stalls[0].cleared_s, 0.0);  // still stuck at the end
  EXPECT_EQ(sim->summary().stalls_open, 1);
}

TEST(StallDetector, NoStallWhenTheWayIsFree) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 1]}
    - {start: [11, 11]}
monitor: {stall_after: 10}
duration: 100
)");
  sim->run_until(100.0);
  EXPECT_TRUE(sim->world().stalls.empty());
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

INSTANTIATE_TEST_SUITE_P(Densities, RigidFleetUnderFaults, ::testing::Values(100, 200));

}  // namespace hw
