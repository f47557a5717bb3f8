// `highways tune` end to end on a tiny scenario: the fragment loads as overrides, the Markdown has the table, bad
// parameters exit 2 without output.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "src/app/sweep_spec.hpp"
#include "tests/app/cli_util.hpp"

namespace hw {

TEST(TuneCommand, WritesAFragmentThatScenariosAccept) {
  const auto dir = test::temp_dir("tune");
  const std::string base = std::string(HIGHWAYS_SOURCE_DIR) + "/tests/app/sweep_data/tiny.yaml";
  const auto frag = dir / "t.yaml";
  const auto r = test::highways("tune " + base + " --planner astar --params replan_after --seeds 2 --passes 1 "
                                "--refinements 0 --duration 8 --quiet --out " + frag.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ov = fragment_overrides(frag.string());
  ASSERT_EQ(ov.size(), 1u);
  EXPECT_EQ(ov[0].key, "planner.astar.replan_after");
  const double v = std::stod(ov[0].value);
  EXPECT_GE(v, 0.1);  // inside the parameter's range
  const Scenario sc = load_scenario(base, planner_catalog(), ov);
  EXPECT_NO_THROW((void)make_simulator(sc));
  const std::string md = test::slurp(dir / "t.md");
  EXPECT_NE(md.find("| `replan_after` |"), std::string::npos) << md;
  // Unknown parameter: exit 2, nothing written.
  const auto bad = test::highways("tune " + base + " --planner astar --params nosuch --out " + (dir / "b.yaml").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("nosuch"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "b.yaml"));
  std::filesystem::remove_all(dir);
}

TEST(TuneCommand, ThroughputObjectiveScoresByMissionsPerSecond) {
  // The tuned score written with --objective throughput is the mean throughput of the runs at the tuned point.
  const auto dir = test::temp_dir("tune_thr");
  const std::string base = std::string(HIGHWAYS_SOURCE_DIR) + "/tests/app/sweep_data/tiny.yaml";
  const auto frag = dir / "t.yaml";
  const auto r = test::highways("tune " + base + " --planner astar --params replan_after --seeds 2 --passes 1 "
                                "--refinements 0 --duration 8 --quiet --objective throughput --out " + frag.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string y = test::slurp(frag);
  const auto at = y.find("-> tuned ");
  ASSERT_NE(at, std::string::npos) << y;
  const double tuned = std::stod(y.substr(at + 9));
  EXPECT_NE(y.find("missions/s"), std::string::npos) << y;
  const auto ov = fragment_overrides(frag.string());
  ASSERT_EQ(ov.size(), 1u);
  double sum = 0;
  for (int seed = 1; seed <= 2; ++seed) {
    const auto j = dir / ("run" + std::to_string(seed) + ".json");
    const auto run = test::highways("run " + base + " --duration 8 --quiet --seed " + std::to_string(seed) +
                                    " --set " + ov[0].key + "=" + ov[0].value + " --json " + j.string());
    ASSERT_EQ(run.code, 0) << run.err;
    sum += nlohmann::json::parse(test::slurp(j)).at("throughput").get<double>();
  }
  EXPECT_NEAR(tuned, sum / 2, 1e-4);
  EXPECT_GT(tuned, 0.0);
  std::filesystem::remove_all(dir);
}

}  // namespace hw
