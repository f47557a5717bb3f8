// Sweep files: parsing, expansion into runs, errors located in the sweep file, shell quoting of job lines.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "src/app/sweep_spec.hpp"
#include "src/core/input_error.hpp"
#include "tests/app/cli_util.hpp"

namespace hw {
namespace {

const std::string kData = std::string(HIGHWAYS_SOURCE_DIR) + "/tests/app/sweep_data/";

std::string value_of(const SweepRun& r, const std::string& key) {
  for (const auto& [k, v] : r.values)
    if (k == key) return v;
  return "<none>";
}

std::string override_of(const SweepRun& r, const std::string& key) {
  std::string found = "<none>";
  for (const auto& o : r.overrides)
    if (o.key == key) found = o.value;  // the last one wins, as in load_scenario
  return found;
}

}  // namespace

TEST(SweepSpec, EveryCombinationOnceLastAxisFastest) {
  const SweepSpec s = parse_sweep(
      "base: tiny.yaml\nsweep:\n  planner: [astar]\n  vehicles: {from: 2, to: 6, step: 2}\n  seed: [1, 2]\n",
      kData + "x.yaml");
  EXPECT_EQ(s.base, std::filesystem::path(kData + "tiny.yaml").lexically_normal().string());
  const auto runs = expand_sweep(s);
  ASSERT_EQ(runs.size(), 6u);
  std::set<std::string> combos;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].id, static_cast<int>(k + 1));
    combos.insert(value_of(runs[k], "vehicles") + "/" + value_of(runs[k], "seed"));
    EXPECT_EQ(override_of(runs[k], "vehicles.count"), value_of(runs[k], "vehicles"));
    EXPECT_EQ(override_of(runs[k], "planner.name"), "astar");
  }
  EXPECT_EQ(combos.size(), 6u);
  EXPECT_EQ(value_of(runs[0], "seed"), "1");
  EXPECT_EQ(value_of(runs[1], "seed"), "2");
  EXPECT_EQ(value_of(runs[1], "vehicles"), "2");
  EXPECT_EQ(value_of(runs[2], "vehicles"), "4");
  EXPECT_EQ(value_of(runs[5], "vehicles"), "6");
}

TEST(SweepSpec, FixedSettingsComeBeforeSweptOnesAndNestedMapsFlatten) {
  const SweepSpec s = parse_sweep(
      "base: /abs/base.yaml\nset: {duration: 7, planner: {congestion: {tau: 3}}}\nsweep:\n  duration: [9]\n", "s.yaml");
  EXPECT_EQ(s.base, "/abs/base.yaml");
  const auto runs = expand_sweep(s);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(override_of(runs[0], "planner.congestion.tau"), "3");
  EXPECT_EQ(override_of(runs[0], "duration"), "9");  // the swept value overrides the fixed one
}

TEST(SweepSpec, ByFileAppliesPerValueOverridesBeforeTheSweptOnes) {
  const auto dir = test::temp_dir("sweep_by");
  test::write(dir / "tuned.yaml", "20: {planner: {aha: {delta_h: 3}}, duration: 50}\n40: {planner: {aha: {delta_h: 7}}}\n");
  const SweepSpec s = parse_sweep("base: tiny.yaml\nby: {vehicles: tuned.yaml}\nsweep:\n  vehicles: [20, 40]\n"
                                  "  duration: [9]\n", (dir / "s.yaml").string());
  const auto runs = expand_sweep(s);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(override_of(runs[0], "planner.aha.delta_h"), "3");
  EXPECT_EQ(override_of(runs[1], "planner.aha.delta_h"), "7");
  EXPECT_EQ(override_of(runs[0], "duration"), "9");  // the swept value wins over the by-file
  // A value without an entry, and a by-key that is not swept, are errors at the sweep file.
  const SweepSpec missing = parse_sweep("base: tiny.yaml\nsweep:\n  vehicles: [20, 60]\nby: {vehicles: tuned.yaml}\n",
                                        (dir / "m.yaml").string());
  try {
    expand_sweep(missing);
    ADD_FAILURE() << "no error for vehicles = 60";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no entry for vehicles = 60"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("m.yaml:4:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_sweep("base: tiny.yaml\nsweep:\n  seed: [1]\nby: {vehicles: tuned.yaml}\n", (dir / "n.yaml").string()),
               InputError);
  std::filesystem::remove_all(dir);
}

TEST(SweepSpec, ErrorsPointAtTheSweepFile) {
  try {
    parse_sweep("base: a.yaml\nsweep:\n  seed: [1]\nplots: {}\n", "s.yaml");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.col(), 1);
  }
  EXPECT_THROW(parse_sweep("sweep: {seed: [1]}\n", "s.yaml"), InputError);                         // no base
  EXPECT_THROW(parse_sweep("base: a.yaml\n", "s.yaml"), InputError);                                // no sweep
  EXPECT_THROW(parse_sweep("base: a.yaml\nsweep: {seed: []}\n", "s.yaml"), InputError);            // no values
  EXPECT_THROW(parse_sweep("base: a.yaml\nsweep: {seed: {from: 1, to: 3, step: 0}}\n", "s.yaml"), InputError);
  EXPECT_THROW(parse_sweep("base: a.yaml\nsweep: {vehicles: [1], vehicles.count: [2]}\n", "s.yaml"), InputError);
}

TEST(SweepSpec, KeyAndNumberChecksAreTheScenarioReaders) {
  // The sweep loader reads with the scenario's YamlReader: duplicate keys, unknown keys in a range or in 'plot'
  // and non-finite range bounds fail at their place with the reader's wording.
  const auto expect_at = [](const std::string& yaml, int line, int col, const std::string& words) {
    try {
      parse_sweep(yaml, "s.yaml");
      ADD_FAILURE() << "accepted:\n" << yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.yaml") << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.col(), col) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_at("base: a.yaml\nsweep: {seed: [1]}\nbase: b.yaml\n", 3, 1, "duplicate key 'base' in the sweep file");
  expect_at("base: a.yaml\nsweep:\n  seed: {from: 1, to: 3, stp: 1}\n", 3, 26,
            "unknown key 'stp' in range of 'seed' (known: from, step, to)");
  expect_at("base: a.yaml\nsweep:\n  seed: {from: 1, to: .inf}\n", 3, 23, "'seed.to' must be a finite number");
  expect_at("base: a.yaml\nsweep: {seed: [1]}\nplot: {x: vehicles, z: 1}\n", 3, 21,
            "unknown key 'z' in 'plot' (known: series, x, y)");
}

TEST(SweepSpec, ValidationReportsTheBadRunAtTheSweepFile) {
  SweepSpec s = parse_sweep("base: tiny.yaml\nsweep:\n  vehicles: [4, 1000]\n", kData + "bad.yaml");
  try {
    validate_sweep(s, expand_sweep(s));
    FAIL() << "1000 vehicles on 64 cells accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData + "bad.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("run 2"), std::string::npos) << e.what();
  }
  s = parse_sweep("base: tiny.yaml\nsweep:\n  vehicles: [4, 8]\n", kData + "ok.yaml");
  EXPECT_NO_THROW(validate_sweep(s, expand_sweep(s)));
}

TEST(SweepSpec, ShellQuotingSurvivesTheShell) {
  const auto dir = test::temp_dir("sweep_quote");
  for (const std::string text : {"plain", "with space", "it's", "a=\"b\" $HOME `x`", "semi;colon&"}) {
    const std::string out = (dir / "o.txt").string();
    const std::string cmd = "printf '%s' " + shell_quote(text) + " > " + shell_quote(out);
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(test::slurp(out), text);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace hw
