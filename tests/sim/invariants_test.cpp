// Safety invariants I1-I3 on a dense random fleet: zero violations whatever the planner does.
#include <gtest/gtest.h>

#include "tests/sim/sim_test_util.hpp"

namespace hw {

class DenseFleet : public ::testing::TestWithParam<int> {};

TEST_P(DenseFleet, NoInvariantViolationsOn40x40At40Percent) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 40}
dynamics: ideal
vehicles: {count: 640}
planner: {name: astar, replan_after: 2}
duration: 300
)",
                                 {{"seed", std::to_string(GetParam())}});
  sim->set_strict(true);  // throws SafetyAbort with the first violation's description
  ASSERT_NO_THROW(sim->run_until(300.0));
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.reservation_overlaps, 0);
  EXPECT_EQ(s.safety.footprint_outside, 0);
  EXPECT_EQ(s.safety.cannot_stop, 0);
  EXPECT_GT(s.missions_completed, 0);  // the fleet did move
}

INSTANTIATE_TEST_SUITE_P(Seeds, DenseFleet, ::testing::Values(1, 2, 3),
                         [](const auto& info) { return "seed_" + std::to_string(info.param); });

}  // namespace hw
