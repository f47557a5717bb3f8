// libFuzzer target for the scenario loader and the command-line override parser.
// Input: optional override lines "key=value" up to a line "---", then the YAML text of a scenario.
// Any exception other than hw::InputError (a located, user-facing error) escapes and counts as a crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/input_error.hpp"
#include "src/core/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<hw::Override> overrides;
  const auto sep = text.find("\n---\n");
  if (sep != std::string::npos && sep < 512) {
    std::string head = text.substr(0, sep);
    text = text.substr(sep + 5);
    std::size_t start = 0;
    while (start <= head.size()) {
      const auto nl = head.find('\n', start);
      const std::string line = head.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      if (!line.empty()) {
        try {
          overrides.push_back(hw::parse_override(line));
        } catch (const hw::InputError&) {
        }
      }
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
  try {
    const hw::Scenario sc = hw::parse_scenario(text, "fuzz.yaml", overrides);
    (void)sc.make_grid();
  } catch (const hw::InputError&) {
  }
  return 0;
}
