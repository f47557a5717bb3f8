#pragma once
/// \file The Adaptive Highways Algorithm (paper Eq. 6): a time-augmented A* that prices predicted encounters
/// with the other vehicles' published trajectories by type, using the hub's per-cell space-time index.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "planning/fha_lanes.hpp"
#include "planning/passage_rule.hpp"
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// Parameters of AHA.
struct AhaParams {
  double delta_h = 8.0;        ///< cost of a predicted head-to-head encounter, s
  double delta_s = 4.0;        ///< cost of a predicted head-to-side encounter (perpendicular crossing), s
  double delta_block = 4.0;    ///< cost of a predicted encounter where either vehicle stands, waits or turns, s
  double delta_0 = 0.0;        ///< cost of a predicted head-to-back encounter (following), s
  double time_tol = 0.5;       ///< two stays in one cell conflict when they overlap after widening by this, s
  double wait_step = 1.0;      ///< length of one Wait decision (and of the search's time buckets), s
  double horizon = 20.0;       ///< encounters are priced and waits planned only this far ahead, s
  double final_hold = 2.0;     ///< a vehicle at the end of its trajectory is assumed to stay this long, s
  long max_expansions = 20000; ///< search bound; beyond it the vehicle waits and retries
  double lane_cost = 0.0;      ///< lane prior: extra cost of a move against the one-way lane FHA would use there, s (0: off)
  double lane_cost_rows = -1.0; ///< lane prior on moves along a row (E/W): their extra cost against the lane, s
                                ///< (< 0: lane_cost, as for N/S moves; 0: rows two-way, only the columns' lanes priced)
  double passage_rule = 0.0;    ///< admission rule of one-cell passages: a step into a passage run that another
                                ///< vehicle's trajectory uses against it within this long costs kPassageBlocked, s
                                ///< (0: off; planning/passage_rule.hpp)
};

/// "aha": time-augmented A* with encounter costs delta_h / delta_s / delta_block / delta_0.
class AhaPlanner final : public Planner {
 public:
  /// An AHA planner with the given parameters; with lane_cost > 0 (or lane_cost_rows > 0), `lane_rule` names the
  /// lanes priced (built from the hub's grid at the first plan).
  explicit AhaPlanner(const AhaParams& p, std::optional<LaneRule> lane_rule = std::nullopt);
  /// "aha".
  std::string_view name() const override { return "aha"; }
  /// Fastest path with encounter costs, waits allowed within the horizon.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;

  /// Another vehicle's stay in a cell as AHA prices it (absolute times; a final rest held for final_hold).
  struct NearStay {
    double a_in;   ///< start of the stay, s
    double a_out;  ///< end of the stay, s
    int vehicle;   ///< owner
    Decision d;    ///< its decision in the cell
  };
  /// Per-plan cache of the stays that can matter to this plan, per cell (filled when a cell is first priced).
  struct Scratch {
    std::uint32_t gen = 0;              ///< plan() call counter; a cell's span is valid when cell_gen == gen
    std::vector<std::uint32_t> cell_gen;  ///< per cell: gen of its span
    std::vector<std::uint32_t> first;     ///< per cell: first entry in `stays`
    std::vector<std::uint32_t> count;     ///< per cell: number of entries
    std::vector<NearStay> stays;          ///< the spans, back to back
    double lo_min = 0.0;                  ///< earliest start of a query window of this plan, s
    double hi_max = 0.0;                  ///< latest end of a query window of this plan, s
  };

 private:
  AhaParams p_;
  // Encounter price (s) by (own decision, own incoming decision, theirs): prices_[(d * 6 + d_in) * 6 + theirs].
  std::array<double, kNumDecisions * kNumDecisions * kNumDecisions> prices_{};
  std::optional<LaneRule> lane_rule_;  // lanes priced by lane_cost, none when it is 0
  LaneCache lanes_;
  PassageCache passages_;  // one-cell passages of the hub's grid (passage_rule > 0)
  SearchEngine engine_;
  SearchResult result_;
  Scratch scratch_;
};

/// Encounter cost (s) of vehicle `self` staying in `cell` from t_from to t_to (absolute times, s) with decision d,
/// having entered with d_in, against the other vehicles' stays indexed in that cell: delta_h, delta_s, delta_block or delta_0
/// per other vehicle whose stay overlaps after widening by time_tol (each vehicle counted once, its worst type).
double aha_encounter_cost(const Hub& hub, const AhaParams& p, int self, int cell, Decision d, Decision d_in,
                          double t_from, double t_to);

}  // namespace hw
