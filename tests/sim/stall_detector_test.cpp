// The stall detector: groups of neighbouring vehicles that made no progress toward their targets for
// monitor.stall_after seconds, reported as one event each and cleared when they move on.
#include <gtest/gtest.h>

#include <algorithm>

#include "src/sim/missions.hpp"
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
  EXPECT_EQ(sim->summary().stalls_open_standing, 1);  // a lock: both stand where they last got closer
  // The longest wait is the lock's: from before its report (stalled 10 s at detected_s) to the run's end.
  const RunSummary s = sim->summary();
  EXPECT_GE(s.no_progress_max_s, 60.0 - stalls[0].detected_s + 10.0 - 1.0);
  EXPECT_LE(s.no_progress_max_s, 60.0);
  EXPECT_TRUE(s.no_progress_max_vehicle == 0 || s.no_progress_max_vehicle == 1);
  EXPECT_GE(s.no_progress_max_at_s, 59.0);
}

TEST(StallDetector, ADetourAroundAWallIsProgress) {
  // Target [0, 2] lies just beyond a wall (row 1, columns 0-14): the route runs 15 cells east, two north and 15
  // back west, so the Manhattan distance only grows for the first ~20 s. The route length shrinks every cell, so
  // the detector (route length on maps with obstacles) reports nothing; with the Manhattan distance it would report
  // a stall after 10 s.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20, wrap: false, obstacles: [[0, 1], [1, 1], [2, 1], [3, 1], [4, 1], [5, 1], [6, 1], [7, 1], [8, 1], [9, 1], [10, 1], [11, 1], [12, 1], [13, 1], [14, 1]]}
dynamics: ideal
vehicles:
  list:
    - {start: [0, 0], heading: H, targets: [[0, 2]]}
monitor: {stall_after: 10}
duration: 80
)");
  sim->run_until(80.0);
  EXPECT_EQ(sim->summary().missions_completed, 1);
  EXPECT_TRUE(sim->world().stalls.empty());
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
  EXPECT_LT(sim->summary().no_progress_max_s, 10.0);  // some seconds of turning and waiting for a mission at most
}

TEST(StallDetector, GroupsStalledNeighboursIntoOneEventAndALoneVehicleIntoAnother) {
  // Four vehicles with targets: a row 0 - 2 - 1 at (4, 4), (5, 4), (6, 4) (vehicle 1 reaches vehicle 0 only
  // through vehicle 2, which has the higher index), and vehicle 3 far away. After one step none has left its cell,
  // so with the clock moved past stall_after every one of them is stalled.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [4, 4], targets: [[4, 10]]}
    - {start: [6, 4], targets: [[10, 8]]}
    - {start: [5, 4], targets: [[5, 12]]}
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
  EXPECT_EQ(first, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(w.stalls[0].open, 3);
  EXPECT_EQ(w.stalls[1].vehicles, (std::vector<int>{3}));
  EXPECT_EQ(w.stalls[0].detected_s, 6.0);
  // The longest wait so far: every vehicle's clock reads 6 s less its last progress; the first such vehicle wins.
  const double since0 = w.vehicles[0].last_progress;
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 6.0 - since0);
  EXPECT_EQ(w.no_progress_max_vehicle, 0);
  EXPECT_EQ(w.no_progress_max_at_s, 6.0);
  // Vehicle 1 gets closer to its target: it leaves the event, which stays open while the others are stalled.
  w.states[1].x += 1.0;
  w.time = 7.0;
  update_stalls(sim->model(), w);
  EXPECT_EQ(w.vehicles[1].stall_event, -1);
  EXPECT_EQ(w.stalls[0].open, 2);
  EXPECT_LT(w.stalls[0].cleared_s, 0.0);
  // Back beside vehicle 2 and stalled again: it rejoins the open event of its stalled neighbour.
  w.states[1].x -= 1.0;
  w.time = 12.5;
  update_stalls(sim->model(), w);
  EXPECT_EQ(w.stalls.size(), 2u);
  EXPECT_EQ(w.vehicles[1].stall_event, 0);
  EXPECT_EQ(w.stalls[0].open, 3);
  EXPECT_EQ(w.stalls[0].vehicles.size(), 3u);  // listed once
  // Vehicle 1 progressed at 7 s; the others have waited since the start: the longest wait grows with them.
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 12.5 - since0);
  EXPECT_EQ(w.no_progress_max_at_s, 12.5);
}

TEST(StallDetector, TheLongestWaitIsKeptAfterItEnds) {
  // A vehicle that waited 8 s and then moved on: the run's longest wait stays 8 s while a shorter one runs.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [4, 4], targets: [[4, 10]]}
    - {start: [15, 15], targets: [[1, 15]]}
duration: 10
)");
  sim->step();
  WorldState w = sim->world();
  const double since = w.vehicles[0].last_progress;
  w.time = since + 8.0;
  update_stalls(sim->model(), w);
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 8.0);
  w.states[0].y += 1.0;  // vehicle 0 gets closer; vehicle 1 does too, so no clock runs past 8 s
  w.states[1].x += 1.0;  // (the torus way round: 15 -> 1 is 6 cells east)
  w.time = since + 9.0;
  update_stalls(sim->model(), w);
  w.time = since + 12.0;  // 3 s since both progressed
  update_stalls(sim->model(), w);
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 8.0);
  EXPECT_EQ(w.no_progress_max_at_s, since + 8.0);
  // A vehicle without a target has no clock.
  w.vehicles[1].has_target = false;
  w.vehicles[1].last_progress = -100.0;
  w.time = since + 13.0;
  update_stalls(sim->model(), w);
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 8.0);
}

TEST(StallDetector, TheMissionClockRunsWhileTheVehicleCrawls) {
  // A vehicle that gets closer now and then has short waits, but its mission time keeps growing until it
  // arrives; the arrival records the finished mission exactly, and the next mission's clock starts there.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [4, 4], targets: [[4, 10], [4, 4]]}
    - {start: [15, 15], targets: [[1, 15]]}
duration: 10
)");
  sim->step();
  WorldState w = sim->world();
  EXPECT_EQ(w.vehicles[0].mission_since, 0.0);
  w.vehicles[1].has_target = false;  // vehicle 1 stays out of the figures
  // Vehicle 0 crawls: one cell closer every 8 s (readings every 4 s), so each reading finds it 4 s or 0 s past its last progress.
  const double ys[] = {4, 5, 5, 6, 6, 7, 7, 8, 8, 9};
  for (int k = 0; k < 10; ++k) {
    w.states[0].y = ys[k] + 0.5;
    w.time = 4.0 * (k + 1);
    update_stalls(sim->model(), w);
  }
  EXPECT_DOUBLE_EQ(w.no_progress_max_s, 4.0);    // read when the next cell is not reached yet
  EXPECT_DOUBLE_EQ(w.mission_time_max_s, 40.0);  // but has been on its mission since 0 s
  EXPECT_EQ(w.mission_time_max_vehicle, 0);
  EXPECT_EQ(w.mission_time_max_at_s, 40.0);
  // It arrives at 41.25 s: the finished mission counts exactly; the next one starts then.
  w.states[0].y = 10.5;
  w.time = 41.25;
  ASSERT_TRUE(complete_mission_if_arrived(sim->model(), w, 0));
  EXPECT_DOUBLE_EQ(w.mission_time_max_s, 41.25);
  EXPECT_EQ(w.mission_time_max_at_s, 41.25);
  EXPECT_EQ(w.vehicles[0].mission_since, 41.25);
  w.time = 50.0;
  update_stalls(sim->model(), w);
  EXPECT_DOUBLE_EQ(w.mission_time_max_s, 41.25);  // 8.75 s into the next mission: the maximum stays
  // A vehicle that is not working (failed) restarts its clock: its mission is timed from its return.
  w.vehicles[0].active = false;
  w.time = 100.0;
  update_stalls(sim->model(), w);
  EXPECT_EQ(w.vehicles[0].mission_since, 100.0);
  w.vehicles[0].active = true;
  w.time = 120.0;
  update_stalls(sim->model(), w);
  EXPECT_DOUBLE_EQ(w.mission_time_max_s, 41.25);  // 20 s since its return
}

TEST(StallDetector, AStallIsStandingOnlyWhileItsVehiclesStayWhereTheyLastGotCloser) {
  // Vehicle 0 gets two cells closer, then stands; vehicle 1 drives three cells away from its target. After
  // 12 s without progress both are stalled (two events, far apart), but only vehicle 0's event is standing.
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [4, 4], targets: [[4, 12]]}
    - {start: [15, 15], targets: [[1, 15]]}
monitor: {stall_after: 10}
duration: 10
)");
  sim->step();
  WorldState w = sim->world();
  const double t0 = w.time;
  w.states[0].y = 6.5;  // two cells closer: progress, at [4, 6]
  w.time = t0 + 1.0;
  update_stalls(sim->model(), w);
  for (int k = 2; k <= 13; ++k) {
    w.states[1].x = std::max(15.5 - k, 12.5);  // three cells west, away from [1, 15] (6 cells east round the torus)
    w.time = t0 + k;
    update_stalls(sim->model(), w);
  }
  ASSERT_GE(w.vehicles[0].stall_event, 0);
  ASSERT_GE(w.vehicles[1].stall_event, 0);
  ASSERT_NE(w.vehicles[0].stall_event, w.vehicles[1].stall_event);
  EXPECT_EQ(standing_stalls_open(sim->model(), w), 1);
  // Shuffling to a neighbouring cell that is no closer still counts as standing; two cells away does not.
  w.states[0].x = 5.5;
  EXPECT_EQ(standing_stalls_open(sim->model(), w), 1);
  w.states[0].x = 6.5;
  EXPECT_EQ(standing_stalls_open(sim->model(), w), 0);
  // A cleared event is not open, standing or not.
  w.states[0].x = 4.5;
  w.stalls[w.vehicles[0].stall_event].cleared_s = w.time;
  EXPECT_EQ(standing_stalls_open(sim->model(), w), 0);
}

}  // namespace hw
