// `highways bench` on a tiny configuration: every table and series row is written, with consistent ratios.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "src/app/bench_command.hpp"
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

TEST(BenchCommand, SteadySeriesOnBothAxesWithFits) {
  const auto dir = test::temp_dir("bench_steady");
  const auto r = test::highways("bench --planners astar --dynamics ideal --no-table --series-grids 8,12,16 "
                                "--series-vehicles 4,8,16 --series-vehicles-grid 10 --series-duration 4 "
                                "--series-warmup 1 --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "bench.json"));
  ASSERT_EQ(j.at("series").size(), 6u);
  for (const auto& s : j.at("series")) {
    EXPECT_DOUBLE_EQ(s.at("warmup_s").get<double>(), 1.0);
    // CPU over [1, 4] s only: at most the whole run's CPU over 3 simulated seconds.
    EXPECT_LE(s.at("cpu_per_sim_s").get<double>() * 3.0, s.at("cpu_time_s").get<double>() + 1e-6);
  }
  EXPECT_EQ(j.at("series")[3].at("series"), "fleet");
  EXPECT_EQ(j.at("series")[3].at("grid").get<int>(), 10);
  ASSERT_EQ(j.at("fits").size(), 2u);
  EXPECT_EQ(j.at("fits")[0].at("points").get<int>(), 3);
  EXPECT_NE(test::slurp(dir / "scaling.md").find("fixed grid 10x10"), std::string::npos);
  EXPECT_EQ(test::highways("bench --no-table --series-vehicles 101 --series-vehicles-grid 10 --out " +
                           (dir / "y").string()).code, 2);
  EXPECT_EQ(test::highways("bench --no-table --series-warmup 5 --series-duration 4 --out " + (dir / "y").string()).code, 2);
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, ScalingFitRecoversExponentsPerSeries) {
  // grid series: cpu = 2e-4 n^1.5 exactly; fleet series: cpu = 1e-3 n^1.0 times noise factors.
  nlohmann::json series = nlohmann::json::array();
  const double noise[4] = {1.05, 0.97, 1.02, 0.99};
  for (int k = 0; k < 4; ++k) {
    const double n = 100.0 * (1 << k);
    series.push_back({{"planner", "aha"}, {"dynamics", "ideal"}, {"series", "grid"}, {"vehicles", n},
                      {"density", 0.25}, {"sim_time_s", 10.0}, {"warmup_s", 2.0}, {"cpu_per_sim_s", 2e-4 * std::pow(n, 1.5)}});
    series.push_back({{"planner", "aha"}, {"dynamics", "ideal"}, {"series", "fleet"}, {"vehicles", n}, {"grid", 100},
                      {"sim_time_s", 10.0}, {"warmup_s", 2.0}, {"cpu_per_sim_s", 1e-3 * n * noise[k]}});
  }
  const nlohmann::json fits = scaling_fits(series);
  ASSERT_EQ(fits.size(), 2u);
  for (const auto& f : fits) {
    if (f.at("series") == "grid") {
      EXPECT_NEAR(f.at("exponent").get<double>(), 1.5, 1e-9);
      EXPECT_NEAR(f.at("exponent_ci95").get<double>(), 0.0, 1e-6);
    } else {
      // log-log least squares by hand: slope 0.981785, se 0.0241717, t(0.975, 2) = 4.3027
      EXPECT_NEAR(f.at("exponent").get<double>(), 0.981785, 1e-5);
      EXPECT_NEAR(f.at("exponent_ci95").get<double>(), 4.3026527 * 0.0241717, 1e-5);
    }
  }
}

}  // namespace hw
