// Reservation mechanism in the simulator: look-ahead requests, partial grants with braking, releases behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/sim/sim_test_util.hpp"

namespace hw {

TEST(Reservations, PartialGrantMakesTheVehicleBrakeInsideItsCells) {
  // Vehicle 0 drives east along row 5 towards [12, 5]; vehicle 1 stands still on [7, 5].
  auto sim = test::sim_from_yaml(R"(
grid: {size: 30}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 5], heading: H, targets: [[12, 5]]}
    - {start: [7, 5], heading: V, targets: []}
planner: {name: astar, replan_after: 1000}
duration: 30
)");
  const Grid& g = sim->grid();
  const int blocked = g.index({7, 5});
  double max_speed = 0.0;
  while (sim->world().time < 30.0) {
    sim->step();
    const auto mine = sim->hub().reserved(0);
    ASSERT_EQ(std::count(mine.begin(), mine.end(), blocked), 0) << "granted a cell that another vehicle holds";
    max_speed = std::max(max_speed, std::abs(sim->world().states[0].v));
  }
  const VehicleState& s = sim->world().states[0];
  EXPECT_DOUBLE_EQ(s.x, 6.5);  // stopped at the centre of the last cell it could reserve
  EXPECT_EQ(s.v, 0.0);
  EXPECT_GT(max_speed, 0.99);  // it did drive at cruise speed before braking
  EXPECT_EQ(sim->summary().safety.total(), 0);
  // Only its own cell is left reserved: everything behind was released.
  ASSERT_EQ(sim->hub().reserved(0).size(), 1u);
  EXPECT_EQ(sim->hub().reserved(0)[0], g.index({6, 5}));
}

TEST(Reservations, LookAheadIsTheCandidatePointAndCellsBehindAreReleased) {
  auto sim = test::sim_from_yaml(R"(
grid: {size: 30}
dynamics: ideal
vehicles:
  list:
    - {start: [0, 0], heading: H, targets: [[14, 0]]}
duration: 20
)");
  std::size_t max_held = 0;
  while (sim->world().time < 8.0) {
    sim->step();
    const VehicleState& s = sim->world().states[0];
    max_held = std::max(max_held, sim->hub().reserved(0).size());
    // Every held cell lies between the cell behind the vehicle and 3 cells ahead of it (look-ahead 1.2 cells + a cell).
    for (int c : sim->hub().reserved(0)) {
      const double ahead = sim->grid().delta(s.x, sim->grid().cell(c).i + 0.5);
      EXPECT_GT(ahead, -1.0) << "a cell behind the footprint was not released, t=" << sim->world().time;
      EXPECT_LT(ahead, 3.0) << "reserved too far ahead, t=" << sim->world().time;
    }
  }
  EXPECT_LE(max_held, 4u);
  EXPECT_GE(max_held, 3u);
}

}  // namespace hw
