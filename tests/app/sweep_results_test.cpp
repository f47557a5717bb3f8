// Sweep results: JSON flattening, CSV round trip, per-series summary statistics, series labels, progress text.
#include <gtest/gtest.h>

#include <cmath>

#include "src/app/sweep_progress.hpp"
#include "src/app/sweep_results.hpp"

namespace hw {

TEST(SweepResults, FlattenJsonUsesDottedNames) {
  const nlohmann::json j = {{"a", 1.5}, {"grid", {{"size", 20}, {"wrap", true}}}, {"name", "x,y"}};
  const auto flat = flatten_json(j);
  std::map<std::string, std::string> m(flat.begin(), flat.end());
  EXPECT_EQ(m.at("a"), "1.5");
  EXPECT_EQ(m.at("grid.size"), "20");
  EXPECT_EQ(m.at("grid.wrap"), "true");
  EXPECT_EQ(m.at("name"), "x,y");
  EXPECT_EQ(m.size(), 4u);
}

TEST(SweepResults, CsvRoundTripKeepsQuotesCommasAndEmptyCells) {
  Table t;
  t.columns = {"a", "b,c", "d"};
  t.rows = {{"1", "say \"hi\"", ""}, {"x\ny", "", "3"}};
  const Table back = parse_csv(csv_text(t));
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.rows, t.rows);
}

TEST(SweepResults, ResultsTableHasSweptColumnsJsonColumnsAndErrors) {
  std::vector<RunRecord> runs(2);
  runs[0].id = 1;
  runs[0].values = {{"planner", "astar"}, {"seed", "1"}};
  runs[0].json = {{"avg_speed", 0.5}, {"safety", {{"cannot_stop", 0}}}};
  runs[1].id = 2;
  runs[1].values = {{"planner", "astar"}, {"seed", "2"}};
  runs[1].error = "missing";
  const Table t = results_table({"planner", "seed"}, runs);
  ASSERT_GE(t.column("sweep.planner"), 0);
  ASSERT_GE(t.column("sweep.seed"), 0);
  ASSERT_GE(t.column("safety.cannot_stop"), 0);
  ASSERT_GE(t.column("error"), 0);
  EXPECT_EQ(t.rows[1][t.column("sweep.seed")], "2");
  EXPECT_EQ(t.rows[0][t.column("avg_speed")], "0.5");
  EXPECT_EQ(t.rows[1][t.column("avg_speed")], "");
  EXPECT_EQ(t.rows[1][t.column("error")], "missing");
}

TEST(SweepResults, SummaryAveragesOverSeedsPerSeriesAndX) {
  Table r;
  r.columns = {"run", "sweep.planner", "vehicles", "avg_speed", "error"};
  // Two planners, two vehicle counts, three seeds each; one failed run that must be ignored.
  const double speeds[2][2][3] = {{{0.7, 0.8, 0.9}, {0.4, 0.5, 0.9}}, {{0.6, 0.6, 0.6}, {0.1, 0.2, 0.3}}};
  int id = 0;
  for (int p = 0; p < 2; ++p)
    for (int v = 0; v < 2; ++v)
      for (int s = 0; s < 3; ++s)
        r.rows.push_back({std::to_string(++id), p ? "rba" : "aha", v ? "40" : "20", std::to_string(speeds[p][v][s]), ""});
  r.rows.push_back({"99", "aha", "20", "5.0", "boom"});
  PlotSpec plot;
  plot.series = {"sweep.planner"};
  const Table s = summary_table(r, plot);
  ASSERT_EQ(s.rows.size(), 4u);
  const int mean = s.column("avg_speed_mean"), sd = s.column("avg_speed_std"), lo = s.column("avg_speed_min"),
            hi = s.column("avg_speed_max"), n = s.column("n"), ci = s.column("avg_speed_ci95");
  ASSERT_GE(ci, 0);
  for (int p = 0; p < 2; ++p) {
    for (int v = 0; v < 2; ++v) {
      const auto& row = s.rows[p * 2 + v];
      const double* x = speeds[p][v];
      const double m = (x[0] + x[1] + x[2]) / 3;
      const double var = ((x[0] - m) * (x[0] - m) + (x[1] - m) * (x[1] - m) + (x[2] - m) * (x[2] - m)) / 2;
      EXPECT_EQ(row[0], p ? "rba" : "aha");
      EXPECT_EQ(row[n], "3");
      EXPECT_NEAR(std::stod(row[mean]), m, 1e-5);
      EXPECT_NEAR(std::stod(row[sd]), std::sqrt(var), 1e-5);
      EXPECT_NEAR(std::stod(row[ci]), 4.3026527 * std::sqrt(var) / std::sqrt(3.0), 1e-5);  // t(0.975, 2)
      EXPECT_NEAR(std::stod(row[lo]), std::min({x[0], x[1], x[2]}), 1e-6);
      EXPECT_NEAR(std::stod(row[hi]), std::max({x[0], x[1], x[2]}), 1e-6);
    }
  }
}

TEST(SweepResults, PlotBarsAreTheConfidenceInterval) {
  Table r;
  r.columns = {"run", "sweep.planner", "vehicles", "avg_speed", "error"};
  const double ys[4] = {0.2, 0.4, 0.9, 0.5};  // at 20 vehicles; one run at 40 (no interval)
  for (int k = 0; k < 4; ++k) r.rows.push_back({std::to_string(k + 1), "aha", "20", std::to_string(ys[k]), ""});
  r.rows.push_back({"5", "aha", "40", "0.3", ""});
  PlotSpec plot;
  plot.series = {"sweep.planner"};
  const PlotDef def = summary_plot(summary_table(r, plot), plot, "avg_speed", "t");
  ASSERT_EQ(def.lines.size(), 1u);
  const PlotLine& l = def.lines[0];
  ASSERT_EQ(l.x.size(), 2u);
  const double half = 3.1824463 * std::sqrt((0.09 + 0.01 + 0.16 + 0.0) / 3) / 2;  // t(0.975, 3) s / sqrt(4)
  EXPECT_NEAR(l.y[0], 0.5, 1e-6);
  EXPECT_NEAR(l.lo[0], 0.5 - half, 1e-5);
  EXPECT_NEAR(l.hi[0], 0.5 + half, 1e-5);
  EXPECT_NEAR(l.lo[1], 0.3, 1e-9);  // one sample: a bar of zero length
  EXPECT_NEAR(l.hi[1], 0.3, 1e-9);
  EXPECT_NE(def.ylabel.find("95 % CI"), std::string::npos);
}

TEST(SweepResults, SeriesDefaultsAndLabels) {
  EXPECT_EQ(default_series({"planner", "planner.congestion.enabled", "vehicles", "seed"}, "vehicles"),
            (std::vector<std::string>{"sweep.planner", "sweep.planner.congestion.enabled"}));
  EXPECT_EQ(series_label({"sweep.planner", "sweep.planner.congestion.enabled"}, {"aha", "true"}), "aha +CA");
  EXPECT_EQ(series_label({"sweep.planner", "sweep.planner.congestion.enabled"}, {"aha", "false"}), "aha");
  EXPECT_EQ(series_label({"sweep.hub.period"}, {"0.2"}), "period=0.2");
}

TEST(SweepResults, RunFileNamesSortInRunOrder) {
  EXPECT_LT(run_file_name(9, 12000), run_file_name(10, 12000));
  EXPECT_LT(run_file_name(99, 100), run_file_name(100, 100));
}

TEST(SweepProgress, BarShowsCountsAndLinearEta) {
  const std::string half = SweepProgress::format("sweep", 5, 10, 20.0);
  EXPECT_NE(half.find("5/10 runs"), std::string::npos) << half;
  EXPECT_NE(half.find("ETA 20 s"), std::string::npos) << half;
  EXPECT_NE(half.find("[###############...............]"), std::string::npos) << half;
  const std::string quarter = SweepProgress::format("sweep", 2.5, 10, 10.0);
  EXPECT_NE(quarter.find("2/10 runs"), std::string::npos) << quarter;
  EXPECT_NE(quarter.find("ETA 30 s"), std::string::npos) << quarter;
  EXPECT_NE(SweepProgress::format("sweep", 10, 10, 3.0).find("done"), std::string::npos);
}

}  // namespace hw
