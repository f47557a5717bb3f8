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

}  // namespace hw
