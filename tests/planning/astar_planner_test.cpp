// A* planner: congestion avoidance, it pays a cell's congestion level (the field itself: tests/sim/congestion_test.cpp).
#include <gtest/gtest.h>

#include "planning/astar_planner.hpp"
#include "src/core/hub.hpp"

namespace hw {

TEST(AStarPlanner, GoesRoundACongestedCell) {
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
