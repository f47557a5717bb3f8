// The congestion field: the per-cell level follows dc/dt = (-c + c_max c_in) / tau, integrated exactly once per
// hub round, and stays zero without congestion avoidance.
#include <gtest/gtest.h>

#include <cmath>

#include "src/sim/congestion.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {

TEST(Congestion, LevelOfACellWithAStoppedVehicleRisesWithTimeConstantTau) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [3, 3], targets: []}
planner: {name: astar, congestion: {enabled: true, tau: 4, c_max: 3}}
duration: 20
)");
  sim->run_until(8.0);
  const Grid& g = sim->grid();
  // Rounds at 0, 0.1, ..., 7.9 s: 80 updates of one hub period each.
  const double expected = 3.0 * (1.0 - std::exp(-80 * 0.1 / 4.0));
  EXPECT_NEAR(sim->hub().congestion()[g.index({3, 3})], expected, 1e-6);
  EXPECT_EQ(sim->hub().congestion()[g.index({4, 3})], 0.0);
}

TEST(Congestion, NoLevelsWithoutCongestionAvoidance) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [3, 3], targets: []}
planner: {name: astar}
duration: 20
)");
  sim->run_until(5.0);
  EXPECT_EQ(sim->hub().congestion()[sim->grid().index({3, 3})], 0.0);
}

TEST(Congestion, OneUpdateDecaysAnEmptyCellAndCountsOnlyStoppedVehicles) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 10}
dynamics: ideal
vehicles:
  list:
    - {start: [3, 3], targets: []}
    - {start: [6, 6], targets: []}
planner: {name: astar, congestion: {enabled: true, tau: 2, c_max: 4}}
duration: 20
)");
  const Grid& g = sim->grid();
  WorldState w = sim->world();
  const int a = g.index({3, 3}), b = g.index({6, 6}), empty = g.index({8, 1});
  w.hub.congestion_mut()[empty] = 1.0;
  w.states[1].v = 0.5;  // vehicle 1 is driving through its cell: no congestion input there
  CongestionField field;
  field.update(sim->model(), w, std::vector<int>{a, b});
  const double decay = std::exp(-0.1 / 2.0);
  EXPECT_NEAR(w.hub.congestion()[a], 4.0 * (1.0 - decay), 1e-12);
  EXPECT_EQ(w.hub.congestion()[b], 0.0);
  EXPECT_NEAR(w.hub.congestion()[empty], decay, 1e-12);
}

}  // namespace hw
