// `highways run` end to end: summary, JSON fields, determinism, bad input, strict mode.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "tests/app/cli_util.hpp"

namespace hw {

namespace fs = std::filesystem;

namespace {
const char* kSmall = "grid: {size: 12}\ndynamics: ideal\nvehicles: {count: 20}\nduration: 30\nseed: 4\n";
}

TEST(RunCommand, WritesTheRunJson) {
  const auto dir = test::temp_dir("json");
  test::write(dir / "s.yaml", kSmall);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --json " + (dir / "r.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("average speed"), std::string::npos);
  const auto j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  for (const char* k : {"planner", "dynamics", "grid", "vehicles", "seed", "sim_time_s", "wall_time_s",
                        "realtime_factor", "avg_speed", "missions_completed", "throughput", "safety"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  for (const char* k : {"reservation_overlaps", "footprint_outside", "cannot_stop", "vehicle_contacts"}) {
    EXPECT_EQ(j["safety"][k], 0) << k;
  }
  EXPECT_EQ(j["vehicles"], 20);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 30.0);
  EXPECT_NEAR(j["throughput"].get<double>(), j["missions_completed"].get<double>() / 30.0, 1e-12);
  // CPU per simulated second, as issue 14's figures count it: the run's own, and the whole process's (which adds
  // start-up and set-up, so it is at least the run's).
  const double cpu = j["cpu_time_s"].get<double>();
  ASSERT_GT(cpu, 0.0);
  EXPECT_NEAR(j["cpu_realtime_factor"].get<double>(), 30.0 / cpu, 1e-9);
  EXPECT_GE(j["process_cpu_time_s"].get<double>(), cpu);
}

// libOSMesa (and Mesa's LLVM behind it) is loaded only when a frame is drawn: mapping and relocating it cost about
// 60 ms of CPU at every start of every command (render/gl_api.cpp). The dynamic loader's own log says what it loaded.
TEST(RunCommand, TheStallWarningSaysHowManyOpenStallsStand) {
  // The plain planner's head-on lock (tests/sim/stall_detector_test.cpp): one event, open and standing at the end.
  const auto dir = test::temp_dir("stall_warning");
  test::write(dir / "s.yaml", test::kHeadOnLock);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("1 stall event(s) in all, 1 still open at the end (JSON 'stalls'), 1 of them standing"),
            std::string::npos)
      << r.err;
}

TEST(RunCommand, RunNeverLoadsOsmesaButRenderDoes) {
  const auto dir = test::temp_dir("lazy_gl");
  test::write(dir / "s.yaml", kSmall);
  const auto r = test::highways_env("LD_DEBUG=files", "run " + (dir / "s.yaml").string() + " --duration 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("libyaml-cpp"), std::string::npos) << "LD_DEBUG gave no loader log";
  EXPECT_EQ(r.err.find("libOSMesa"), std::string::npos) << "run loaded libOSMesa";
  const auto v = test::highways_env("LD_DEBUG=files", "render " + (dir / "s.yaml").string() +
                                                         " --from 0 --to 0.2 --fps 5 --size 64 --out " +
                                                         (dir / "frames").string());
  ASSERT_EQ(v.code, 0) << v.err.substr(v.err.size() > 2000 ? v.err.size() - 2000 : 0);
  EXPECT_NE(v.err.find("libOSMesa"), std::string::npos) << "render drew without loading libOSMesa?";
}

TEST(RunCommand, SameSeedSameJsonApartFromTiming) {
  const auto dir = test::temp_dir("det");
  test::write(dir / "s.yaml", kSmall);
  auto run = [&](const std::string& name, const std::string& extra) {
    const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet " + extra + " --json " +
                                  (dir / name).string());
    EXPECT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(test::slurp(dir / name));
    for (const char* k : {"wall_time_s", "realtime_factor", "plan_time_mean_us", "plan_time_max_us", "cpu_time_s",
                          "cpu_realtime_factor", "process_cpu_time_s"})
      j.erase(k);
    return j;
  };
  const auto a = run("a.json", ""), b = run("b.json", ""), c = run("c.json", "--seed 5");
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_NE(a.dump(), c.dump());  // the seed matters
}

TEST(RunCommand, CommandLineOptionsOverrideTheFile) {
  const auto dir = test::temp_dir("opts");
  test::write(dir / "s.yaml", kSmall);
  const auto r = test::highways("run " + (dir / "s.yaml").string() +
                                " --vehicles 7 --duration 5 --seed 9 --set limits.v_max=2 --json " +
                                (dir / "r.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  EXPECT_EQ(j["vehicles"], 7);
  EXPECT_EQ(j["seed"], 9);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 5.0);
}

struct BadCase {
  const char* name;
  const char* yaml;
  const char* args;
  const char* where;  // expected "FILE:LINE:COL" suffix after the file name ("" = only the file)
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, OneLineExitTwoNoOutput) {
  const BadCase& c = GetParam();
  const auto dir = test::temp_dir(std::string("bad_") + c.name);
  const auto file = dir / "bad.yaml";
  test::write(file, c.yaml);
  const auto json = dir / "r.json";
  const auto r = test::highways("run " + file.string() + " " + c.args + " --json " + json.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + c.where), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(json)) << "partial output written";
  EXPECT_EQ(fs::directory_iterator(dir) == fs::directory_iterator(), false);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u) << "only the scenario file may be in the directory";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadCase{"syntax", "grid: {size: 10\nvehicles: {count: 3}\n", "", ":2:"},
        BadCase{"type", "grid: {size: abc}\nvehicles: {count: 3}\n", "", ":1:14:"},
        BadCase{"missing", "grid: {size: 10}\n", "", ":1:1:"},
        BadCase{"unknown", "grid: {size: 10}\nvehicles: {count: 3, colour: red}\n", "", ":2:22:"},
        BadCase{"nonpositive", "grid: {size: 10}\nvehicles: {count: 3}\nphysics: {dt: 0}\n", "", ":3:15:"},
        BadCase{"crowded", "grid: {size: 3}\nvehicles: {count: 10}\n", "", ":2:19:"},
        BadCase{"samestart", "grid: {size: 5}\nvehicles:\n  list:\n  - {start: [1, 1]}\n  - {start: [1, 1]}\n", "",
                ":5:13:"},
        BadCase{"offgrid", "grid: {size: 5}\nvehicles:\n  list:\n  - {start: [1, 1], targets: [[5, 0]]}\n", "",
                ":4:31:"},
        BadCase{"planner", "grid: {size: 10}\nvehicles: {count: 3}\nplanner: {name: dijkstra}\n", "", ":3:17:"},
        BadCase{"plannerparam", "grid: {size: 10}\nvehicles: {count: 3}\nplanner: {name: astar, foo: 1}\n", "",
                ":3:29:"},
        BadCase{"dynamics", "grid: {size: 10}\nvehicles: {count: 3}\ndynamics: mujoco\n", "", ":3:11:"},
        BadCase{"override", "grid: {size: 10}\nvehicles: {count: 3}\n", "--set grid.size=-3", " (--set)"},
        BadCase{"cliplanner", "grid: {size: 10}\nvehicles: {count: 3}\n", "--planner nope", ""},
        BadCase{"binary", "\x01\x02\x00\xff\xfe garbage", "", ":1:1:"}));

TEST(RunCommand, MissingFileAndDirectoryAreInputErrors) {
  const auto dir = test::temp_dir("missing");
  auto r = test::highways("run " + (dir / "nope.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nope.yaml"), std::string::npos);
  r = test::highways("run " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("directory"), std::string::npos);
  r = test::highways("run " + (dir / "nope.yaml").string() + " --bogus-flag");
  EXPECT_EQ(r.code, 2);
}

TEST(RunCommand, UnwritableJsonIsAnInputError) {
  const auto dir = test::temp_dir("unwritable");
  test::write(dir / "s.yaml", kSmall);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --json " + (dir / "no/such/dir/r.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
}

TEST(RunCommand, HelpOnEverySubcommand) {
  EXPECT_EQ(test::highways("--help").code, 0);
  const auto r = test::highways("run --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--strict"), std::string::npos);
}

}  // namespace hw

namespace hw {

// `run --strict` on the shipped rogue-vehicle scenarios (scenarios/faults/): exit 3, one line on stderr naming the
// invariant, the time, the vehicle and the cells; no JSON. Without --strict the same run finishes (exit 0) and
// reports the violations in the JSON.
class StrictRogue : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(StrictRogue, ExitsThreeWithOneLine) {
  const auto& [kind, dynamics] = GetParam();
  const std::string file = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/faults/rogue_" + kind + ".yaml";
  const auto dir = test::temp_dir(std::string("strict_") + kind + "_" + dynamics);
  const auto json = dir / "r.json";
  const std::string args = file + " --quiet --dynamics " + dynamics + " --json " + json.string();
  const auto r = test::highways("run " + args + " --strict");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("highways: strict: I", 0), 0u) << r.err;  // I2 or I3
  for (const char* word : {" violated at t=", "vehicle 3 ", "cells [", "but holds ["})
    EXPECT_NE(r.err.find(word), std::string::npos) << word << " missing in: " << r.err;
  EXPECT_FALSE(fs::exists(json));
  const auto ok = test::highways("run " + args);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(test::slurp(json));
  EXPECT_GT(j["safety"]["cannot_stop"].get<long>(), 0);
  EXPECT_GT(j["safety"]["footprint_outside"].get<long>(), 0);
  EXPECT_GE(j["faults_injected"].get<long>(), 1);
}

INSTANTIATE_TEST_SUITE_P(Kinds, StrictRogue,
                         ::testing::Combine(::testing::Values("no_brakes", "ignores_reservations", "stuck_throttle"),
                                            ::testing::Values("ideal", "box2d")),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                         });

TEST(RunCommand, WarmupAveragesOverTheWindowAfterIt) {
  const auto dir = test::temp_dir("warmup");
  test::write(dir / "s.yaml", kSmall);
  const std::string s = (dir / "s.yaml").string();
  // The same run to 15 s (the warm-up) and to 30 s: the window's missions are the difference.
  ASSERT_EQ(test::highways("run " + s + " --quiet --duration 15 --json " + (dir / "a.json").string()).code, 0);
  const auto r = test::highways("run " + s + " --quiet --warmup 15 --json " + (dir / "b.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("after the 15 s warm-up"), std::string::npos) << r.out;
  const auto a = nlohmann::json::parse(test::slurp(dir / "a.json"));
  const auto b = nlohmann::json::parse(test::slurp(dir / "b.json"));
  EXPECT_DOUBLE_EQ(b["warmup_s"].get<double>(), 15.0);
  const long whole = b["whole_run"]["missions_completed"].get<long>();
  const long window = b["missions_completed"].get<long>();
  EXPECT_EQ(window, whole - a["missions_completed"].get<long>());
  EXPECT_GT(window, 0);
  EXPECT_NEAR(b["throughput"].get<double>(), window / 15.0, 1e-12);
  EXPECT_NE(b["avg_speed"].get<double>(), b["whole_run"]["avg_speed"].get<double>());
}

}  // namespace hw
