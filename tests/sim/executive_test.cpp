// The vehicle executive: plans adopted and executed segment by segment, the controllers' goals, re-planning when
// stalled, and published estimates that stay current: a vehicle held up by the reservations gets the rest of its
// trajectory re-published with times from now (so AHA's predictions see where it really is).
#include <gtest/gtest.h>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "src/sim/executive.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {

TEST(Executive, ABlockedVehicleIsRepublishedFromWhereItStands) {
  const Scenario sc = parse_scenario(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [2, 5], heading: H, targets: [[12, 5]]}
    - {start: [7, 5], heading: V, targets: []}
planner: {name: astar, replan_after: 1000}
duration: 30
)", "<test>", planner_catalog());
  auto sim = make_simulator(sc);
  sim->run_until(20.0);
  const VehicleRuntime& r = sim->world().vehicles[0];
  ASSERT_EQ(r.missions, 0);      // blocked by the parked vehicle at (7, 5), never re-planned
  ASSERT_EQ(r.plans, 1);
  const Trajectory& pub = sim->hub().trajectory(0);
  ASSERT_FALSE(pub.steps.empty());
  EXPECT_EQ(pub.steps.front().s.cell, (Cell{6, 5}));  // starts where it stands...
  EXPECT_GT(pub.steps.front().t, 19.0);                // ...timed from (about) now, not from t = 0
  EXPECT_EQ(pub.steps.back().s.cell, (Cell{12, 5}));
  EXPECT_EQ(r.traj.steps.front().s.cell, (Cell{2, 5}));  // the executed trajectory is the original one
  EXPECT_EQ(r.traj.steps.front().t, 0.0);
}

TEST(Executive, ALoneVehicleDrivesItsPlanLegByLegAndArrives) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [2, 2], heading: H, targets: [[6, 2], [6, 5]]}
planner: {name: astar}
duration: 30
)");
  sim->step();  // the first hub round plans
  const VehicleRuntime& r = sim->world().vehicles[0];
  ASSERT_EQ(r.mode, Mode::Moving);
  EXPECT_EQ(r.leg.front(), sim->grid().index({2, 2}));
  EXPECT_EQ(r.leg.back(), sim->grid().index({6, 2}));
  const MotionGoal& g = sim->goals()[0];
  EXPECT_EQ(g.kind, MotionGoal::Kind::Translate);
  EXPECT_EQ(g.sign, 1);
  EXPECT_GT(g.x, 2.5);  // toward the cell it may brake into, ahead of it
  sim->run_until(30.0);
  EXPECT_EQ(r.missions, 2);  // the turn toward the second target was chained after the first leg
  EXPECT_FALSE(r.has_target);
  EXPECT_EQ(r.mode, Mode::Idle);
}

TEST(Executive, AStalledVehicleInALegWantsToPlanAfterReplanAfter) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [2, 5], heading: H, targets: [[12, 5]]}
    - {start: [7, 5], heading: V, targets: []}
planner: {name: astar, replan_after: 4}
duration: 30
)");
  sim->run_until(0.5);
  WorldState w = sim->world();
  ASSERT_EQ(w.vehicles[0].mode, Mode::Moving);
  EXPECT_FALSE(wants_plan(sim->model(), w, 0));  // driving
  w.states[0].v = 0.0;
  w.vehicles[0].still_since = 1.0;
  w.time = 4.9;
  EXPECT_FALSE(wants_plan(sim->model(), w, 0));  // at rest, but not for t-hat yet
  w.time = 5.0;
  EXPECT_TRUE(wants_plan(sim->model(), w, 0));
  w.vehicles[0].active = false;
  EXPECT_FALSE(wants_plan(sim->model(), w, 0));  // a failed vehicle does not plan
}

}  // namespace hw
