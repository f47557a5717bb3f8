// The lifelong-MAPF view of a run (src/app/lifelong_view.*): throughput_window over the last half of the run and
// missions_by_vehicle {min, median, max}, and stalls_open_window (the mean number of open stall events over the
// last half), in `run --json` and in every sweep run JSON.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/app/lifelong_view.hpp"
#include "tests/app/cli_util.hpp"

namespace hw {

TEST(CountSpread, OddEvenAndEmpty) {
  const CountSpread odd = count_spread({5, 1, 3});
  EXPECT_EQ(odd.min, 1);
  EXPECT_DOUBLE_EQ(odd.median, 3.0);
  EXPECT_EQ(odd.max, 5);
  const CountSpread even = count_spread({7, 0, 2, 3});  // sorted 0 2 3 7: median (2 + 3) / 2
  EXPECT_EQ(even.min, 0);
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_EQ(even.max, 7);
  const CountSpread none = count_spread({});
  EXPECT_EQ(none.min, 0);
  EXPECT_DOUBLE_EQ(none.median, 0.0);
  EXPECT_EQ(none.max, 0);
}

TEST(MeanOpenStalls, TimeInsideTheWindowOverItsLength) {
  auto ev = [](double in, double out) {
    StallEvent e;
    e.detected_s = in;
    e.cleared_s = out;
    return e;
  };
  // Window [10, 20]: [0, 5] lies before it (0 s), [8, 14] overlaps its start (4 s), [12, open] runs to its end
  // (8 s), [15, 17] lies inside (2 s), [25, open] after it (0 s): 14 s over 10 s.
  const std::vector<StallEvent> events = {ev(0, 5), ev(8, 14), ev(12, -1), ev(15, 17), ev(25, -1)};
  EXPECT_DOUBLE_EQ(mean_open_stalls(events, 10.0, 20.0), 1.4);
  EXPECT_DOUBLE_EQ(mean_open_stalls(events, 0.0, 30.0), (5.0 + 6.0 + 18.0 + 2.0 + 5.0) / 30.0);
  EXPECT_DOUBLE_EQ(mean_open_stalls(events, 10.0, 10.0), 0.0);  // an empty window
  EXPECT_DOUBLE_EQ(mean_open_stalls({}, 0.0, 30.0), 0.0);
}

namespace {

// 30 s with timeline samples every 5 s: the sample at 15 s is the half-time mark.
const char* kRun =
    "grid: {size: 12}\ndynamics: ideal\nvehicles: {count: 20}\nduration: 30\nseed: 4\n"
    "monitor: {timeline_period: 5}\n";

// The run JSON's lifelong fields agree with its own timeline and totals.
void expect_consistent(const nlohmann::json& j) {
  ASSERT_TRUE(j.contains("throughput_window"));
  ASSERT_TRUE(j.contains("missions_by_vehicle"));
  ASSERT_TRUE(j.contains("stalls_open_window"));
  EXPECT_GE(j["stalls_open_window"].get<double>(), 0.0);
  const nlohmann::json& tl = j["timeline"];
  long at_half = -1, at_end = -1;
  for (const auto& p : tl) {
    if (std::abs(p["t"].get<double>() - 15.0) < 1e-9) at_half = p["missions"].get<long>();
    if (std::abs(p["t"].get<double>() - 30.0) < 1e-9) at_end = p["missions"].get<long>();
  }
  ASSERT_GE(at_half, 0);
  ASSERT_EQ(at_end, j["missions_completed"].get<long>());
  EXPECT_GT(at_half, 0);  // missions in both halves, so the window differs from the whole run
  EXPECT_NEAR(j["throughput_window"].get<double>(), (at_end - at_half) / 15.0, 1e-12);
  const auto& m = j["missions_by_vehicle"];
  const int n = j["vehicles"].get<int>();
  const long total = j["missions_completed"].get<long>();
  EXPECT_LE(m["min"].get<int>(), m["median"].get<double>());
  EXPECT_LE(m["median"].get<double>(), m["max"].get<int>());
  EXPECT_LE(static_cast<long>(m["min"].get<int>()) * n, total);
  EXPECT_GE(static_cast<long>(m["max"].get<int>()) * n, total);
  EXPECT_LT(m["min"].get<int>(), m["max"].get<int>());  // 20 vehicles in 30 s do not all finish alike
  // The longest wait without progress: a wait that ended (or was read) by then, of one of the vehicles.
  ASSERT_TRUE(j.contains("no_progress_max_s"));
  const double wait = j["no_progress_max_s"].get<double>(), at = j["no_progress_max_at_s"].get<double>();
  EXPECT_GT(wait, 0.0);  // every vehicle stands at least while it turns or waits for its first grant
  EXPECT_LE(wait, at);
  EXPECT_LE(at, j["sim_time_s"].get<double>());
  EXPECT_GE(j["no_progress_max_vehicle"].get<int>(), 0);
  EXPECT_LT(j["no_progress_max_vehicle"].get<int>(), n);
  // The longest mission: a wait lies inside one mission, so it is at least the longest wait; and the vehicle with
  // the fewest missions spent the whole run on min + 1 of them (the last unfinished, read once a second), so one
  // took at least sim_time / (min + 1) less a second.
  ASSERT_TRUE(j.contains("stalls_open_standing"));
  EXPECT_GE(j["stalls_open_standing"].get<long>(), 0);
  EXPECT_LE(j["stalls_open_standing"].get<long>(), j["stalls_open"].get<long>());
  ASSERT_TRUE(j.contains("mission_time_max_s"));
  const double mission = j["mission_time_max_s"].get<double>(), mission_at = j["mission_time_max_at_s"].get<double>();
  const double t = j["sim_time_s"].get<double>();
  EXPECT_GE(mission, wait);
  EXPECT_LE(mission, mission_at);
  EXPECT_LE(mission_at, t);
  EXPECT_GE(mission, t / (m["min"].get<int>() + 1) - 1.0);
  EXPECT_GE(j["mission_time_max_vehicle"].get<int>(), 0);
  EXPECT_LT(j["mission_time_max_vehicle"].get<int>(), n);
}

}  // namespace

TEST(LifelongView, RunJsonWindowMatchesItsTimeline) {
  const auto dir = test::temp_dir("lifelong_run");
  test::write(dir / "s.yaml", kRun);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet --json " + (dir / "r.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_consistent(nlohmann::json::parse(test::slurp(dir / "r.json")));
}

// The plain planner's head-on lock (tests/sim/stall_detector_test.cpp): one event, detected in the first half and
// open to the end, so it is open for the whole last half; the field agrees with the run's own list of events.
TEST(LifelongView, StallsOpenWindowIsTheMeanOverTheLastHalfOfTheEventList) {
  const auto dir = test::temp_dir("lifelong_stalls");
  test::write(dir / "s.yaml", test::kHeadOnLock);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet --json " + (dir / "r.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  ASSERT_TRUE(j.contains("stalls_open_window"));
  const double t = j["sim_time_s"].get<double>(), half = t / 2;
  double open_time = 0.0;
  for (const auto& e : j["stalls"]) {
    const double in = e["detected_s"].get<double>();
    const double out = e["cleared_s"].is_null() ? t : e["cleared_s"].get<double>();
    open_time += std::max(0.0, std::min(out, t) - std::max(in, half));
  }
  ASSERT_EQ(j["stalls"].size(), 1u);
  ASSERT_LT(j["stalls"][0]["detected_s"].get<double>(), half);  // so a window from 0 would give less than 1
  EXPECT_NEAR(j["stalls_open_window"].get<double>(), open_time / (t - half), 1e-12);
  EXPECT_NEAR(j["stalls_open_window"].get<double>(), 1.0, 1e-12);
}

TEST(LifelongView, WarmupDoesNotMoveTheHalfTimeMark) {
  const auto dir = test::temp_dir("lifelong_warm");
  test::write(dir / "s.yaml", kRun);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet --warmup 20 --json " +
                                (dir / "r.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  auto whole = j;
  whole["missions_completed"] = j["whole_run"]["missions_completed"];  // the timeline covers the whole run
  expect_consistent(whole);
}

TEST(LifelongView, SweepRunJsonHasTheFields) {
  const auto dir = test::temp_dir("lifelong_sweep");
  test::write(dir / "base.yaml", kRun);
  test::write(dir / "s_sweep.yaml", "base: base.yaml\nsweep: {seed: [4]}\n");
  const auto r = test::highways("sweep " + (dir / "s_sweep.yaml").string() + " --quiet --jobs 1 --out " +
                                (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  expect_consistent(nlohmann::json::parse(test::slurp(dir / "out" / "runs" / "run_0001.json")));
  const std::string csv = test::slurp(dir / "out" / "results.csv");
  EXPECT_NE(csv.find("throughput_window"), std::string::npos);
  EXPECT_NE(csv.find("missions_by_vehicle.median"), std::string::npos);
  EXPECT_NE(csv.find("stalls_open_window"), std::string::npos);
}

}  // namespace hw
