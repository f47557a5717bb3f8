#pragma once
/// \file One fuzz input, decoded and loaded exactly as `scenario_fuzz` does; shared with the regression test
/// (tests/core/fuzz_regressions_test.cpp) so that a stored crash input replays the same code path.
#include <string>
#include <vector>

#include "planning/planner_factory.hpp"
#include "src/core/input_error.hpp"
#include "src/core/scenario.hpp"

namespace hw::fuzz {

/// Maximum length of the override header (bytes before the first "\n---\n"), as the fuzzer reads it.
inline constexpr std::size_t kMaxHeader = 512;

/// Loads one input: optional override lines "key=value" up to a line "---", then the YAML text of a scenario
/// (named `name` in error messages). Bad overrides are skipped; a hw::InputError from the loader is returned as
/// its message (empty when the scenario loaded); any other exception escapes, which is a bug.
inline std::string load_fuzz_input(std::string text, const std::string& name) {
  std::vector<Override> overrides;
  const auto sep = text.find("\n---\n");
  if (sep != std::string::npos && sep < kMaxHeader) {
    const std::string head = text.substr(0, sep);
    text = text.substr(sep + 5);
    std::size_t start = 0;
    while (start <= head.size()) {
      const auto nl = head.find('\n', start);
      const std::string line = head.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      if (!line.empty()) {
        try {
          overrides.push_back(parse_override(line));
        } catch (const InputError&) {
        }
      }
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
  try {
    const Scenario sc = parse_scenario(text, name, planner_catalog(), overrides);
    (void)sc.make_grid();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace hw::fuzz
