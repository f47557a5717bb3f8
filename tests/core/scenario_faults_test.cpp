// The faults section (src/core/scenario_faults.*): parse_faults called directly.
#include "src/core/scenario_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/input_error.hpp"

namespace hw {

TEST(ScenarioFaults, ReadsEveryFault) {
  const YAML::Node root = load_yaml(
      "faults: {failures: [{vehicle: 1, at: 2, duration: .inf}], random_failures: {rate: 0.5, duration: 3},\n"
      "         inactive_every: {missions: 4, duration: 5}, hub_delay_rounds: 2, lost_grant: 0.25, lost_release: 0.5}\n",
      "f.yaml");
  Scenario sc;
  sc.vehicle_count = 2;
  parse_faults(YamlReader("f.yaml", {}), root, sc);
  ASSERT_EQ(sc.faults.failures.size(), 1u);
  EXPECT_EQ(sc.faults.failures[0].vehicle, 1);
  EXPECT_EQ(sc.faults.failures[0].at, 2.0);
  EXPECT_TRUE(std::isinf(sc.faults.failures[0].duration));
  EXPECT_EQ(sc.faults.random_rate, 0.5);
  EXPECT_EQ(sc.faults.random_duration, 3.0);
  EXPECT_EQ(sc.faults.every_missions, 4);
  EXPECT_EQ(sc.faults.every_duration, 5.0);
  EXPECT_EQ(sc.faults.hub_delay_rounds, 2);
  EXPECT_EQ(sc.faults.lost_grant, 0.25);
  EXPECT_EQ(sc.faults.lost_release, 0.5);
}

TEST(ScenarioFaults, AFailureNamesAVehicleOfTheFleet) {
  const YAML::Node root = load_yaml("faults:\n  failures: [{vehicle: 2, at: 0, duration: 1}]\n", "f.yaml");
  Scenario sc;
  sc.vehicle_count = 2;
  try {
    parse_faults(YamlReader("f.yaml", {}), root, sc);
    FAIL() << "vehicle 2 of 2 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_EQ(e.col(), 24) << e.what();
    EXPECT_NE(std::string(e.what()).find("is outside [0, 1]"), std::string::npos) << e.what();
  }
}

}  // namespace hw
