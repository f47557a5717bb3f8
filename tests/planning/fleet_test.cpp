// The fleet test of the issue: 20x20 torus, 100 vehicles, 200 s, three seeds, ideal dynamics. The speed comparison
// is tuned against tuned (issue 13): every planner runs with its Table 1 values (assets/results/tune_<planner>.yaml,
// tuned on this size on seeds 1-3), on seeds 11-13 that no tuning used.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

// The tuned values of `planner` (Table 1: `highways tune` output), as overrides planner.<planner>.<key>=<value>.
std::vector<Override> tuned_values(const std::string& planner) {
  const std::string file = std::string(HIGHWAYS_SOURCE_DIR) + "/assets/results/tune_" + planner + ".yaml";
  const YAML::Node params = YAML::LoadFile(file)["planner"][planner];
  std::vector<Override> out;
  for (const auto& kv : params) {
    out.push_back({"planner." + planner + "." + kv.first.as<std::string>(), kv.second.as<std::string>()});
  }
  EXPECT_FALSE(out.empty()) << file << " has no tuned values for " << planner;
  return out;
}

RunSummary run_fleet(const std::string& planner, int seed, bool congestion, bool tuned = false) {
  std::vector<Override> o = {{"planner.name", planner}, {"seed", std::to_string(seed)}, {"dynamics", "ideal"}};
  if (congestion) o.push_back({"planner.congestion.enabled", "true"});
  if (tuned) {
    for (Override& t : tuned_values(planner)) o.push_back(std::move(t));
  }
  const Scenario sc = load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/default.yaml", planner_catalog(), o);
  EXPECT_EQ(sc.grid_size, 20);
  EXPECT_EQ(sc.vehicle_count, 100);
  EXPECT_DOUBLE_EQ(sc.duration, 200.0);
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  return sim->summary();
}

class FleetSeeds : public ::testing::TestWithParam<int> {};
class TunedFleetSeeds : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(TunedFleetSeeds, TunedAhaIsFasterThanTunedFhaRbaAndMyopic) {
  const int seed = GetParam();
  const double aha = run_fleet("aha", seed, false, true).avg_speed;
  const double fha = run_fleet("fha", seed, false, true).avg_speed;
  const double rba = run_fleet("rba", seed, false, true).avg_speed;
  const double myopic = run_fleet("myopic", seed, false, true).avg_speed;
  RecordProperty("fha", std::to_string(fha));
  EXPECT_GT(aha, fha) << "seed " << seed;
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

INSTANTIATE_TEST_SUITE_P(Seeds, TunedFleetSeeds, ::testing::Values(11, 12, 13),
                         [](const ::testing::TestParamInfo<int>& info) { return "seed" + std::to_string(info.param); });
INSTANTIATE_TEST_SUITE_P(Seeds, FleetSeeds, ::testing::Values(1, 2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return "seed" + std::to_string(info.param); });

}  // namespace hw
