#include "planning/myopic_planner.hpp"

#include "planning/plan_builder.hpp"

namespace hw {
namespace {

struct OccupiedCells {
  const Hub& hub;
  int self;
  double delta;
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery& q) const {
    if (!is_move(q.d)) return 0.0;
    const int o = hub.occupant(q.to);
    return (o >= 0 && o != self ? delta : 0.0) + congestion_cost(hub, q.to, q.d);
  }
};

}  // namespace

PlanResult MyopicPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  engine_.search(hub.grid(), req.limits, spec, OccupiedCells{hub, req.vehicle, delta_ * req.cost_scale}, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
