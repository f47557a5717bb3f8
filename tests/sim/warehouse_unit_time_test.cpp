// Unit-time mode (limits.accel: inf): every cell move takes exactly 1/v-bar and every 90-degree turn exactly 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

std::string one_vehicle(int si, int sj, const char* heading, int ti, int tj, const std::string& limits) {
  return "grid: {size: 30, wrap: false}\ndynamics: ideal\nlimits: " + limits + "\nvehicles:\n  list:\n    - {start: [" +
         std::to_string(si) + ", " + std::to_string(sj) + "], heading: " + heading + ", targets: [[" +
         std::to_string(ti) + ", " + std::to_string(tj) + "]]}\nduration: 60\n";
}

double arrival_time(const std::string& yaml) {
  auto sim = test::sim_from_yaml(yaml);
  while (sim->world().vehicles[0].missions == 0 && sim->world().time < 60.0) sim->step();
  EXPECT_EQ(sim->summary().safety.total(), 0);
  return sim->world().vehicles[0].last_arrival;
}

constexpr double kTol = 0.01 + 1e-9;  // one physics step, s

}  // namespace

TEST(WarehouseUnitTime, NCellsTakeNOverVmax) {
  for (int n : {1, 2, 5, 11}) {
    EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "H", 3 + n, 3, "{accel: inf}")), n, kTol) << n << " cells";
    EXPECT_NEAR(arrival_time(one_vehicle(20, 3, "H", 20 - n, 3, "{accel: inf}")), n, kTol) << n << " cells west";
  }
  // v_max = 2 cells/s: 6 cells in 3 s.
  EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "V", 3, 9, "{v_max: 2, accel: inf}")), 3.0, kTol);
  // The same 5 cells with full dynamics take n + 1 s: the mode changes the timing, not the route.
  EXPECT_NEAR(arrival_time(one_vehicle(3, 3, "H", 8, 3, "{v_max: 1}")), 6.0, kTol);
}

TEST(WarehouseUnitTime, TurnTakesOneSecondAtConstantRate) {
  auto sim = test::sim_from_yaml(one_vehicle(5, 5, "H", 5, 8, "{accel: inf}"));
  double turned = -1.0;
  double max_omega = 0.0;
  while (sim->world().time < 3.0) {
    sim->step();
    const VehicleState& s = sim->world().states[0];
    max_omega = std::max(max_omega, std::abs(s.omega));
    if (turned < 0 && s.theta == 0.5 * std::numbers::pi && s.omega == 0.0) turned = sim->world().time;
  }
  EXPECT_NEAR(turned, 1.0, kTol);
  EXPECT_NEAR(max_omega, 0.5 * std::numbers::pi, 1e-9);  // no acceleration phase: constant pi/2 rad/s
  // Then 3 cells north in 3 s, starting at the hub round after the turn.
  while (sim->world().vehicles[0].missions == 0 && sim->world().time < 40.0) sim->step();
  EXPECT_NEAR(sim->world().vehicles[0].last_arrival, 4.0, 0.1 + kTol);
}

TEST(WarehouseUnitTime, SpeedIsVmaxOrZero) {
  auto sim = test::sim_from_yaml(
      "map: {warehouse: {shelf_rows: 2, blocks: 2, block_length: 4}}\nmissions: {targets: endpoints}\n"
      "vehicles: {count: 12}\nlimits: {accel: inf}\ndynamics: ideal\nplanner: {name: astar}\nduration: 30\n");
  sim->set_strict(true);
  for (int k = 0; k < 3000; ++k) {
    sim->step();
    for (const VehicleState& s : sim->world().states) {
      ASSERT_TRUE(s.v == 0.0 || std::abs(s.v) == 1.0) << s.v;
    }
  }
  EXPECT_GT(sim->summary().missions_completed, 0);
}

}  // namespace hw
