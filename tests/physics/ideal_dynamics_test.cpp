// The ideal backend's fault modes (faults.rogue): weak brakes (MotionGoal::brake_fraction) and a stuck throttle
// (MotionGoal::Kind::Throttle). The nominal profile itself is tested in tests/core/bang_bang_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/ideal_dynamics.hpp"

namespace hw {
namespace {

/// Drives one vehicle at cruise (v-bar = 1 cell/s, u-bar = 1 cell/s^2) toward a target exactly one braking
/// distance (0.5 cell) ahead, with the given brake fraction, until it comes to rest; returns its final x. (A bounded
/// grid: on a torus a target more than half a cell behind reads as a lap ahead.)
double stop_from_cruise(double brake_fraction, int* steps_out = nullptr) {
  const Grid grid(40, false);
  const Limits lim;
  VehicleState s{10.5, 5.5, 0.0, 1.0, 0.0};
  MotionGoal g{MotionGoal::Kind::Translate, Orient::H, 1, 11.0, 5.5, 0.0};
  g.brake_fraction = brake_fraction;
  int steps = 0;
  for (; steps < 2000; ++steps) {
    ideal_advance(grid, lim, g, 0.01, s);
    if (s.v == 0.0) break;
  }
  if (steps_out) *steps_out = steps + 1;
  return s.x;
}

TEST(IdealDynamics, IntactBrakesStopOnTheTargetFromCruise) {
  int steps = 0;
  EXPECT_NEAR(stop_from_cruise(1.0, &steps), 11.0, 1e-9);
  EXPECT_EQ(steps, 100);  // v-bar / u-bar = 1 s
}

TEST(IdealDynamics, WeakBrakesOverrunByTheLongerBrakingDistance) {
  // A quarter of u-bar: braking distance v^2 / (2 * 0.25 u) = 2 cells instead of 0.5, so 1.5 cells past the target.
  int steps = 0;
  EXPECT_NEAR(stop_from_cruise(0.25, &steps), 10.5 + 2.0, 1e-6);
  EXPECT_NEAR(steps, 400, 1);  // 4 s at 0.25 cells/s^2 (the last step may be a rounding step)
  // No brakes at all: it keeps cruising (2000 steps = 20 s at 1 cell/s).
  EXPECT_NEAR(stop_from_cruise(0.0), 10.5 + 20.0, 1e-6);
}

TEST(IdealDynamics, WeakBrakesDoNotLimitAcceleration) {
  const Grid grid(40, true);
  const Limits lim;
  VehicleState a{5.5, 5.5, 0.0, 0.0, 0.0}, b = a;
  MotionGoal g{MotionGoal::Kind::Translate, Orient::H, 1, 15.5, 5.5, 0.0};
  MotionGoal weak = g;
  weak.brake_fraction = 0.1;
  for (int k = 0; k < 150; ++k) {  // 1 s accelerating, 0.5 s cruising
    ideal_advance(grid, lim, g, 0.01, a);
    ideal_advance(grid, lim, weak, 0.01, b);
  }
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
}

TEST(IdealDynamics, StuckThrottleAcceleratesToVBarAndNeverStops) {
  const Grid grid(40, true);
  const Limits lim;
  VehicleState s{5.5, 5.5, 0.0, 0.0, 0.0};
  const MotionGoal g{MotionGoal::Kind::Throttle, Orient::H, -1, s.x, s.y, 0.0};
  for (int k = 0; k < 300; ++k) ideal_advance(grid, lim, g, 0.01, s);  // 1 s at u-bar, then 2 s at v-bar
  EXPECT_NEAR(s.v, -1.0, 1e-12);
  EXPECT_NEAR(s.x, 5.5 - 0.5 - 2.0, 1e-9);
  EXPECT_EQ(s.y, 5.5);
  for (int k = 0; k < 3000; ++k) ideal_advance(grid, lim, g, 0.01, s);  // laps the torus, wrapped into [0, 40)
  EXPECT_NEAR(s.v, -1.0, 1e-12);
  EXPECT_GE(s.x, 0.0);
  EXPECT_LT(s.x, 40.0);
}

TEST(IdealDynamics, StuckThrottleStopsAgainstTheEdgeOfABoundedGrid) {
  const Grid grid(8, false);
  const Limits lim;
  VehicleState s{5.5, 2.5, 1.5707963267948966, 0.0, 0.0};
  const MotionGoal g{MotionGoal::Kind::Throttle, Orient::V, 1, s.x, s.y, s.theta};
  for (int k = 0; k < 1000; ++k) ideal_advance(grid, lim, g, 0.01, s);
  EXPECT_EQ(s.y, 7.5);  // centre of the top row
  EXPECT_EQ(s.v, 0.0);
  EXPECT_EQ(s.x, 5.5);
}

}  // namespace
}  // namespace hw
