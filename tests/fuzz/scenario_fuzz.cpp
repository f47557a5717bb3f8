// libFuzzer target for the scenario loader and the command-line override parser.
// Input: optional override lines "key=value" up to a line "---", then the YAML text of a scenario
// (decoded by tests/fuzz/fuzz_input.hpp, which the regression test shares).
// Any exception other than hw::InputError (a located, user-facing error) escapes and counts as a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)hw::fuzz::load_fuzz_input(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  return 0;
}
