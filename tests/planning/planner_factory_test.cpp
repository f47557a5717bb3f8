// The planner registry (planning/planner_factory.*): the catalog handed to the scenario loader lists every
// planner the factory makes, with the parameters make_planner accepts.
#include "planning/planner_factory.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hw {

TEST(PlannerFactory, CatalogListsEveryPlannerWithItsParameters) {
  const PlannerCatalog& c = planner_catalog();
  ASSERT_EQ(c.planners.size(), planner_names().size());
  for (std::size_t k = 0; k < c.planners.size(); ++k) {
    const PlannerInfo& p = c.planners[k];
    EXPECT_EQ(p.name, planner_names()[k]);
    const std::vector<ParamSpec> specs = planner_specs(p.name);
    ASSERT_EQ(p.params.size(), specs.size()) << p.name;
    for (std::size_t s = 0; s < specs.size(); ++s) EXPECT_EQ(std::string(p.params[s].key), specs[s].key) << p.name;
  }
  ASSERT_NE(c.find("aha"), nullptr);
  bool has_delta_h = false;
  for (const ParamSpec& s : c.find("aha")->params) has_delta_h = has_delta_h || std::string(s.key) == "delta_h";
  EXPECT_TRUE(has_delta_h);
}

}  // namespace hw
