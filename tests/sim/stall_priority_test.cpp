// Stall priority: the order of the priority vehicles, the push of a vehicle off a priority vehicle's path into a
// refuge (with the vehicles ahead of it on the push's route), the vehicle standing in a priority vehicle's next cell,
// and a kiva gridlock that stays open without the mechanism and clears with it.
#include "src/sim/stall_priority.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning/planner_factory.hpp"
#include "src/core/scenario.hpp"
#include "src/sim/executive.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

// A bounded 7 x 3 floor: the corridor is row 1; the only side cell is the pocket [4, 2].
constexpr const char* kCorridor = R"(
grid: {size: 7, wrap: false, obstacles: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0], [6, 0],
                                         [0, 2], [1, 2], [2, 2], [3, 2], [5, 2], [6, 2]]}
dynamics: ideal
vehicles:
  list:
    - {start: [0, 1], heading: H, targets: [[6, 1]]}
    - {start: [2, 1], heading: H, targets: [[0, 1]]}
    - {start: [3, 1], heading: H, targets: [[1, 1]]}
planner: {name: aha}
duration: 10
)";

struct Fixture : test::StandingFleet {
  using StandingFleet::StandingFleet;
  // Vehicle v publishes `moves` decisions from its start (heading H), at time 0.
  void publish(int v, std::vector<Decision> moves) {
    const Cell c = sc.vehicles[v].start;
    w.hub.publish(v, make_trajectory(grid, {c, Orient::H}, 0.0, moves, {}, sc.limits));
  }
  std::vector<Cell> cells_of(const Trajectory& tr) const {
    std::vector<Cell> out;
    for (const TrajStep& s : tr.steps)
      if (out.empty() || !(out.back() == s.s.cell)) out.push_back(s.s.cell);
    return out;
  }
};

}  // namespace

TEST(StallPriority, OldestFirstThenByIndexAtMostTheCapAndYieldToIsThePrefix) {
  Fixture f(kCorridor);
  f.w.time = 100.0;
  // Vehicle 0 without progress for 20 s, 1 for 40 s, 2 for 5 s: with after = 10, the order is 1, 0.
  f.w.vehicles[0].last_progress = 80.0;
  f.w.vehicles[1].last_progress = 60.0;
  f.w.vehicles[2].last_progress = 95.0;
  f.w.vehicles[2].priority_planned = true;  // lost priority (never had it): cleared
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{1, 0}));
  EXPECT_EQ(p.rank(1), 0);
  EXPECT_EQ(p.rank(0), 1);
  EXPECT_EQ(p.rank(2), -1);
  EXPECT_TRUE(p.yield_to(1).empty());
  EXPECT_EQ(std::vector<int>(p.yield_to(0).begin(), p.yield_to(0).end()), (std::vector<int>{1}));
  EXPECT_EQ(std::vector<int>(p.yield_to(2).begin(), p.yield_to(2).end()), (std::vector<int>{1, 0}));
  EXPECT_FALSE(f.w.vehicles[2].priority_planned);
  // Equal ages: by index. Off (after = 0): nobody.
  f.w.vehicles[0].last_progress = 60.0;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  p.update(f.m, f.w, 0.0);
  EXPECT_TRUE(p.order().empty());
}

TEST(StallPriority, NoMoreThanTheCapHoldPriority) {
  std::string yaml = "grid: {size: 12}\ndynamics: ideal\nvehicles:\n  list:\n";
  for (int v = 0; v < kDefaultPriorityMax + 3; ++v)
    yaml += "    - {start: [" + std::to_string(v) + ", 0], heading: H, targets: [[" + std::to_string(v) + ", 5]]}\n";
  yaml += "planner: {name: aha}\nduration: 10\n";
  Fixture f(yaml.c_str());
  f.w.time = 100.0;
  for (int v = 0; v < kDefaultPriorityMax + 3; ++v) f.w.vehicles[v].last_progress = 50.0 + v;  // 0 is the oldest
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  ASSERT_EQ(static_cast<int>(p.order().size()), kDefaultPriorityMax);
  for (int k = 0; k < kDefaultPriorityMax; ++k) EXPECT_EQ(p.order()[k], k);
  // planner.NAME.priority_max lowers the cap: the two oldest only; the others lose priority.
  f.opt.priority_max = 2;
  f.w.vehicles[3].priority_planned = true;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  EXPECT_EQ(p.rank(3), -1);
  EXPECT_FALSE(f.w.vehicles[3].priority_planned);
}

TEST(StallPriority, APushRunsAheadAlongThePathAndStepsAsideIntoTheFreeCell) {
  Fixture f(kCorridor);
  f.w.time = 0.0;
  f.w.vehicles[0].last_progress = -20.0;  // vehicle 0 has priority
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  ASSERT_EQ(p.rank(0), 0);
  // Vehicle 0 drives east along the corridor, through vehicles 1 ([2,1]) and 2 ([3,1]).
  f.publish(0, {Decision::E, Decision::E, Decision::E, Decision::E, Decision::E, Decision::E});
  f.publish(1, {Decision::W, Decision::W});
  f.publish(2, {Decision::W, Decision::W});
  p.record_paths(f.m, f.w);
  ASSERT_EQ(p.path(0).size(), 7u);
  std::vector<Yielder> ys;
  p.find_yielders(f.m, f.w, ys);
  ASSERT_EQ(ys.size(), 2u);
  EXPECT_EQ(ys[0].vehicle, 1);
  EXPECT_EQ(ys[0].to, 0);
  EXPECT_EQ(ys[1].vehicle, 2);
  // Vehicle 2 ([3,1]) runs on to [4,1] and turns into the side cell [4,2]: never back toward vehicle 0.
  std::vector<Push> chain;
  ASSERT_TRUE(p.plan_push(f.m, f.w, 2, 0, chain));
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].vehicle, 2);
  EXPECT_EQ(f.cells_of(chain[0].trajectory), (std::vector<Cell>{{3, 1}, {4, 1}, {4, 2}}));
  EXPECT_EQ(chain[0].trajectory.steps.back().d, Decision::Wait);
  // Vehicle 1 ([2,1]): vehicle 2 ahead of it on the route is pushed on into [4,2], and 1 takes 2's cell [3,1].
  ASSERT_TRUE(p.plan_push(f.m, f.w, 1, 0, chain));
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].vehicle, 2);  // front first
  EXPECT_EQ(f.cells_of(chain[0].trajectory), (std::vector<Cell>{{3, 1}, {4, 1}, {4, 2}}));
  EXPECT_EQ(chain[1].vehicle, 1);
  EXPECT_EQ(f.cells_of(chain[1].trajectory), (std::vector<Cell>{{2, 1}, {3, 1}}));
  // The priority vehicle itself, or a vehicle off its path, is not pushed.
  EXPECT_FALSE(p.plan_push(f.m, f.w, 0, 0, chain));
  EXPECT_TRUE(chain.empty());
}

TEST(StallPriority, APushMovesTheVehicleInTheSideCellOnIntoTheFreeCellBehindIt) {
  // A 7 x 7 floor: the corridor is row 1; the side pocket [4,2]-[4,3] is a dead end. Vehicle 0 (priority) drives
  // east along the corridor through vehicle 1 at [4,1]; vehicle 2 stands in [4,2], off the path, and [4,3] is free.
  std::string obstacles;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i)
      if (j != 1 && !(i == 4 && (j == 2 || j == 3)))
        obstacles += (obstacles.empty() ? "[" : ", [") + std::to_string(i) + ", " + std::to_string(j) + "]";
  const std::string yaml = "grid: {size: 7, wrap: false, obstacles: [" + obstacles + R"(]}
dynamics: ideal
vehicles:
  list:
    - {start: [0, 1], heading: H, targets: [[6, 1]]}
    - {start: [4, 1], heading: H, targets: [[0, 1]]}
    - {start: [4, 2], heading: H, targets: [[0, 1]]}
planner: {name: aha}
duration: 10
)";
  Fixture f(yaml.c_str());
  f.w.vehicles[0].last_progress = -20.0;
  f.w.states[2].theta = orient_angle(Orient::V);  // vehicle 2 faces along the pocket: its push starts with the move
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  f.publish(0, {Decision::E, Decision::E, Decision::E, Decision::E, Decision::E, Decision::E});
  p.record_paths(f.m, f.w);
  // Vehicle 1 can leave the path only into [4,2]; vehicle 2 there moves on into [4,3], and 1 takes [4,2].
  std::vector<Push> chain;
  ASSERT_TRUE(p.plan_push(f.m, f.w, 1, 0, chain));
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].vehicle, 2);
  EXPECT_EQ(f.cells_of(chain[0].trajectory), (std::vector<Cell>{{4, 2}, {4, 3}}));
  EXPECT_EQ(chain[1].vehicle, 1);
  EXPECT_EQ(f.cells_of(chain[1].trajectory), (std::vector<Cell>{{4, 1}, {4, 2}}));
  // Once vehicle 2 carries out its push it is not pushed again (nor part of another push) until it has planned.
  EXPECT_TRUE(p.pushable(f.w, 2));
  adopt_plan(f.m, f.w, 2, {chain[0].trajectory, true, 0}, {{4, 2}, Orient::V});
  p.note_push(f.w, 2);
  ASSERT_TRUE(can_plan_now(f.w, 2));  // at rest at the start of its move
  EXPECT_TRUE(p.pushing(f.w, 2));
  EXPECT_FALSE(p.pushable(f.w, 2));
  EXPECT_FALSE(p.plan_push(f.m, f.w, 1, 0, chain));  // [4,2] is held by a vehicle that cannot be pushed on now
  ++f.w.vehicles[2].plans;                           // it has planned again since
  EXPECT_FALSE(p.pushing(f.w, 2));
}

TEST(StallPriority, TheVehicleInThePriorityVehiclesNextCellYieldsEvenIfItsPlanLeavesInTime) {
  // Vehicle 0 (priority, [0,1]) waits 5 s, then drives east; vehicle 1 stands in [1,1], the next cell of 0's path,
  // and has published that it drives on east at once (so its stays never meet 0's): it still must yield, as it
  // may be waiting for a cell that is not freed.
  Fixture f(kCorridor);
  f.w.vehicles[0].last_progress = -20.0;
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  f.w.hub.publish(0, make_trajectory(f.grid, {{0, 1}, Orient::H}, 0.0, {Decision::Wait, Decision::E, Decision::E},
                                     {5.0}, f.sc.limits));
  f.w.hub.publish(1, make_trajectory(f.grid, {{2, 1}, Orient::H}, 0.0, {Decision::E, Decision::E}, {}, f.sc.limits));
  // Vehicle 1 is placed in [1,1] (the fixture put it at [2,1]); vehicle 2 stays at [3,1] with nothing published.
  f.w.states[1].x = cell_centre(1);
  f.w.hub.set_occupants(std::vector<int>{f.grid.index({0, 1}), f.grid.index({1, 1}), f.grid.index({3, 1})});
  p.record_paths(f.m, f.w);
  ASSERT_GE(p.path(0).size(), 2u);
  ASSERT_EQ(p.path(0)[1], f.grid.index({1, 1}));
  std::vector<Yielder> ys;
  p.find_yielders(f.m, f.w, ys);
  ASSERT_EQ(ys.size(), 1u);
  EXPECT_EQ(ys[0].vehicle, 1);
  EXPECT_EQ(ys[0].to, 0);
}

TEST(StallPriority, NoPushWhenTheOnlyWayOutIsBackTowardThePriorityVehicle) {
  // Vehicle 0 drives west from [6,1] toward [0,1]; vehicle 1 at [2,1] could only reach the pocket [4,2] by
  // driving toward vehicle 0, and ahead of it ([1,1], [0,1]) there is no side cell.
  Fixture f(R"(
grid: {size: 7, wrap: false, obstacles: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0], [6, 0],
                                         [0, 2], [1, 2], [2, 2], [3, 2], [5, 2], [6, 2]]}
dynamics: ideal
vehicles:
  list:
    - {start: [6, 1], heading: H, targets: [[0, 1]]}
    - {start: [2, 1], heading: H, targets: [[6, 1]]}
planner: {name: aha}
duration: 10
)");
  f.w.vehicles[0].last_progress = -20.0;
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  f.publish(0, {Decision::W, Decision::W, Decision::W, Decision::W, Decision::W, Decision::W});
  p.record_paths(f.m, f.w);
  std::vector<Push> chain;
  EXPECT_FALSE(p.plan_push(f.m, f.w, 1, 0, chain));
}

}  // namespace hw

namespace hw {

// A known gridlock: kiva_33x46 in unit time, 50 vehicles, 150 s. Without stall priority stalls are still open at
// the end (WHCA* seed 4: 3, AHA seed 3: 4 when this test was written); with it none is, and nothing is unsafe.
TEST(StallPriorityKiva, GridlocksOpenWithoutItAreClearedWithIt) {
  // Stalls reported late in a run may still be clearing; the ones reported before 200 s must be gone at 300 s with
  // stall priority, and without it at least one of them is a lock that never clears (seeds found by searching
  // seeds 1-6 for such locks with priority_after = 0).
  auto open_before = [](const Simulator& sim, double t) {
    int n = 0;
    for (const StallEvent& e : sim.world().stalls) n += e.cleared_s < 0.0 && e.detected_s < t;
    return n;
  };
  for (const auto& [planner, seed] : {std::pair<std::string, long long>{"whca", 1}, {"aha", 5}}) {
    SCOPED_TRACE(planner);
    RunOptions o;
    o.planner = planner;
    o.vehicles = planner == "whca" ? 50 : 100;
    o.duration = 300;
    o.seed = seed;
    // AHA's lock was found with the lane prior on rows and columns (lane_cost 2, the Kiva scenarios' setting until
    // they priced the columns only) and without congestion avoidance (on in the unit-time scenario since session
    // 15); with either of those this seed does not lock, so the test pins both.
    const std::vector<std::string> lanes =
        planner == "aha" ? std::vector<std::string>{"planner.aha.lane_cost=2", "planner.aha.lane_cost_rows=-1",
                                                    "planner.aha.congestion.enabled=0"}
                         : std::vector<std::string>{"planner.whca.congestion.enabled=0"};
    o.sets = lanes;
    o.sets.push_back("planner." + planner + ".priority_after=0");
    auto off = make_simulator(load_with_options(HIGHWAYS_SOURCE_DIR "/scenarios/warehouse/kiva_33x46_unit_time.yaml", o));
    off->run_until(300.0);
    EXPECT_GT(open_before(*off, 200.0), 0);
    o.sets = lanes;
    auto on = make_simulator(load_with_options(HIGHWAYS_SOURCE_DIR "/scenarios/warehouse/kiva_33x46_unit_time.yaml", o));
    on->run_until(300.0);
    const RunSummary s = on->summary();
    EXPECT_EQ(open_before(*on, 200.0), 0);
    EXPECT_GT(s.stall_events, 0);  // it had stalls to clear
    EXPECT_EQ(s.safety.total(), 0);
  }
}

TEST(StallPriority, ReleaseAVehicleDrivingBackGetsNoPriorityUntilItStandsAgain) {
  Fixture f(kCorridor);
  f.opt.priority_release = 2.0;
  f.w.time = 100.0;
  f.w.vehicles[0].last_progress = 70.0;  // 30 s without progress: bound east to [6, 1] from [0, 1]
  f.w.vehicles[0].best_distance = 1;
  f.w.vehicles[1].last_progress = 80.0;  // 20 s
  f.w.vehicles[2].last_progress = 100.0;
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  // Vehicle 0 drives one cell closer (5 cells to go, still not its best of 1): passed over for 2 s.
  f.w.time = 101.0;
  f.w.states[0].x = cell_centre(1);
  p.update(f.m, f.w, 10.0);
  EXPECT_TRUE(p.driving_back(f.w, 0));
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{1}));
  f.w.time = 102.9;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{1}));
  // Standing 2 s since: priority again, oldest first.
  f.w.time = 103.0;
  p.update(f.m, f.w, 10.0);
  EXPECT_FALSE(p.driving_back(f.w, 0));
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  // Off (0): nobody is passed over.
  f.opt.priority_release = 0.0;
  StallPriority q;
  f.w.states[0].x = cell_centre(2);
  q.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(q.order().begin(), q.order().end()), (std::vector<int>{0, 1}));
}

TEST(StallPriority, AVehicleLongOnItsMissionGetsPriorityThoughItProgresses) {
  // planner.NAME.priority_mission_after: a vehicle on its mission that long is eligible too, ranked by when it
  // became eligible (its mission's start moved by priority_mission_after - priority_after, or its last progress).
  std::string yaml = kCorridor;
  yaml.replace(yaml.find("planner: {name: aha}"), 20, "planner: {name: aha, aha: {priority_mission_after: 150}}");
  Fixture f(yaml.c_str());
  make_planner(f.sc, f.opt);  // reads the scenario's planner keys into f.opt
  ASSERT_EQ(f.opt.priority_mission_after, 150.0);
  f.opt.priority_max = 2;
  f.w.time = 300.0;
  f.w.vehicles[0].last_progress = 295.0;  // got closer 5 s ago, but on its mission for 200 s: eligible since 240 s
  f.w.vehicles[0].mission_since = 100.0;
  f.w.vehicles[1].last_progress = 250.0;  // 50 s without progress: eligible since 260 s (ranked by 250)
  f.w.vehicles[1].mission_since = 250.0;
  f.w.vehicles[2].last_progress = 299.0;  // 100 s on its mission, 1 s since progress: not eligible
  f.w.vehicles[2].mission_since = 200.0;
  StallPriority p;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  // 150 s on its mission: eligible from 290 s, after vehicle 1's 250; two slots, then three.
  f.w.vehicles[2].mission_since = 150.0;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1}));
  f.opt.priority_max = 3;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{0, 1, 2}));
  // Off (0): only the vehicle without progress.
  f.opt.priority_mission_after = 0.0;
  p.update(f.m, f.w, 10.0);
  EXPECT_EQ(std::vector<int>(p.order().begin(), p.order().end()), (std::vector<int>{1}));
}

}  // namespace hw
