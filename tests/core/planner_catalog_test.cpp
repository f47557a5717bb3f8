// The planner catalog (src/core/planner_catalog.*): lookup by name; the loader takes its planners from it.
#include "src/core/planner_catalog.hpp"

#include <gtest/gtest.h>

#include "src/core/scenario.hpp"

namespace hw {

TEST(PlannerCatalog, FindsByName) {
  PlannerCatalog c;
  c.planners.push_back({"foo", {}});
  c.planners.push_back({"bar", {{"k", 1.0, 0.0, 2.0, "a parameter"}}});
  ASSERT_NE(c.find("bar"), nullptr);
  EXPECT_EQ(c.find("bar")->params.size(), 1u);
  EXPECT_EQ(c.find("foo")->name, "foo");
  EXPECT_EQ(c.find("baz"), nullptr);
  EXPECT_EQ(PlannerCatalog{}.find("astar"), nullptr);
}

TEST(PlannerCatalog, PerPlannerBlocksAreThoseOfTheCatalogHandedIn) {
  // The core names no planner: a sub-map of `planner:` is a per-planner block only when the catalog knows it.
  const std::string yaml = "grid: {size: 4}\nvehicles: {count: 1}\nplanner: {name: foo, foo: {x: 1}, aha: {y: 2}}\n";
  PlannerCatalog c;
  c.planners.push_back({"foo", {}});
  const Scenario sc = parse_scenario(yaml, "c.yaml", c);
  EXPECT_EQ(sc.planner.name, "foo");
  ASSERT_EQ(sc.planner.blocks.count("foo"), 1u);
  EXPECT_EQ(sc.planner.blocks.at("foo").values.at("x").value, 1.0);
  EXPECT_EQ(sc.planner.blocks.count("aha"), 0u);
  EXPECT_EQ(sc.planner.common.values.count("aha.y"), 1u);  // not a planner here: common parameters
}

}  // namespace hw
