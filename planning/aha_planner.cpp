#include "planning/aha_planner.hpp"

#include <cmath>

#include "planning/encounter.hpp"
#include "planning/plan_builder.hpp"

namespace hw {

namespace {

/// Price of one encounter (s) of a vehicle taking d (entered with d_in) with another taking `theirs`.
inline double encounter_price(const AhaParams& p, Decision d, Decision d_in, Decision theirs) {
  // A reversal (or a turn after a move) meets the other with both its incoming and outgoing direction.
  Encounter e = classify_encounter(d, theirs);
  if (is_move(d_in) && d_in != d) {
    const Encounter e_in = classify_encounter(d_in, theirs);
    if (e_in == Encounter::HeadToHead || (e_in == Encounter::HeadToSide && e == Encounter::HeadToBack)) e = e_in;
  }
  return e == Encounter::HeadToHead   ? p.delta_h
         : e == Encounter::HeadToSide ? p.delta_s
         : e == Encounter::Block      ? p.delta_block
                                      : p.delta_0;
}

struct Encounters {
  const Hub& hub;
  const AhaParams& p;
  int self;
  double now;
  double scale;
  AhaPlanner::Scratch* scratch;  // the stays of the state being expanded that end late enough to matter
  bool admit(int, int, Decision) const { return true; }
  // Every step of an expanded state is priced against the same cell from the same time on: keep the other
  // vehicles' stays there that do not end before that time (less the tolerance), in index order.
  void expand(int cell, double t) const {
    scratch->cell = cell;
    scratch->t_from = t;
    scratch->near.clear();
    if (scale <= 0.0 || t > p.horizon) return;
    const double lo = (now + t) - p.time_tol;
    const double hub_now = hub.now();
    for (const StayInterval& s : hub.index().stays(cell)) {
      if (s.vehicle == self) continue;
      double a_in = s.t_in, a_out = s.t_out;
      if (std::isinf(a_out)) {  // final rest: it plans its next mission soon after arriving
        a_in = std::max(a_in, hub_now);
        a_out = a_in + p.final_hold;
      }
      if (a_out < lo) continue;
      scratch->near.push_back({a_in, s.vehicle, s.d});
    }
  }
  // The layer (from, t_from, d): this vehicle stays in `from` until t_next, as a published trajectory would.
  double penalty(const StepQuery& q) const {
    double c = congestion_cost(hub, q.to, q.d);
    if (scale > 0.0 && q.t_from <= p.horizon) {
      if (q.from != scratch->cell || q.t_from != scratch->t_from) {
        c += scale * aha_encounter_cost(hub, p, self, q.from, q.d, q.d_in, now + q.t_from, now + q.t_next);
      } else {
        // Same sum as aha_encounter_cost over the kept stays (the others fail its `a_out < lo` test).
        const double hi = (now + q.t_next) + p.time_tol;
        int last = -1;
        double worst = 0.0;
        double sum = 0.0;
        for (const AhaPlanner::NearStay& s : scratch->near) {
          if (s.a_in > hi) continue;
          const double e = encounter_price(p, q.d, q.d_in, s.d);
          if (s.vehicle != last) {
            sum += worst;
            worst = 0.0;
            last = s.vehicle;
          }
          worst = std::max(worst, e);
        }
        c += scale * (sum + worst);
      }
    }
    return c;
  }
  // Resting in the goal after arriving (until the next mission's plan, assumed final_hold).
  double final_stay(int cell, Decision d_in, double t) const {
    if (scale <= 0.0 || t > p.horizon) return 0.0;
    return scale * aha_encounter_cost(hub, p, self, cell, Decision::Wait, d_in, now + t, now + t + p.final_hold);
  }
};

}  // namespace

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
    const double c = encounter_price(p, d, d_in, s.d);
    if (s.vehicle != last) {
      sum += worst;
      worst = 0.0;
      last = s.vehicle;
    }
    worst = std::max(worst, c);
  }
  return sum + worst;
}

PlanResult AhaPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  spec.timed = true;
  spec.wait_step = p_.wait_step;
  spec.horizon = p_.horizon;
  spec.max_expansions = p_.max_expansions;
  engine_.search(hub.grid(), req.limits, spec, Encounters{hub, p_, req.vehicle, req.now, req.cost_scale, &scratch_}, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
