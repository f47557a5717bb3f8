// The fleet test of the issue: 20x20 torus, 100 vehicles, 200 s, three seeds, ideal dynamics.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

RunSummary run_fleet(const std::string& planner, int seed, bool congestion) {
  std::vector<Override> o = {{"planner.name", planner}, {"seed", std::to_string(seed)}, {"dynamics", "ideal"}};
  if (congestion) o.push_back({"planner.congestion.enabled", "true"});
  const Scenario sc = load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/default.yaml", planner_catalog(), o);
  EXPECT_EQ(sc.grid_size, 20);
  EXPECT_EQ(sc.vehicle_count, 100);
  EXPECT_DOUBLE_EQ(sc.duration, 200.0);
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  return sim->summary();
}

class FleetSeeds : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(FleetSeeds, AhaIsFasterThanRbaAndMyopic) {
  const int seed = GetParam();
  const double aha = run_fleet("aha", seed, false).avg_speed;
  const double rba = run_fleet("rba", seed, false).avg_speed;
  const double myopic = run_fleet("myopic", seed, false).avg_speed;
  RecordProperty("aha", std::to_string(aha));
  RecordProperty("rba", std::to_string(rba));
  RecordProperty("myopic", std::to_string(myopic));
  EXPECT_GT(aha, rba) << "seed " << seed;
  EXPECT_GT(aha, myopic) << "seed " << seed;
}

TEST_P(FleetSeeds, FhaHasNoSafetyViolations) {
  const RunSummary s = run_fleet("fha", GetParam(), false);
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.missions_completed, 0);
}

TEST_P(FleetSeeds, EveryPlannerWithCongestionAvoidanceHasNoSafetyViolations) {
  for (const char* p : {"astar", "myopic", "rba", "fha", "aha"}) {
    const RunSummary s = run_fleet(p, GetParam(), true);
    EXPECT_EQ(s.safety.total(), 0) << p;
    EXPECT_GT(s.missions_completed, 0) << p;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, FleetSeeds, ::testing::Values(1, 2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return "seed" + std::to_string(info.param); });

}  // namespace hw
