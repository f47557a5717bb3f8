// Paired comparisons of sweep lines: per-seed differences, t-based intervals, the "next best" line per x.
#include "src/app/paired_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

/// Results of three planners at two fleet sizes over seeds 1..4; rba is aha minus a seed-independent 0.05 plus
/// tiny noise at 20 vehicles, and at 40 vehicles fha leads rba while aha's lead over fha is inside the noise.
Table three_planners() {
  Table r;
  r.columns = {"run", "sweep.planner", "sweep.seed", "vehicles", "avg_speed", "error"};
  const double aha[2][4] = {{0.60, 0.70, 0.50, 0.65}, {0.40, 0.45, 0.35, 0.50}};
  const double rba[2][4] = {{0.55, 0.66, 0.44, 0.60}, {0.30, 0.30, 0.30, 0.30}};
  const double fha[2][4] = {{0.30, 0.30, 0.30, 0.30}, {0.42, 0.40, 0.40, 0.46}};
  int id = 0;
  for (int v = 0; v < 2; ++v) {
    for (int s = 0; s < 4; ++s) {
      const std::string veh = v ? "40" : "20", seed = std::to_string(s + 1);
      r.rows.push_back({std::to_string(++id), "aha", seed, veh, std::to_string(aha[v][s]), ""});
      r.rows.push_back({std::to_string(++id), "rba", seed, veh, std::to_string(rba[v][s]), ""});
      r.rows.push_back({std::to_string(++id), "fha", seed, veh, std::to_string(fha[v][s]), ""});
    }
  }
  r.rows.push_back({"99", "rba", "5", "20", "9.9", ""});      // no partner in aha: left out
  r.rows.push_back({"100", "aha", "6", "20", "9.9", "boom"});  // failed run: left out
  return r;
}

PlotSpec by_planner() {
  PlotSpec p;
  p.series = {"sweep.planner"};
  return p;
}

TEST(PairedTable, DifferencesArePerSeed) {
  const auto rows = paired_rows(three_planners(), by_planner(), "avg_speed", "aha", "rba");
  ASSERT_EQ(rows.size(), 2u);
  const PairedRow& r = rows[0];
  EXPECT_EQ(r.x, 20);
  EXPECT_EQ(r.diff.n, 4);
  // differences 0.05 0.04 0.06 0.05: mean 0.05, sd sqrt(0.0002/3)
  EXPECT_NEAR(r.diff.mean, 0.05, 1e-9);
  EXPECT_NEAR(r.diff.half, 3.1824463 * std::sqrt(0.0002 / 3) / 2, 1e-6);
  EXPECT_TRUE(r.diff.excludes_zero());
  EXPECT_NEAR(r.a_ci.mean, 0.6125, 1e-9);
  EXPECT_NEAR(r.b_ci.mean, 0.5625, 1e-9);
  // The unpaired intervals overlap although the paired one excludes 0.
  EXPECT_GT(r.a_ci.lo(), 0.0);
  EXPECT_LT(r.a_ci.lo(), r.b_ci.hi());
}

TEST(PairedTable, NextBestIsChosenPerX) {
  const auto rows = paired_rows(three_planners(), by_planner(), "avg_speed", "aha", kNextBest);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].b, "rba");
  EXPECT_EQ(rows[1].b, "fha");
  // 40 vehicles: differences -0.02 0.05 -0.05 0.04: the interval contains 0.
  EXPECT_NEAR(rows[1].diff.mean, 0.005, 1e-9);
  EXPECT_FALSE(rows[1].diff.excludes_zero());
  const Table t = paired_table(rows, "vehicles");
  EXPECT_EQ(t.rows[0][t.column("significant")], "yes");
  EXPECT_EQ(t.rows[1][t.column("significant")], "no");
  EXPECT_EQ(t.rows[1][t.column("b")], "fha");
  const std::string md = paired_markdown(rows, "vehicles", "avg_speed");
  EXPECT_NE(md.find("**0.050 ±"), std::string::npos) << md;
  EXPECT_NE(md.find("| 40 | 4 | aha |"), std::string::npos) << md;
}

TEST(PairedTable, UnknownLineOrColumnIsAnInputError) {
  EXPECT_THROW(paired_rows(three_planners(), by_planner(), "avg_speed", "whca", "rba"), InputError);
  EXPECT_THROW(paired_rows(three_planners(), by_planner(), "nope", "aha", "rba"), InputError);
  EXPECT_THROW(paired_rows(three_planners(), by_planner(), "avg_speed", "aha", "rba", "sweep.nope"), InputError);
}

}  // namespace
}  // namespace hw
