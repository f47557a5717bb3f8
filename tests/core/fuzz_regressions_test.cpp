// Inputs that once crashed the fuzzer (tests/fuzz/regressions/) and the seed corpus (tests/fuzz/corpus/): each
// is loaded exactly as scenario_fuzz loads it and must end in a scenario or a located InputError naming the
// file, never in a crash or another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/fuzz/fuzz_input.hpp"

namespace hw {
namespace {

namespace fs = std::filesystem;

/// Loads every file of `dir` (except README.md) and returns how many there were.
int load_every_file(const fs::path& dir) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    ++count;
    const std::string name = e.path().filename().string();
    try {
      const std::string error = fuzz::load_fuzz_input(s.str(), name);
      if (!error.empty()) {
        EXPECT_NE(error.find(name), std::string::npos) << e.path() << ": " << error;
      }
    } catch (const std::exception& ex) {
      ADD_FAILURE() << e.path() << ": unexpected exception " << ex.what();
    }
  }
  return count;
}

const fs::path kFuzzDir = fs::path(HIGHWAYS_SOURCE_DIR) / "tests" / "fuzz";

}  // namespace

TEST(FuzzRegressions, EveryStoredCrashInputIsHandled) {
  const fs::path dir = kFuzzDir / "regressions";
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  ASSERT_TRUE(fs::exists(dir / "README.md")) << "the README saying what goes into " << dir << " is missing";
  load_every_file(dir);  // may hold no input yet: every crash found so far has its own file here
}

TEST(FuzzRegressions, EverySeedCorpusInputIsHandled) {
  const fs::path dir = kFuzzDir / "corpus";
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  EXPECT_GT(load_every_file(dir), 0) << "empty seed corpus " << dir;
}

}  // namespace hw
