// Missions: start placement, target draws and what completing a mission does.
#include <gtest/gtest.h>

#include <set>

#include "src/sim/missions.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {

TEST(Missions, RandomStartsAreDistinctFreeCellsAtRest) {
  auto sim = test::sim_from_yaml("grid: {size: 6}\ndynamics: ideal\nvehicles: {count: 30}\nseed: 4\n");
  const Grid& g = sim->grid();
  std::set<int> cells;
  for (const VehicleState& s : sim->world().states) {
    cells.insert(g.index(g.cell_at(s.x, s.y)));
    EXPECT_EQ(s.v, 0.0);
    EXPECT_EQ(s.x, g.cell_at(s.x, s.y).i + 0.5);  // on a cell centre
  }
  EXPECT_EQ(cells.size(), 30u);
}

TEST(Missions, ARandomTargetIsNeverTheCurrentCell) {
  // On a 2x2 torus only three other cells exist: the draw must skip the current one every time.
  auto sim = test::sim_from_yaml("grid: {size: 2}\ndynamics: ideal\nvehicles: {count: 1}\nseed: 9\n");
  WorldState w = sim->world();
  const Grid& g = sim->grid();
  const Cell here = g.cell_at(w.states[0].x, w.states[0].y);
  std::set<int> seen;
  for (int k = 0; k < 200; ++k) {
    draw_target(sim->model(), w, 0);
    ASSERT_TRUE(w.vehicles[0].has_target);
    EXPECT_NE(w.vehicles[0].target, here);
    seen.insert(g.index(w.vehicles[0].target));
  }
  EXPECT_EQ(seen.size(), 3u);  // and every other cell comes up
}

TEST(Missions, AnExplicitTargetListIsDrivenInOrderAndThenExhausted) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 1], targets: [[3, 1], [3, 4]]}
)");
  WorldState w = sim->world();
  EXPECT_EQ(w.vehicles[0].target, (Cell{3, 1}));  // the first was drawn at construction
  draw_target(sim->model(), w, 0);
  EXPECT_EQ(w.vehicles[0].target, (Cell{3, 4}));
  draw_target(sim->model(), w, 0);
  EXPECT_FALSE(w.vehicles[0].has_target);
}

TEST(Missions, ArrivingCountsTheMissionAndDrawsTheNextTarget) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 1], targets: [[3, 1], [3, 4]]}
)");
  WorldState w = sim->world();
  EXPECT_FALSE(complete_mission_if_arrived(sim->model(), w, 0));  // still at (1, 1)
  EXPECT_EQ(w.vehicles[0].missions, 0);
  w.states[0].x = 3.5;
  w.time = 2.5;
  EXPECT_TRUE(complete_mission_if_arrived(sim->model(), w, 0));
  EXPECT_EQ(w.vehicles[0].missions, 1);
  EXPECT_EQ(w.vehicles[0].last_arrival, 2.5);
  EXPECT_EQ(w.vehicles[0].target, (Cell{3, 4}));
  EXPECT_EQ(w.vehicles[0].best_distance, 3);  // the stall clock restarts against the new target
}

}  // namespace hw
