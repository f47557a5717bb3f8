#include "src/core/bang_bang.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hw {
namespace {

/// Steps the exact integrator at dt until at rest on the target; returns the time taken, s.
double drive(Phase1D s, Axis1D a, double dt, double* peak = nullptr) {
  double t = 0.0;
  for (int k = 0; k < 1000000 && (s.e != 0.0 || s.v != 0.0); ++k) {
    bang_bang_advance(s, a, dt);
    if (peak) *peak = std::max(*peak, std::abs(s.v));
    t += dt;
  }
  return t;
}

}  // namespace

TEST(BangBang, RestToRestTimesMatchTheModel) {
  const Axis1D a{1.0, 1.0};
  EXPECT_NEAR(rest_to_rest_time(1.0, a), 2.0, 1e-12);
  for (int n = 1; n <= 12; ++n) EXPECT_NEAR(rest_to_rest_time(n, a), n + 1.0, 1e-12) << n;
  const Axis1D rot{2 * std::numbers::pi, 2 * std::numbers::pi};
  EXPECT_NEAR(rest_to_rest_time(0.5 * std::numbers::pi, rot), 1.0, 1e-12);
}

TEST(BangBang, ExactIntegrationArrivesWithinOneStep) {
  const Axis1D a{1.0, 1.0};
  for (double dt : {0.01, 0.003, 0.07}) {
    for (int n : {1, 2, 5, 10}) {
      double peak = 0;
      const double t = drive({static_cast<double>(n), 0.0}, a, dt, &peak);
      EXPECT_NEAR(t, n + 1.0, dt + 1e-9) << "n=" << n << " dt=" << dt;
      EXPECT_LE(peak, a.v_max + 1e-12);
    }
    EXPECT_NEAR(drive({-3.0, 0.0}, a, dt), 4.0, dt + 1e-9);  // backwards too
  }
}

TEST(BangBang, OvershootBrakesAndComesBack) {
  const Axis1D a{1.0, 1.0};
  // At full speed 0.2 from the target: cannot stop in time, must come back.
  Phase1D s{0.2, 1.0};
  const double t = drive(s, a, 0.01);
  EXPECT_GT(t, time_to_target({0.5, 1.0}, a) - 1e-9);
  EXPECT_NEAR(time_to_target({0.5, 1.0}, a), 1.0, 1e-9);  // exactly on the switching curve
}

TEST(BangBang, CommandIsBangBang) {
  const Axis1D a{1.0, 1.0};
  EXPECT_EQ(bang_bang_command({5.0, 0.0}, a), 1.0);   // accelerate
  EXPECT_EQ(bang_bang_command({5.0, 1.0}, a), 0.0);   // coast at the limit
  EXPECT_EQ(bang_bang_command({0.5, 1.0}, a), -1.0);  // on the switching curve: brake
  EXPECT_EQ(bang_bang_command({-5.0, 0.0}, a), -1.0);
  EXPECT_EQ(bang_bang_command({0.0, 0.0}, a), 0.0);
}

}  // namespace hw
