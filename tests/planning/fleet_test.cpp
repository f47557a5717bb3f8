// The fleet test of the issue: 20x20 torus, 100 vehicles, 200 s, three seeds, ideal dynamics. The speed comparison
// is tuned against tuned (issue 13): every planner runs with its Table 1 values (the per-planner blocks of
// scenarios/paper/fig11_base.yaml, tuned on this size on seeds 1-3), on seeds 11-13 that no tuning used.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

// One planner on a 20x20 torus with 100 vehicles for 200 s, ideal dynamics: `scenario` is scenarios/default.yaml
// (AHA hand-tuned, the others at their defaults) or scenarios/paper/fig11_base.yaml (every planner with its Table 1
// values, its per-planner block; CA off).
RunSummary run_fleet(const std::string& scenario, const std::string& planner, int seed, bool congestion = false) {
  std::vector<Override> o = {{"planner.name", planner}, {"seed", std::to_string(seed)}, {"dynamics", "ideal"}};
  if (congestion) o.push_back({"planner.congestion.enabled", "true"});
  const Scenario sc = load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/" + scenario, planner_catalog(), o);
  EXPECT_EQ(sc.grid_size, 20);
  EXPECT_EQ(sc.vehicle_count, 100);
  EXPECT_DOUBLE_EQ(sc.duration, 200.0);
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  return sim->summary();
}

RunSummary run_tuned_fleet(const std::string& planner, int seed) {
  return run_fleet("paper/fig11_base.yaml", planner, seed);
}

class FleetSeeds : public ::testing::TestWithParam<int> {};
class TunedFleetSeeds : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(TunedFleetSeeds, TunedAhaIsFasterThanTunedFhaRbaAndMyopic) {
  const int seed = GetParam();
  const double aha = run_tuned_fleet("aha", seed).avg_speed;
  const double fha = run_tuned_fleet("fha", seed).avg_speed;
  const double rba = run_tuned_fleet("rba", seed).avg_speed;
  const double myopic = run_tuned_fleet("myopic", seed).avg_speed;
  RecordProperty("fha", std::to_string(fha));
  EXPECT_GT(aha, fha) << "seed " << seed;
  RecordProperty("aha", std::to_string(aha));
  RecordProperty("rba", std::to_string(rba));
  RecordProperty("myopic", std::to_string(myopic));
  EXPECT_GT(aha, rba) << "seed " << seed;
  EXPECT_GT(aha, myopic) << "seed " << seed;
}

TEST_P(FleetSeeds, FhaHasNoSafetyViolations) {
  const RunSummary s = run_fleet("default.yaml", "fha", GetParam());
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.missions_completed, 0);
}

TEST_P(FleetSeeds, EveryPlannerWithCongestionAvoidanceHasNoSafetyViolations) {
  for (const char* p : {"astar", "myopic", "rba", "fha", "aha"}) {
    const RunSummary s = run_fleet("default.yaml", p, GetParam(), true);
    EXPECT_EQ(s.safety.total(), 0) << p;
    EXPECT_GT(s.missions_completed, 0) << p;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TunedFleetSeeds, ::testing::Values(11, 12, 13),
                         [](const ::testing::TestParamInfo<int>& info) { return "seed" + std::to_string(info.param); });
INSTANTIATE_TEST_SUITE_P(Seeds, FleetSeeds, ::testing::Values(1, 2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return "seed" + std::to_string(info.param); });

}  // namespace hw
