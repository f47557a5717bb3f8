// Congestion avoidance: the per-cell level follows dc/dt = (-c + c_max c_in) / tau and planners pay it.
#include <gtest/gtest.h>

#include <cmath>

#include "planning/astar_planner.hpp"
#include "src/app/setup.hpp"

namespace hw {

TEST(Congestion, LevelOfACellWithAStoppedVehicleRisesWithTimeConstantTau) {
  const Scenario sc = parse_scenario(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [3, 3], targets: []}
planner: {name: astar, congestion: {enabled: true, tau: 4, c_max: 3}}
duration: 20
)", "<test>");
  auto sim = make_simulator(sc);
  sim->run_until(8.0);
  const Grid& g = sim->grid();
  // Rounds at 0, 0.1, ..., 7.9 s: 80 updates of one hub period each.
  const double expected = 3.0 * (1.0 - std::exp(-80 * 0.1 / 4.0));
  EXPECT_NEAR(sim->hub().congestion()[g.index({3, 3})], expected, 1e-6);
  EXPECT_EQ(sim->hub().congestion()[g.index({4, 3})], 0.0);
}

TEST(Congestion, NoLevelsWithoutCongestionAvoidance) {
  const Scenario sc = parse_scenario(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [3, 3], targets: []}
planner: {name: astar}
duration: 20
)", "<test>");
  auto sim = make_simulator(sc);
  sim->run_until(5.0);
  EXPECT_EQ(sim->hub().congestion()[sim->grid().index({3, 3})], 0.0);
}

TEST(Congestion, PlannersGoRoundACongestedCell) {
  const Grid g(20, true);
  Hub hub(g, 1);
  AStarPlanner astar;
  PlanRequest req;
  req.vehicle = 0;
  req.start = {{2, 2}, Orient::H};
  req.goal = {8, 2};
  EXPECT_DOUBLE_EQ(astar.plan(req, hub).trajectory.arrival(), 7.0);  // straight: 6 cells
  hub.congestion_mut()[g.index({5, 2})] = 10.0;
  const PlanResult r = astar.plan(req, hub);
  ASSERT_TRUE(r.found);
  for (const TrajStep& s : r.trajectory.steps) EXPECT_FALSE(s.s.cell == (Cell{5, 2}));
}

}  // namespace hw
