// `highways track`'s maneuvers: the ideal runs take the analytic times, and the Box2D backend meets the
// accuracy targets of issue 4 on every maneuver (position <= 0.01 cell, heading <= 0.5 deg, arrival +-0.02 s).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "physics/dynamics_factory.hpp"
#include "src/app/track_maneuvers.hpp"
#include "src/core/bang_bang.hpp"

namespace hw {
namespace {

constexpr double kDt = 0.01;

TrackTrace drive(const Maneuver& m, const std::string& backend) {
  DynamicsDef def;
  def.grid = Grid(m.grid_size, true);
  def.dt = kDt;
  auto dyn = make_dynamics(backend, def, ParamSet{});
  return drive_maneuver(m, *dyn, kDt);
}

TEST(TrackManeuvers, IdealRunsTakeTheMinimumTimes) {
  const Axis1D lin{1.0, 1.0};
  const Axis1D rot{2.0 * M_PI, 2.0 * M_PI};
  const double turn = rest_to_rest_time(M_PI / 2, rot);  // 1.0 s
  const std::map<std::string, double> expected = {
      {"one_cell", rest_to_rest_time(1, lin)},
      {"ten_cells", rest_to_rest_time(10, lin)},
      {"turn_90", turn},
      {"l_route", rest_to_rest_time(4, lin) + turn + rest_to_rest_time(3, lin)},
      {"stop_and_go", 4.0 + rest_to_rest_time(5, lin)},  // stops in cell 7 at 3 s, waits for the grant at 4 s
      {"torus_seam", rest_to_rest_time(5, lin) + turn + rest_to_rest_time(8, lin)},
  };
  int seen = 0;
  for (const Maneuver& m : track_maneuvers()) {
    auto it = expected.find(m.name);
    if (it == expected.end()) continue;
    ++seen;
    EXPECT_NEAR(drive(m, "ideal").arrival_s, it->second, 1e-9) << m.name;
  }
  EXPECT_EQ(seen, 6);
}

TEST(TrackManeuvers, Box2dMeetsTheAccuracyTargetsOnEveryManeuver) {
  const Grid g20(20, true);
  for (const Maneuver& m : track_maneuvers()) {
    const TrackTrace ideal = drive(m, "ideal");
    const TrackTrace box = drive(m, "box2d");
    ASSERT_GT(box.arrival_s, 0.0) << m.name << " never arrived";
    const TrackMetrics r = compare_traces(m.name, Grid(m.grid_size, true), ideal, box);
    EXPECT_LE(r.max_pos_err, 0.01) << m.name;
    EXPECT_LE(r.max_heading_err_deg, 0.5) << m.name;
    EXPECT_LE(std::abs(r.arrival_dt_s), 0.02) << m.name;
    EXPECT_LE(r.rms_speed_err, 0.01) << m.name;
    // The final pose is the target cell centre of the last translation.
    const VehicleState& end = box.samples.back().s;
    const VehicleState& end_ideal = ideal.samples.back().s;
    EXPECT_NEAR(g20.delta(end.x, end_ideal.x), 0.0, 1e-3) << m.name;
    EXPECT_NEAR(g20.delta(end.y, end_ideal.y), 0.0, 1e-3) << m.name;
  }
}

TEST(TrackManeuvers, ArrivalMatchesAtOtherStepsToo) {
  // Profiles that come to rest inside a step (late_grant at dt = 0.02 arrives at 8.26 s) must be detected in
  // the same step as the ideal backend: the reported end-of-step speed is 0 there, not the step's mean speed.
  for (double dt : {0.02, 0.05}) {
    for (const Maneuver& m : track_maneuvers()) {
      DynamicsDef def;
      def.grid = Grid(m.grid_size, true);
      def.dt = dt;
      auto ideal = make_dynamics("ideal", def, ParamSet{});
      auto box = make_dynamics("box2d", def, ParamSet{});
      const TrackMetrics r = compare_traces(m.name, def.grid, drive_maneuver(m, *ideal, dt), drive_maneuver(m, *box, dt));
      EXPECT_LE(std::abs(r.arrival_dt_s), 1e-9) << m.name << " dt " << dt;
      EXPECT_LE(r.max_pos_err, 0.01) << m.name << " dt " << dt;
    }
  }
}

TEST(TrackManeuvers, ComparisonMeasuresWrapAwareErrorsAndArrivalShift) {
  TrackTrace a, b;
  for (int k = 0; k <= 10; ++k) {
    a.samples.push_back({k * kDt, VehicleState{19.95, 3.0, 0.0, 1.0, 0.0}});
    b.samples.push_back({k * kDt, VehicleState{0.05, 3.0, 0.01, k == 5 ? 1.5 : 1.0, 0.0}});
  }
  a.arrival_s = 2.0;
  b.arrival_s = 2.03;
  const TrackMetrics r = compare_traces("x", Grid(20, true), a, b);
  EXPECT_NEAR(r.max_pos_err, 0.1, 1e-9);  // across the seam, not 19.9
  EXPECT_NEAR(r.max_heading_err_deg, 0.01 * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(r.arrival_dt_s, 0.03, 1e-9);
  EXPECT_NEAR(r.rms_speed_err, std::sqrt(0.25 / 11.0), 1e-9);
  const TrackMetrics w = worst_of({r, TrackMetrics{"y", 0.2, 0.0, -0.05, 0.0, 0.0}});
  EXPECT_EQ(w.max_pos_err, 0.2);
  EXPECT_EQ(w.arrival_dt_s, -0.05);
}

}  // namespace
}  // namespace hw
