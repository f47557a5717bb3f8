#include "planning/aha_planner.hpp"

#include <cmath>

#include "planning/encounter.hpp"
#include "planning/plan_builder.hpp"

namespace hw {

double aha_encounter_cost(const Hub& hub, const AhaParams& p, int self, int cell, Decision d, Decision d_in,
                          double t_from, double t_to) {
  const double lo = t_from - p.time_tol;
  const double hi = t_to + p.time_tol;
  const double now = hub.now();
  int last = -1;  // stays of one vehicle in a cell are consecutive: count each vehicle once (its worst)
  double worst = 0.0;
  double sum = 0.0;
  for (const StayInterval& s : hub.index().stays(cell)) {
    if (s.vehicle == self) continue;
    double a_in = s.t_in, a_out = s.t_out;
    if (std::isinf(a_out)) {  // final rest: it plans its next mission soon after arriving
      a_in = std::max(a_in, now);
      a_out = a_in + p.final_hold;
    }
    if (a_out < lo || a_in > hi) continue;
    // A reversal (or a turn after a move) meets the other with both its incoming and outgoing direction.
    Encounter e = classify_encounter(d, s.d);
    if (is_move(d_in) && d_in != d) {
      const Encounter e_in = classify_encounter(d_in, s.d);
      if (e_in == Encounter::HeadToHead || (e_in == Encounter::HeadToSide && e == Encounter::HeadToBack)) e = e_in;
    }
    const double c = e == Encounter::HeadToHead   ? p.delta_h
                     : e == Encounter::HeadToSide ? p.delta_s
                     : e == Encounter::Block      ? p.delta_block
                                                  : p.delta_0;
    if (s.vehicle != last) {
      sum += worst;
      worst = 0.0;
      last = s.vehicle;
    }
    worst = std::max(worst, c);
  }
  return sum + worst;
}

namespace {

struct Encounters {
  const Hub& hub;
  const AhaParams& p;
  int self;
  double now;
  double scale;
  bool admit(int, int, Decision) const { return true; }
  // The layer (from, t_from, d): this vehicle stays in `from` until t_next, as a published trajectory would.
  double penalty(const StepQuery& q) const {
    double c = congestion_cost(hub, q.to, q.d);
    if (scale > 0.0 && q.t_from <= p.horizon)
      c += scale * aha_encounter_cost(hub, p, self, q.from, q.d, q.d_in, now + q.t_from, now + q.t_next);
    return c;
  }
  // Resting in the goal after arriving (until the next mission's plan, assumed final_hold).
  double final_stay(int cell, Decision d_in, double t) const {
    if (scale <= 0.0 || t > p.horizon) return 0.0;
    return scale * aha_encounter_cost(hub, p, self, cell, Decision::Wait, d_in, now + t, now + t + p.final_hold);
  }
};

}  // namespace

PlanResult AhaPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  spec.timed = true;
  spec.wait_step = p_.wait_step;
  spec.horizon = p_.horizon;
  spec.max_expansions = p_.max_expansions;
  engine_.search(hub.grid(), req.limits, spec, Encounters{hub, p_, req.vehicle, req.now, req.cost_scale}, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
