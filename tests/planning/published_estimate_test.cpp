// Published estimates stay current: a vehicle held up by the reservations gets the rest of its trajectory
// re-published with times from now (so AHA's predictions see where it really is); the executed plan is unchanged.
#include <gtest/gtest.h>

#include "src/app/setup.hpp"

namespace hw {

TEST(PublishedEstimate, ABlockedVehicleIsRepublishedFromWhereItStands) {
  const Scenario sc = parse_scenario(R"(
grid: {size: 20}
dynamics: ideal
vehicles:
  list:
    - {start: [2, 5], heading: H, targets: [[12, 5]]}
    - {start: [7, 5], heading: V, targets: []}
planner: {name: astar, replan_after: 1000}
duration: 30
)", "<test>");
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

}  // namespace hw
