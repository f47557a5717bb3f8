#include "planning/rba_planner.hpp"

#include "planning/fha_lanes.hpp"
#include "planning/plan_builder.hpp"

namespace hw {
namespace {

struct ReservedCells {
  const Hub& hub;
  int self;
  Cell start;
  double delta;
  double horizon;
  const FhaLanes* lanes;  // null: two-way everywhere (RBA)
  bool admit(int from, int, Decision d) const { return !lanes || lanes->allows(from, d); }
  double penalty(const StepQuery& q) const {
    if (!is_move(q.d)) return 0.0;
    double p = congestion_cost(hub, q.to, q.d);
    const int o = hub.owner(q.to);
    if (o >= 0 && o != self && hub.grid().manhattan(start, hub.grid().cell(q.to)) <= horizon) p += delta;
    return p;
  }
};

}  // namespace

PlanResult RbaPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  const ReservedCells policy{hub, req.vehicle, req.start.cell, delta_ * req.cost_scale, horizon_,
                             rule_ ? &lanes_.get(hub.grid(), *rule_) : nullptr};
  engine_.search(hub.grid(), req.limits, spec, policy, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
