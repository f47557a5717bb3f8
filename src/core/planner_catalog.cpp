#include "src/core/planner_catalog.hpp"

namespace hw {

const PlannerInfo* PlannerCatalog::find(const std::string& name) const {
  for (const PlannerInfo& p : planners)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace hw
