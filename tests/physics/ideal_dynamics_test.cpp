// The ideal backend's fault modes (faults.rogue): weak brakes (MotionGoal::brake_fraction) and a stuck throttle
// (MotionGoal::Kind::Throttle). The nominal profile itself is tested in tests/core/bang_bang_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "physics/ideal_dynamics.hpp"
#include "src/core/rng.hpp"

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

bool same_bits(const VehicleState& a, const VehicleState& b) {
  const double x[] = {a.x, a.y, a.theta, a.v, a.omega};
  const double y[] = {b.x, b.y, b.theta, b.v, b.omega};
  return std::memcmp(x, y, sizeof x) == 0;
}

// The rest step of the backend's loop (ideal_rest_step) against ideal_advance on random states, half of them at rest
// on their goal (with either sign of zero, on a torus and a bounded grid, intact and weak brakes, unit time or not):
// where it takes a state it must write the very bits ideal_advance writes, and elsewhere leave the state alone.
TEST(IdealDynamics, RestStepWritesExactlyWhatTheFullStepWrites) {
  Rng rng(20261217);
  const double zeros[] = {0.0, -0.0};
  const double small[] = {0.0, -0.0, 1e-300, -1e-12, 1e-9, 0.3, -0.7, 1.0};
  const double angles[] = {0.0, -0.0, 1.5707963267948966, 0.7853981633974483, 1e-13};
  long taken[4] = {0, 0, 0, 0}, declined[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 200000; ++trial) {
    const Grid grid(rng.below(2) ? 50 : 7, rng.below(2) == 0);
    Limits lim;
    lim.unit_time = rng.below(8) == 0;
    const auto kind = static_cast<MotionGoal::Kind>(rng.below(4));
    const Orient axis = rng.below(2) ? Orient::H : Orient::V;
    const double size = grid.size();
    MotionGoal g{kind, axis, rng.below(2) ? 1 : -1, std::floor(rng.uniform() * size) + 0.5,
                 std::floor(rng.uniform() * size) + 0.5, rng.below(2) ? 0.0 : 1.5707963267948966};
    if (rng.below(16) == 0) g.x = 0.0;  // a target coordinate of +0, against a vehicle at -0
    g.brake_fraction = rng.below(3) == 0 ? 0.25 * static_cast<double>(rng.below(4)) : 1.0;
    VehicleState s{rng.uniform() * size, rng.uniform() * size, angles[rng.below(5)], small[rng.below(8)],
                   small[rng.below(8)]};
    if (rng.below(2)) {  // at rest on the goal, or one part of it off
      s.x = g.x;
      s.y = g.y;
      s.theta = g.theta;
      s.v = zeros[rng.below(2)];
      s.omega = zeros[rng.below(2)];
      if (g.x == 0.0 && rng.below(2)) s.x = -0.0;
      switch (rng.below(6)) {
        case 0: s.v = small[rng.below(8)]; break;
        case 1: s.omega = small[rng.below(8)]; break;
        case 2: s.x = std::nextafter(s.x, 1e9); break;
        case 3: s.theta = angles[rng.below(5)]; break;
        default: break;
      }
    }
    VehicleState full = s, fast = s;
    ideal_advance(grid, lim, g, 0.01, full);
    const int k = static_cast<int>(kind);
    if (ideal_rest_step(lim, g, fast)) {
      ++taken[k];
      ASSERT_TRUE(same_bits(full, fast)) << "trial " << trial << " kind " << k << ": x " << full.x << " vs "
                                         << fast.x << ", v " << full.v << " vs " << fast.v;
    } else {
      ++declined[k];
      ASSERT_TRUE(same_bits(s, fast)) << "trial " << trial << ": a declined state was changed";
    }
  }
  // Every kind the rest step handles was seen at rest, and every kind also away from rest.
  EXPECT_GT(taken[static_cast<int>(MotionGoal::Kind::Hold)], 1000);
  EXPECT_GT(taken[static_cast<int>(MotionGoal::Kind::Translate)], 1000);
  EXPECT_GT(taken[static_cast<int>(MotionGoal::Kind::Rotate)], 1000);
  EXPECT_EQ(taken[static_cast<int>(MotionGoal::Kind::Throttle)], 0);
  EXPECT_GT(declined[static_cast<int>(MotionGoal::Kind::Translate)], 1000);
  EXPECT_GT(declined[static_cast<int>(MotionGoal::Kind::Rotate)], 1000);
}

}  // namespace
}  // namespace hw
