// Joint windowed re-plan of a stall group: who joins a group, a head-on lock in a corridor with one pocket that the
// joint plan opens (one vehicle backs off so the other passes), a group that cannot get closer (no plan adopted).
#include "src/sim/stall_group_replan.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning/planner_factory.hpp"
#include "src/core/scenario.hpp"
#include "src/sim/stall_detector.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

// A bounded 7 x 3 floor in unit time: the corridor is row 1; the only side cell is the pocket [4, 2]. Vehicle 0
// at [2, 1] is bound east to [6, 1], vehicle 1 at [3, 1] west to [1, 1]: head-on, neither can pass.
constexpr const char* kHeadOn = R"(
grid: {size: 7, wrap: false, obstacles: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0], [6, 0],
                                         [0, 2], [1, 2], [2, 2], [3, 2], [5, 2], [6, 2]]}
dynamics: ideal
limits: {v_max: 1, accel: inf}
vehicles:
  list:
    - {start: [2, 1], heading: H, targets: [[6, 1]]}
    - {start: [3, 1], heading: H, targets: [[1, 1]]}
planner: {name: aha}
duration: 10
)";

// The same corridor with four vehicles in a row ([0, 1], [2, 1], [3, 1], [6, 1]) for the group's radius.
constexpr const char* kRow = R"(
grid: {size: 7, wrap: false, obstacles: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0], [6, 0],
                                         [0, 2], [1, 2], [2, 2], [3, 2], [5, 2], [6, 2]]}
dynamics: ideal
limits: {v_max: 1, accel: inf}
vehicles:
  list:
    - {start: [0, 1], heading: H, targets: [[1, 1]]}
    - {start: [2, 1], heading: H, targets: [[5, 1]]}
    - {start: [3, 1], heading: H, targets: [[1, 1]]}
    - {start: [6, 1], heading: H, targets: [[4, 1]]}
planner: {name: aha}
duration: 10
)";

using Fixture = test::StandingFleet;

// Cells of trajectory tr at time t (while it drives from one cell to the next it is in both); at its end it counts
// as standing there for a final hold of 2 s (a member at its target gets a new one and plans again).
std::vector<Cell> cells_at(const Trajectory& tr, double t) {
  std::vector<Cell> out;
  const auto& st = tr.steps;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const double in = st[k].t, next = k + 1 < st.size() ? st[k + 1].t : st[k].t + 2.0;
    if (t >= in && t <= next) out.push_back(st[k].s.cell);
    if (k + 1 < st.size() && t > in && t < next && !(st[k + 1].s.cell == st[k].s.cell))
      out.push_back(st[k + 1].s.cell);
  }
  return out;
}

}  // namespace

TEST(StallGroupReplan, TheGroupIsTheSeedThenVehiclesWithinTheRadiusNearestFirst) {
  Fixture f(kRow);
  StallPriority prio;
  // From vehicle 1 at [2, 1]: vehicle 2 one cell away, vehicle 0 two, vehicle 3 four (beyond kGroupRadius = 3).
  EXPECT_EQ(collect_group(f.m, f.w, prio, 1), (std::vector<int>{1, 2, 0}));
  // A vehicle that does not hold its own cell (here: vehicle 2's cell reserved by vehicle 0) does not join.
  const int c2 = f.grid.index({3, 1});
  f.w.hub.release_except(2, {});
  f.w.hub.request(0, std::span<const int>(&c2, 1));
  EXPECT_FALSE(group_member_ok(f.w, prio, 2));
  EXPECT_EQ(collect_group(f.m, f.w, prio, 1), (std::vector<int>{1, 0}));
}

TEST(StallGroupReplan, AHeadOnLockInACorridorOpensOneBacksOffAndBothArrive) {
  Fixture f(kHeadOn);
  f.w.time = 50.0;
  GroupPlan p;
  ASSERT_TRUE(search_group(f.m, f.w, {0, 1}, p));
  ASSERT_EQ(p.vehicles.size(), 2u);
  ASSERT_EQ(p.trajectories.size(), 2u);
  // The first order (0 before 1) leaves vehicle 1 no way out; the member that failed goes first and the second order
  // gives a plan.
  EXPECT_EQ(p.orders, 2);
  EXPECT_EQ(p.vehicles, (std::vector<int>{1, 0}));
  for (std::size_t i = 0; i < 2; ++i) {
    const Trajectory& tr = p.trajectories[i];
    ASSERT_FALSE(tr.steps.empty());
    EXPECT_DOUBLE_EQ(tr.steps.front().t, 50.0);
    const int v = p.vehicles[i];
    EXPECT_EQ(tr.steps.front().s.cell, f.sc.vehicles[v].start);
  }
  // Each ends at its target within the window: vehicle 1 at [1, 1], vehicle 0 at [6, 1].
  EXPECT_EQ(p.trajectories[0].steps.back().s.cell, (Cell{1, 1}));
  EXPECT_EQ(p.trajectories[1].steps.back().s.cell, (Cell{6, 1}));
  EXPECT_LE(p.trajectories[1].arrival(), 50.0 + kGroupWindow);
  // Never in one cell at once (sampled every 0.1 s over the window, between the steps' times).
  for (int k = 0; k < 10 * static_cast<int>(kGroupWindow); ++k) {
    const double t = 50.05 + 0.1 * k;
    const std::vector<Cell> a = cells_at(p.trajectories[0], t), b = cells_at(p.trajectories[1], t);
    for (const Cell& c : a) EXPECT_TRUE(std::find(b.begin(), b.end(), c) == b.end()) << "t=" << t;
  }
  EXPECT_LE(p.expanded, kGroupNodes);
}

TEST(StallGroupReplan, NoPlanIsAdoptedWhenTheGroupCannotGetCloser) {
  Fixture f(kHeadOn);
  // Vehicle 1 has no target (it stands in [3, 1] for good): vehicle 0 alone cannot get closer to [6, 1].
  f.w.vehicles[1].has_target = false;
  GroupPlan p;
  EXPECT_FALSE(search_group(f.m, f.w, {0}, p));
  EXPECT_TRUE(p.trajectories.empty());
  // With vehicle 1 standing behind it at [0, 1] instead, it drives there.
  const int c1 = f.grid.index({0, 1});
  f.w.hub.release_except(1, {});
  f.w.hub.request(1, std::span<const int>(&c1, 1));
  f.w.hub.set_occupants(std::vector<int>{f.grid.index({2, 1}), c1});
  f.w.states[1] = {cell_centre(0), cell_centre(1), 0.0, 0.0, 0.0};
  ASSERT_TRUE(search_group(f.m, f.w, {0}, p));
  EXPECT_EQ(p.trajectories[0].steps.back().s.cell, (Cell{6, 1}));
}

TEST(StallGroupReplan, OutsideUnitTimeThereIsNoJointPlan) {
  Fixture f(kHeadOn);
  Scenario sc = f.sc;
  sc.limits.unit_time = false;
  SimModel m{sc, f.grid, f.opt};
  GroupPlan p;
  EXPECT_FALSE(search_group(m, f.w, {0, 1}, p));
}

}  // namespace hw

namespace hw {

// A known gridlock: kiva_33x46 in unit time, WHCA*, 50 vehicles, seed 1, stall priority off: vehicles 7, 15, 36
// and 38 lock up in the right cross-aisle from about 109 s (reported at 139 s, still open at 300 s). With the joint
// re-plan alone (stall priority still off) every stall reported before 200 s is cleared by 300 s, and nothing is
// unsafe. The lock was found without congestion avoidance (on in the scenario since session 15), so the test pins it
// off.
TEST(StallGroupReplanKiva, AGridlockOpenWithoutItIsClearedWithIt) {
  auto open_before = [](const Simulator& sim, double t) {
    int n = 0;
    for (const StallEvent& e : sim.world().stalls) n += e.cleared_s < 0.0 && e.detected_s < t;
    return n;
  };
  RunOptions o;
  o.planner = "whca";
  o.vehicles = 50;
  o.duration = 300;
  o.seed = 1;
  o.sets = {"planner.whca.priority_after=0", "planner.whca.congestion.enabled=0"};
  auto off = make_simulator(load_with_options(HIGHWAYS_SOURCE_DIR "/scenarios/warehouse/kiva_33x46_unit_time.yaml", o));
  off->run_until(300.0);
  EXPECT_GT(open_before(*off, 200.0), 0);
  EXPECT_EQ(off->group_replan().searched(), 0);
  o.sets.push_back("planner.whca.group_replan=1");
  auto on = make_simulator(load_with_options(HIGHWAYS_SOURCE_DIR "/scenarios/warehouse/kiva_33x46_unit_time.yaml", o));
  on->run_until(300.0);
  EXPECT_EQ(open_before(*on, 200.0), 0);
  EXPECT_GT(on->group_replan().adopted(), 0);
  EXPECT_EQ(on->summary().safety.total(), 0);
}

}  // namespace hw
