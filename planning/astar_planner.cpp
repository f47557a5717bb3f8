#include "planning/astar_planner.hpp"

#include "planning/plan_builder.hpp"

namespace hw {
namespace {

struct CongestionOnly {
  const Hub& hub;
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery& q) const { return congestion_cost(hub, q.to, q.d); }
};

}  // namespace

PlanResult AStarPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  engine_.search(hub.grid(), req.limits, spec, CongestionOnly{hub}, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
