#include "planning/aha_planner.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "planning/encounter.hpp"
#include "planning/plan_builder.hpp"
#include "planning/yield_constraint.hpp"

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

/// The interval [a_in, a_out] (s) during which AHA counts stay `s` as occupying its cell: as published, except a
/// final rest (t_out = +inf), which the vehicle leaves for its next mission about `final_hold` after it last
/// planned, not before `now` (the hub's time) unless it fell silent earlier.
inline void stay_window(const Hub& hub, const AhaParams& p, const StayInterval& s, double now, double& a_in,
                        double& a_out) {
  a_in = s.t_in;
  a_out = s.t_out;
  if (std::isinf(a_out)) {
    a_in = std::max(a_in, std::min(now, hub.silent_since(s.vehicle)));
    a_out = a_in + p.final_hold;
  }
}

/// Sum over the other vehicles of their worst encounter price, as in aha_encounter_cost, over the stays [b, e);
/// `row` holds the prices for this (d, d_in) by the other's decision (the same values encounter_price gives).
template <class It>
double encounter_sum(const double* row, It b, It e, double lo, double hi) {
  int last = -1;  // stays of one vehicle in a cell are consecutive: count each vehicle once (its worst)
  double worst = 0.0;
  double sum = 0.0;
  // Without branches on the data (most stays miss the window, unpredictably), in exact arithmetic on values >= +0.0
  // and finite: x * 1.0 == x, x * 0.0 == +0.0, s + 0.0 == s, and max(w, +0.0) == w. A stay that misses the window
  // leaves sum, worst and last as they are.
  for (; b != e; ++b) {
    // 0/1 as unsigned, not bool: `&` on bools is a -Wbitwise-instead-of-logical error under clang (the fuzz build).
    const unsigned hit = static_cast<unsigned>(!(b->a_out < lo)) & static_cast<unsigned>(!(b->a_in > hi));
    const unsigned next = hit & static_cast<unsigned>(b->vehicle != last);  // first stay of another vehicle
    const double n = static_cast<double>(next);
    sum += worst * n;
    worst = std::max(worst * (1.0 - n), row[static_cast<int>(b->d)] * static_cast<double>(hit));
    last = next ? b->vehicle : last;
  }
  return sum + worst;
}

struct Encounters {
  const Hub& hub;
  const AhaParams& p;
  const double* prices;  // AhaPlanner::prices_
  int self;
  double now;
  double scale;
  AhaPlanner::Scratch* scratch;  // this plan's relevant stays per cell, filled on first use
  std::span<const int> yield_to = {};  // stall priority: vehicles whose stays are hard constraints
  const Limits* lim = nullptr;          // for the yield test (set when yield_to is not empty)
  YieldTest yield = {};
  const FhaLanes* lanes = nullptr;  // lane prior (lane_cost), null when off or for a priority plan
  const PassageMap* passages = nullptr;  // passage rule (passage_rule), null when off or for a priority plan
  // A hard constraint (stall priority): a step meeting a vehicle yielded to.
  double yield_cost(const StepQuery& q) const {
    return !yield_to.empty() && yield_conflict(hub, yield_to, *lim, yield, self, now, q) ? kYieldBlocked : 0.0;
  }
  bool admit(int, int, Decision) const { return true; }
  // The other vehicles' stays in `cell` (index order) that can overlap some query of this plan: every query
  // window lies in [lo_min, hi_max], so the stays left out fail aha_encounter_cost's overlap test anyway.
  std::span<const AhaPlanner::NearStay> near(int cell) const {
    const AhaPlanner::Scratch& sc = *scratch;
    if (sc.cell_gen[cell] != sc.gen) fill(cell);
    return {sc.stays.data() + sc.first[cell], sc.count[cell]};
  }
  // Lists the stays of `cell` that near() returns (once per cell and plan; out of line, so that near()'s check of
  // the cache inlines into the search).
  [[gnu::noinline]] void fill(int cell) const {
    AhaPlanner::Scratch& sc = *scratch;
    sc.cell_gen[cell] = sc.gen;
    sc.first[cell] = static_cast<std::uint32_t>(sc.stays.size());
    const double hub_now = hub.now();
    for (const StayInterval& s : hub.index().stays(cell)) {
      if (s.vehicle == self) continue;
      double a_in, a_out;
      stay_window(hub, p, s, hub_now, a_in, a_out);
      if (a_out < sc.lo_min || a_in > sc.hi_max) continue;
      sc.stays.push_back({a_in, a_out, s.vehicle, s.d});
    }
    sc.count[cell] = static_cast<std::uint32_t>(sc.stays.size()) - sc.first[cell];
  }
  const double* row(Decision d, Decision d_in) const {
    return prices + (static_cast<int>(d) * kNumDecisions + static_cast<int>(d_in)) * kNumDecisions;
  }
  // The layer (from, t_from, d): this vehicle stays in `from` until t_next, as a published trajectory would.
  double penalty(const StepQuery& q) const {
    double c = congestion_cost(hub, q.to, q.d);
    // A move against the lane (Rot and Wait never are); along a row priced by lane_cost_rows (resolved, >= 0).
    if (lanes && !lanes->allows(q.from, q.d)) c += is_horizontal(move_dir(q.d)) ? p.lane_cost_rows : p.lane_cost;
    if (passages && passage_conflict(hub, *passages, *lim, p.passage_rule, p.horizon, self, now, q)) c += kPassageBlocked;
    if (scale > 0.0 && q.t_from <= p.horizon) {
      const auto st = near(q.from);
      c += scale * encounter_sum(row(q.d, q.d_in), st.begin(), st.end(), (now + q.t_from) - p.time_tol,
                                 (now + q.t_next) + p.time_tol);
    }
    return c;
  }
  // Resting in the goal after arriving (until the next mission's plan, assumed final_hold).
  double final_stay(int cell, Decision d_in, double t) const {
    if (t > p.horizon) return 0.0;
    double c = 0.0;
    if (!yield_to.empty()) {
      StepQuery q;
      q.from = q.to = cell;
      q.t0 = q.t_from = t;
      q.t1 = q.t_next = t + p.final_hold;
      c = yield_cost(q);
    }
    if (scale <= 0.0) return c;
    const auto st = near(cell);
    return c + scale * encounter_sum(row(Decision::Wait, d_in), st.begin(), st.end(), (now + t) - p.time_tol,
                                     (now + t + p.final_hold) + p.time_tol);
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
    double a_in, a_out;
    stay_window(hub, p, s, now, a_in, a_out);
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

AhaPlanner::AhaPlanner(const AhaParams& p, std::optional<LaneRule> lane_rule) : p_(p) {
  if (p_.lane_cost_rows < 0.0) p_.lane_cost_rows = p_.lane_cost;  // rows priced like columns
  if (p_.lane_cost > 0.0 || p_.lane_cost_rows > 0.0) lane_rule_ = lane_rule;
  for (int d = 0; d < kNumDecisions; ++d) {
    for (int d_in = 0; d_in < kNumDecisions; ++d_in) {
      for (int theirs = 0; theirs < kNumDecisions; ++theirs) {
        prices_[(d * kNumDecisions + d_in) * kNumDecisions + theirs] = encounter_price(
            p_, static_cast<Decision>(d), static_cast<Decision>(d_in), static_cast<Decision>(theirs));
      }
    }
  }
}

PlanResult AhaPlanner::plan(const PlanRequest& req, const Hub& hub) {
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  spec.timed = true;
  spec.wait_step = p_.wait_step;
  spec.horizon = p_.horizon;
  spec.max_expansions = p_.max_expansions;
  // Query windows of this plan: from (now + t) - tol with t >= 0 up to (now + t_next) + tol with t <= horizon and
  // t_next - t at most the longest step (or final_hold for the final rest); one second of slack for rounding.
  const Limits& lim = req.limits;
  const double acc = accel_overhead(lim);
  const double longest = std::max({1.0 / lim.v_max + 2.0 * acc, acc + turn_time(lim), acc + p_.wait_step, p_.final_hold});
  scratch_.lo_min = req.now - p_.time_tol - 1.0;
  scratch_.hi_max = req.now + p_.horizon + longest + p_.time_tol + 1.0;
  const int cells = hub.grid().cells();
  if (static_cast<int>(scratch_.cell_gen.size()) != cells) {
    scratch_.cell_gen.assign(cells, 0);
    scratch_.first.assign(cells, 0);
    scratch_.count.assign(cells, 0);
    scratch_.gen = 0;
  }
  if (++scratch_.gen == 0) {  // wrapped: forget every cell
    std::fill(scratch_.cell_gen.begin(), scratch_.cell_gen.end(), 0);
    scratch_.gen = 1;
  }
  scratch_.stays.clear();
  // Stall priority: a vehicle with priority ignores the encounters with the others (they yield to it); the vehicles
  // it yields to are hard constraints within the horizon.
  const double scale = req.priority ? 0.0 : req.cost_scale;
  Encounters pol{hub, p_, prices_.data(), req.vehicle, req.now, scale, &scratch_, req.yield_to, &req.limits,
                 YieldTest{p_.horizon, p_.time_tol, p_.final_hold, hub.grid().index(req.start.cell)}};
  if (lane_rule_ && !req.priority) pol.lanes = &lanes_.get(hub.grid(), *lane_rule_);  // priority: shortest way
  if (p_.passage_rule > 0.0 && !req.priority) pol.passages = &passages_.get(hub.grid());
  engine_.search(hub.grid(), req.limits, spec, pol, result_);
  return to_plan_result(hub.grid(), req, result_);
}

}  // namespace hw
