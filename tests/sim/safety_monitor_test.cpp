// The safety monitor, each invariant broken exactly once on hand-built states, plus the near misses that
// must not count. Grid, hub and vehicle states are made here, not by a simulation.
#include "src/sim/safety_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/hub.hpp"
#include "src/core/limits.hpp"

namespace hw {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

/// A 6x6 torus (or bounded grid) with the default 0.7 x 0.5 footprint and unit limits (braking distance v^2/2).
struct Fixture {
  explicit Fixture(int vehicles, bool wrap = true) : grid(6, wrap), hub(grid, vehicles), monitor(grid, fp, lim, vehicles) {}
  int cell(int i, int j) const { return grid.index({i, j}); }
  /// Grants vehicle v the listed cells (they must be free).
  void hold(int v, std::vector<int> cells) {
    ASSERT_EQ(hub.request(v, cells), static_cast<int>(cells.size()));
  }
  std::string check(const std::vector<VehicleState>& states, double t = 12.5) {
    return monitor.check(hub, states, t, counts);
  }
  Grid grid;
  Footprint fp;
  Limits lim;
  Hub hub;
  SafetyMonitor monitor;
  SafetyCounts counts;
};

VehicleState at(double x, double y, double theta = 0.0, double v = 0.0) { return {x, y, theta, v, 0.0}; }

TEST(SafetyMonitor, CleanFleetCountsNothing) {
  Fixture f(2);
  f.hold(0, {f.cell(2, 2)});
  f.hold(1, {f.cell(4, 4)});
  EXPECT_EQ(f.check({at(2.5, 2.5), at(4.5, 4.5, kHalfPi)}), "");
  EXPECT_EQ(f.counts.total(), 0);
}

TEST(SafetyMonitor, I1TwoVehiclesHoldingOneCellIsCountedPerCellAndNamed) {
  // The hub refuses to grant a held cell, so the lists are handed to the monitor directly (its test seam).
  Fixture f(3);
  const std::vector<std::vector<int>> lists = {
      {f.cell(1, 1), f.cell(2, 1)}, {f.cell(2, 1), f.cell(3, 1)}, {f.cell(5, 5)}};
  const std::vector<VehicleState> states = {at(1.5, 1.5), at(3.5, 1.5), at(5.5, 5.5)};
  const std::string msg = f.monitor.check_lists(lists, 1, states, 7.25, f.counts);
  EXPECT_EQ(f.counts.reservation_overlaps, 1);  // one shared cell
  EXPECT_EQ(f.counts.footprint_outside, 0);
  EXPECT_EQ(f.counts.cannot_stop, 0);
  EXPECT_NE(msg.find("I1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t=7.25"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[2,1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vehicles 0 and 1"), std::string::npos) << msg;
  // The conflict persists: it counts again at the next step (same lists, same version).
  f.monitor.check_lists(lists, 1, states, 7.26, f.counts);
  EXPECT_EQ(f.counts.reservation_overlaps, 2);
  // Lists that are disjoint again (new version) stop the count.
  const std::vector<std::vector<int>> fixed = {{f.cell(1, 1), f.cell(2, 1)}, {f.cell(3, 1)}, {f.cell(5, 5)}};
  EXPECT_EQ(f.monitor.check_lists(fixed, 2, states, 7.27, f.counts), "");
  EXPECT_EQ(f.counts.reservation_overlaps, 2);
}

TEST(SafetyMonitor, I2FootprintOutsideAtRestHeadingIsCountedAndNamed) {
  Fixture f(4);
  for (int v = 0; v < 3; ++v) f.hold(v, {f.cell(v, 0)});
  f.hold(3, {f.cell(2, 3)});
  // Vehicle 3 at rest, heading H, its front 0.2 cells into [3,3], which it does not hold.
  std::vector<VehicleState> s = {at(0.5, 0.5), at(1.5, 0.5), at(2.5, 0.5), at(2.85, 3.5)};
  const std::string msg = f.check(s);
  EXPECT_EQ(f.counts.footprint_outside, 1);
  EXPECT_EQ(f.counts.cannot_stop, 0);
  EXPECT_EQ(f.counts.reservation_overlaps, 0);
  EXPECT_NE(msg.find("I2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vehicle 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t=12.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[3,3]"), std::string::npos) << msg;  // the cell it covers without holding
  EXPECT_NE(msg.find("holds [2,3]"), std::string::npos) << msg;
  // A resting violator is not skipped by the monitor's at-rest shortcut: it counts at every step.
  f.check(s);
  EXPECT_EQ(f.counts.footprint_outside, 2);
}

TEST(SafetyMonitor, I2FootprintOutsideMidTurnIsCounted) {
  Fixture f(1);
  f.hold(0, {f.cell(2, 2)});
  // At 45 degrees the footprint's bounds reach 0.424 cells from the centre: inside [2,2] when centred...
  EXPECT_EQ(f.check({at(2.5, 2.5, 0.5 * kHalfPi)}), "");
  EXPECT_EQ(f.counts.footprint_outside, 0);
  // ... and over the edge into [3,2] when 0.1 cells off-centre, which the same pose at heading 0 is not.
  EXPECT_EQ(f.check({at(2.6, 2.5, 0.0)}), "");
  const std::string msg = f.check({at(2.6, 2.5, 0.5 * kHalfPi)});
  EXPECT_EQ(f.counts.footprint_outside, 1);
  EXPECT_NE(msg.find("vehicle 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[3,2]"), std::string::npos) << msg;
}

TEST(SafetyMonitor, I3StopPoseOutsideAtSpeedIsCountedAndNamed) {
  Fixture f(2);
  f.hold(0, {f.cell(1, 1), f.cell(2, 1)});
  f.hold(1, {f.cell(4, 4)});
  // Vehicle 0 at (2.5, 1.5) moving +x at 1 cell/s: braking distance 0.5, stop footprint [2.65, 3.35] -> [3,1].
  const std::string msg = f.check({at(2.5, 1.5, 0.0, 1.0), at(4.5, 4.5)});
  EXPECT_EQ(f.counts.cannot_stop, 1);
  EXPECT_EQ(f.counts.footprint_outside, 0);  // the vehicle itself is inside its cells
  EXPECT_NE(msg.find("I3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vehicle 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t=12.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[3,1]"), std::string::npos) << msg;
  // Driving backwards (-x) at the same speed it stops inside [1,1]..[2,1]: no count.
  f.check({at(2.5, 1.5, 0.0, -1.0), at(4.5, 4.5)});
  EXPECT_EQ(f.counts.cannot_stop, 1);
  // Along y (heading V) the stop pose moves in y: [2,1] -> [2,2] not held.
  f.check({at(2.5, 1.5, kHalfPi, 1.0), at(4.5, 4.5)});
  EXPECT_EQ(f.counts.cannot_stop, 2);
}

TEST(SafetyMonitor, NearMissFootprintExactlyTouchingACellEdgeDoesNotCount) {
  Fixture f(1);
  f.hold(0, {f.cell(2, 2)});
  // Front edge exactly on x = 3 (centre 3 - 0.35), side edges 0.25 from the centre line.
  EXPECT_EQ(f.check({at(3.0 - 0.35, 2.5)}), "");
  EXPECT_EQ(f.check({at(2.0 + 0.35, 2.5)}), "");
  EXPECT_EQ(f.check({at(2.5, 3.0 - 0.25)}), "");
  EXPECT_EQ(f.counts.total(), 0);
  // A hair further (1e-4 cells) does count.
  f.check({at(3.0 - 0.35 + 1e-4, 2.5)});
  EXPECT_EQ(f.counts.footprint_outside, 1);
}

TEST(SafetyMonitor, NearMissStopPoseExactlyOnTheBoundaryDoesNotCount) {
  Fixture f(1);
  f.hold(0, {f.cell(1, 2), f.cell(2, 2)});
  // Speed 1: braking distance 0.5; from x = 2.15 the stop footprint ends exactly on x = 3.
  EXPECT_EQ(f.check({at(3.0 - 0.35 - 0.5, 2.5, 0.0, 1.0)}), "");
  EXPECT_EQ(f.counts.total(), 0);
  // 1e-4 cells further on, it counts.
  f.check({at(3.0 - 0.35 - 0.5 + 1e-4, 2.5, 0.0, 1.0)});
  EXPECT_EQ(f.counts.cannot_stop, 1);
  EXPECT_EQ(f.counts.footprint_outside, 0);
}

TEST(SafetyMonitor, NearMissVehicleAcrossTheTorusSeamHoldingBothSidesDoesNotCount) {
  Fixture f(1);
  f.hold(0, {f.cell(5, 2), f.cell(0, 2)});
  // Centre at x = 5.9 on a 6-wide torus: the footprint [5.55, 6.25] covers [5,2] and, across the seam, [0,2].
  EXPECT_EQ(f.check({at(5.9, 2.5)}), "");
  // Moving +x at speed 1 it stops at 6.4 -> [6.05, 6.75]: still [0,2] after wrapping.
  EXPECT_EQ(f.check({at(5.9, 2.5, 0.0, 1.0)}), "");
  // Across the seam in y as well.
  Fixture g(1);
  g.hold(0, {g.cell(3, 5), g.cell(3, 0)});
  EXPECT_EQ(g.check({at(3.5, 0.1, kHalfPi)}), "");
  EXPECT_EQ(f.counts.total() + g.counts.total(), 0);
}

TEST(SafetyMonitor, AcrossTheSeamWithoutTheWrappedCellIsCounted) {
  Fixture f(1);
  f.hold(0, {f.cell(5, 2)});
  const std::string msg = f.check({at(5.9, 2.5)});
  EXPECT_EQ(f.counts.footprint_outside, 1);
  EXPECT_NE(msg.find("[0,2]"), std::string::npos) << msg;  // named by its wrapped coordinates
}

TEST(SafetyMonitor, OffABoundedGridIsOutside) {
  Fixture f(1, /*wrap=*/false);
  f.hold(0, {f.cell(5, 2)});
  const std::string msg = f.check({at(5.9, 2.5)});
  EXPECT_EQ(f.counts.footprint_outside, 1);
  EXPECT_NE(msg.find("off-grid"), std::string::npos) << msg;
}

}  // namespace
}  // namespace hw

namespace hw {
namespace {

/// The smallest margin after one check of `states` against `lists` on a fresh 6x6 torus monitor.
double margin_of(const std::vector<std::vector<int>>& lists, const std::vector<VehicleState>& states,
                 SafetyCounts* counts_out = nullptr) {
  Fixture f(static_cast<int>(lists.size()));
  f.monitor.set_margin(true);
  f.monitor.check_lists(lists, 1, states, 1.0, f.counts);
  if (counts_out) *counts_out = f.counts;
  return f.monitor.min_margin();
}

int c6(int i, int j) { return Grid(6, true).index({i, j}); }

TEST(SafetyMonitorMargin, FootprintAtRestInItsOnlyCellHasTheSlackAlongItsLength) {
  EXPECT_NEAR(margin_of({{c6(2, 2)}}, {at(2.5, 2.5)}), 0.15, 1e-12);             // (1 - 0.7) / 2
  EXPECT_NEAR(margin_of({{c6(2, 2)}}, {at(2.5, 2.5, kHalfPi)}), 0.15, 1e-12);    // heading V: along y
  EXPECT_NEAR(margin_of({{c6(1, 2), c6(2, 2), c6(3, 2)}}, {at(2.5, 2.5)}), 0.25, 1e-12);  // then across: (1 - 0.5) / 2
}

TEST(SafetyMonitorMargin, StopPoseCountsAndAViolationIsNegative) {
  // Moving east at 1.2 cells/s at x = 2.7: the stop pose (braking 0.72) reaches 3.77, 0.23 short of cell 4.
  EXPECT_NEAR(margin_of({{c6(2, 2), c6(3, 2)}}, {at(2.7, 2.5, 0.0, 1.2)}), 0.23, 1e-9);
  // At 0.8 cells/s holding one cell: the stop pose (3.17 at its front) is 0.17 deep in cell 3 (I3 only).
  SafetyCounts c;
  EXPECT_NEAR(margin_of({{c6(2, 2)}}, {at(2.5, 2.5, 0.0, 0.8)}, &c), -0.17, 1e-9);
  EXPECT_EQ(c.cannot_stop, 1);
  EXPECT_EQ(c.footprint_outside, 0);
  // The footprint itself 0.05 into cell 3 (I2 and I3).
  EXPECT_NEAR(margin_of({{c6(2, 2)}}, {at(2.7, 2.5)}, &c), -0.05, 1e-9);
  EXPECT_EQ(c.footprint_outside, 1);
}

TEST(SafetyMonitorMargin, TouchingAnEdgeIsZeroNotNegative) {
  EXPECT_EQ(margin_of({{c6(2, 2), c6(1, 2), c6(3, 2)}}, {at(2.5, 2.5 + 0.25)}), 0.0);  // side flush with y = 3
}

TEST(SafetyMonitorMargin, TurningFootprintUsesItsRotatedBounds) {
  // At 45 degrees the bounds are (0.35 + 0.25) / sqrt(2) = 0.4243 on each side of the centre.
  EXPECT_NEAR(margin_of({{c6(2, 2)}}, {at(2.5, 2.5, 0.25 * M_PI)}), 0.5 - 0.6 / std::sqrt(2.0), 1e-9);
}

TEST(SafetyMonitorMargin, AcrossTheTorusSeamOwnCellsCount) {
  // At x = 0.2 the footprint covers cells 5 and 0 of the row; the vehicle holds both columns' three rows, so only
  // cells 1 (0.45 away) and 4 (0.85) are not its own.
  const std::vector<int> mine = {c6(5, 1), c6(5, 2), c6(5, 3), c6(0, 1), c6(0, 2), c6(0, 3)};
  EXPECT_NEAR(margin_of({mine}, {at(0.2, 2.5)}), 0.45, 1e-9);
}

TEST(SafetyMonitorMargin, DistancesOfACellOrMoreAreCapped) {
  std::vector<int> block;
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i) block.push_back(c6(i, j));
  EXPECT_EQ(margin_of({block}, {at(2.5, 2.5)}), SafetyMonitor::kMarginCap);
}

TEST(SafetyMonitorMargin, AnI1ConflictDoesNotHideOwnCells) {
  // Cell (3, 2) is held by both; the monitor's cell map names vehicle 1 there, yet it is vehicle 0's too.
  const double m = margin_of({{c6(2, 2), c6(3, 2)}, {c6(3, 2), c6(4, 2)}}, {at(2.5, 2.5, 0.0, 1.0), at(4.5, 2.5)});
  EXPECT_NEAR(m, 0.15, 1e-9);  // vehicle 0's rear and vehicle 1's front, not a negative stop pose
}

}  // namespace
}  // namespace hw
