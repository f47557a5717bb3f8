// Inputs that once crashed the fuzzer (tests/fuzz/regressions/) and the seed corpus: loading them must end in
// a scenario or a located InputError, never in a crash or another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/input_error.hpp"
#include "src/core/scenario.hpp"

namespace hw {

TEST(FuzzRegressions, EveryStoredInputIsHandled) {
  namespace fs = std::filesystem;
  int count = 0;
  for (const char* sub : {"regressions", "corpus"}) {
    const fs::path dir = fs::path(HIGHWAYS_SOURCE_DIR) / "tests" / "fuzz" / sub;
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      ++count;
      try {
        parse_scenario(s.str(), e.path().filename().string());
      } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos);
      } catch (const std::exception& ex) {
        ADD_FAILURE() << e.path() << ": unexpected exception " << ex.what();
      }
    }
  }
  EXPECT_GT(count, 0);
}

}  // namespace hw
