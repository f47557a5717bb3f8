#include "planning/plan_builder.hpp"

namespace hw {

PlanResult to_plan_result(const Grid& grid, const PlanRequest& req, const SearchResult& sr) {
  PlanResult r;
  r.expanded = sr.expanded;
  if (!sr.found) return r;
  r.found = true;
  r.trajectory = make_trajectory(grid, req.start, req.now, sr.decisions, sr.waits, req.limits);
  return r;
}

}  // namespace hw
