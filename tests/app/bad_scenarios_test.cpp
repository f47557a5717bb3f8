// The corpus of bad scenarios under tests/bad_scenarios/: each must give exit code 2, one line naming the file
// and the place, and write nothing. expected.tsv lists, per file, where the error must point and words it must say.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/app/cli_util.hpp"

namespace hw {

namespace fs = std::filesystem;

TEST(BadScenarios, EveryCaseIsAOneLineExitTwoWithNoOutput) {
  const fs::path dir = fs::path(HIGHWAYS_SOURCE_DIR) / "tests" / "bad_scenarios";
  std::map<std::string, std::pair<std::string, std::string>> expected;
  std::ifstream in(dir / "expected.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string file, where, words;
    std::getline(ss, file, '\t');
    std::getline(ss, where, '\t');
    std::getline(ss, words, '\t');
    expected[file] = {where, words};
  }
  ASSERT_GE(expected.size(), 25u);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "expected.tsv") continue;
    ++files;
    ASSERT_TRUE(expected.count(name)) << name << " has no line in expected.tsv";
  }
  EXPECT_EQ(files, expected.size()) << "expected.tsv names files that are missing";
  for (const auto& [name, exp] : expected) {
    SCOPED_TRACE(name);
    const auto out = test::temp_dir("bad_corpus");
    const fs::path file = dir / name;
    const auto r = test::highways("run " + file.string() + " --quiet --json " + (out / "run.json").string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(file.string() + exp.first), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(exp.second), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << "output written for a bad scenario";
    EXPECT_EQ(r.out, "");
    fs::remove_all(out);
  }
}

}  // namespace hw
