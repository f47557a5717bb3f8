// The stall detector: groups of neighbouring vehicles that made no progress toward their targets for
// monitor.stall_after seconds, reported as one event each and cleared when they move on.
#include <gtest/gtest.h>

#include <algorithm>

#include "src/sim/stall_detector.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {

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

TEST(StallDetector, GroupsStalledNeighboursIntoOneEventAndALoneVehicleIntoAnother) {
  // Three vehicles with targets: 0 and 1 side by side, 2 far away. After one step none has left its cell, so
  // with the clock moved past stall_after every one of them is stalled.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [4, 4], targets: [[10, 4]]}
    - {start: [5, 4], targets: [[10, 8]]}
    - {start: [15, 15], targets: [[1, 15]]}
monitor: {stall_after: 5}
duration: 10
)");
  sim->step();  // one hub round: the hub's occupant map is filled in
  WorldState w = sim->world();
  w.time = 6.0;
  update_stalls(sim->model(), w);
  ASSERT_EQ(w.stalls.size(), 2u);
  auto first = w.stalls[0].vehicles;
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, (std::vector<int>{0, 1}));
  EXPECT_EQ(w.stalls[1].vehicles, (std::vector<int>{2}));
  EXPECT_EQ(w.stalls[0].detected_s, 6.0);
  // Vehicle 1 gets closer to its target: its event stays open while vehicle 0 is still stalled.
  w.states[1].x += 1.0;
  w.time = 7.0;
  update_stalls(sim->model(), w);
  EXPECT_EQ(w.stalls[0].open, 1);
  EXPECT_LT(w.stalls[0].cleared_s, 0.0);
  // Progress made just now does not count as stalled before stall_after has passed again.
  EXPECT_EQ(w.vehicles[1].stall_event, -1);
}

}  // namespace hw
