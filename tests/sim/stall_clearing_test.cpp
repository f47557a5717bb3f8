// The stall detector on the standard scenario: AHA's stall re-planning (t-hat) alone clears every group it reports;
// with stall priority (the default) no group is reported at all.
#include <gtest/gtest.h>

#include <filesystem>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {

class StallClearing : public ::testing::TestWithParam<int> {};

TEST_P(StallClearing, AhaClearsEveryStalledGroupOnTheDefaultScenario) {
  const auto path = std::filesystem::path(HIGHWAYS_SOURCE_DIR) / "scenarios" / "default.yaml";
  // Stall priority off: this checks the re-planning after t-hat on its own.
  const Scenario sc = load_scenario(path.string(), planner_catalog(), {{"dynamics", "ideal"}, {"planner.name", "aha"},
                                                    {"planner.aha.priority_after", "0"},
                                                    {"seed", std::to_string(GetParam())}});
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  // The fleet must stall at all, or the check below passes vacuously.
  ASSERT_FALSE(sim->world().stalls.empty()) << "no stall was reported on seed " << GetParam();
  const double limit = 2.0 * sc.monitor.stall_after;  // a group must clear within this long of being reported, s
  for (const StallEvent& e : sim->world().stalls) {
    const double end = e.cleared_s < 0 ? sim->world().time : e.cleared_s;
    EXPECT_LT(end - e.detected_s, limit) << e.vehicles.size() << " vehicles stalled from t=" << e.detected_s
                                         << " s" << (e.cleared_s < 0 ? " to the end" : "");
  }
}

TEST_P(StallClearing, WithStallPriorityAhaReportsNoStallOnTheDefaultScenario) {
  const auto path = std::filesystem::path(HIGHWAYS_SOURCE_DIR) / "scenarios" / "default.yaml";
  const Scenario sc = load_scenario(path.string(), planner_catalog(), {{"dynamics", "ideal"}, {"planner.name", "aha"},
                                                    {"seed", std::to_string(GetParam())}});
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  EXPECT_TRUE(sim->world().stalls.empty()) << sim->world().stalls.size() << " stall events on seed " << GetParam();
  EXPECT_EQ(sim->summary().safety.total(), 0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, StallClearing, ::testing::Values(1, 2, 3),
                         [](const auto& info) { return "seed_" + std::to_string(info.param); });

}  // namespace hw
