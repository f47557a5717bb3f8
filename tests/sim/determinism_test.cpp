// Determinism in the style of Box2D's test: a fixed scenario's final state hashes to a recorded value.
// If a deliberate change of behaviour moves the hash, re-record kRecorded (the test prints the new value) and say
// so in the commit message.
#include <gtest/gtest.h>

#include <cstdio>

#include "src/sim/state_hash.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

constexpr const char* kScenario = R"(
grid: {size: 16}
dynamics: ideal
vehicles: {count: 48}
planner: {name: astar, replan_after: 2}
faults: {random_failures: {rate: 0.01, duration: 3}, lost_grant: 0.1}
seed: 2024
duration: 60
)";

std::uint64_t final_hash() {
  auto sim = test::sim_from_yaml(kScenario);
  sim->run_until(60.0);
  return state_hash(*sim);
}

}  // namespace

TEST(Determinism, SameRunSameHash) {
  const std::uint64_t a = final_hash();
  const std::uint64_t b = final_hash();
  EXPECT_EQ(a, b);
  auto other = test::sim_from_yaml(kScenario, {{"seed", "2025"}});
  other->run_until(60.0);
  EXPECT_NE(state_hash(*other), a);
}

TEST(Determinism, FinalStateHashesToTheRecordedValue) {
  // Re-recorded when state_hash grew to cover the whole WorldState and the backend's state (the run itself did not
  // change: the old subset of fields still hashes to the old value 0xac0de551324294c0).
  constexpr std::uint64_t kRecorded = 0x37f69f2640ee2a9dull;
  const std::uint64_t h = final_hash();
  std::printf("final state hash: 0x%016llxull\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, kRecorded) << "the final state changed. If the change of behaviour (or of what state_hash covers) is "
                             "deliberate, set kRecorded to the value printed above and say why in the commit message";
}

}  // namespace hw
