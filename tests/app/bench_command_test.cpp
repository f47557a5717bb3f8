// `highways bench` on a tiny configuration: every table and series row is written, with consistent ratios.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "src/app/sweep_results.hpp"
#include "tests/app/cli_util.hpp"

namespace hw {

TEST(BenchCommand, TinyBenchWritesTableSeriesAndRatios) {
  const auto dir = test::temp_dir("bench");
  const auto r = test::highways("bench --planners astar --dynamics ideal --grid 8 --vehicles 6 --duration 5 "
                                "--series-grids 8,12 --series-duration 3 --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "bench.json"));
  ASSERT_EQ(j.at("table2").size(), 1u);
  ASSERT_EQ(j.at("series").size(), 2u);
  const auto& t = j.at("table2")[0];
  EXPECT_EQ(t.at("vehicles").get<int>(), 6);
  EXPECT_DOUBLE_EQ(t.at("sim_time_s").get<double>(), 5.0);
  EXPECT_NEAR(t.at("realtime_factor").get<double>(), 5.0 / t.at("wall_time_s").get<double>(), 1e-6);
  EXPECT_EQ(j.at("series")[1].at("vehicles").get<int>(), 36);  // 0.25 * 12 * 12
  const Table csv = parse_csv(test::slurp(dir / "bench_series.csv"));
  EXPECT_EQ(csv.rows.size(), 2u);
  EXPECT_GE(csv.column("wall_time_s"), 0);
  EXPECT_NE(test::slurp(dir / "table2.md").find("| astar | ideal | 8x8 | 6 |"), std::string::npos);
  const auto bad = test::highways("bench --planners nosuch --out " + (dir / "x").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x" / "bench.json"));
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, Box2dAloneIsTimedInTheSameProcessForBox2dRowsOnly) {
  const auto dir = test::temp_dir("bench_alone");
  const auto r = test::highways("bench --planners astar --dynamics ideal,box2d --grid 8 --vehicles 6 --duration 2 "
                                "--no-series --box2d-alone --quiet --json " + (dir / "b.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "b.json"));
  ASSERT_EQ(j.at("table2").size(), 2u);
  EXPECT_FALSE(j.at("table2")[0].contains("ratio_to_box2d_alone"));  // ideal row
  const auto& b = j.at("table2")[1];
  ASSERT_TRUE(b.contains("box2d_alone_cpu_realtime_factor"));
  const double alone = b.at("box2d_alone_cpu_realtime_factor").get<double>();
  EXPECT_NEAR(alone, 2.0 / b.at("box2d_alone_cpu_time_s").get<double>(), 1e-6 * alone);
  EXPECT_NEAR(b.at("ratio_to_box2d_alone").get<double>(), b.at("cpu_realtime_factor").get<double>() / alone, 1e-9);
  std::filesystem::remove_all(dir);
}

}  // namespace hw
