// Timings of single vehicles through the whole stack (planner, hub, reservations, ideal dynamics).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

std::string one_vehicle(int si, int sj, const char* heading, int ti, int tj) {
  return "grid: {size: 30}\ndynamics: ideal\nvehicles:\n  list:\n    - {start: [" + std::to_string(si) + ", " +
         std::to_string(sj) + "], heading: " + heading + ", targets: [[" + std::to_string(ti) + ", " +
         std::to_string(tj) + "]]}\nduration: 40\n";
}

double arrival_time(const std::string& yaml) {
  auto sim = test::sim_from_yaml(yaml);
  while (sim->world().vehicles[0].missions == 0 && sim->world().time < 40.0) sim->step();
  EXPECT_EQ(sim->summary().safety.total(), 0);
  return sim->world().vehicles[0].last_arrival;
}

}  // namespace

TEST(Timing, OneCellRestToRestTakesTwoSeconds) {
  EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "H", 4, 3)), 2.0, 0.01 + 1e-9);
  EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "V", 3, 2)), 2.0, 0.01 + 1e-9);
}

TEST(Timing, NCellsTakeNPlusOneSeconds) {
  for (int n : {2, 3, 7, 12}) {
    EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "H", 3 + n, 3)), n + 1.0, 0.01 + 1e-9) << n << " cells east";
    EXPECT_NEAR(arrival_time(one_vehicle(20, 3, "H", 20 - n, 3)), n + 1.0, 0.01 + 1e-9) << n << " cells west";
  }
  // Across the seam: 28 -> 2 is 4 cells east on the 30-torus.
  EXPECT_NEAR(arrival_time(one_vehicle(28, 3, "H", 2, 3)), 5.0, 0.01 + 1e-9);
}

TEST(Timing, NinetyDegreeTurnTakesOneSecond) {
  auto sim = test::sim_from_yaml(one_vehicle(5, 5, "H", 5, 8));
  double turned = -1.0;
  while (sim->world().time < 5.0) {
    sim->step();
    const VehicleState& s = sim->world().states[0];
    if (turned < 0 && s.theta == 0.5 * std::numbers::pi && s.omega == 0.0) turned = sim->world().time;
  }
  EXPECT_NEAR(turned, 1.0, 0.01 + 1e-9);
  // Then 3 cells north (4 s) once the next hub round grants them: arrival at 1.0 + 4.0 (the turn ends on a round).
  while (sim->world().vehicles[0].missions == 0 && sim->world().time < 40.0) sim->step();
  EXPECT_NEAR(sim->world().vehicles[0].last_arrival, 5.0, 0.01 + 1e-9);
}

}  // namespace hw
