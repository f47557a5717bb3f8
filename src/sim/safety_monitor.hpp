#pragma once
/// \file Independent check of the reservation invariants every physics step:
/// I1 reserved sets disjoint, I2 footprint inside own reserved cells, I3 can stop inside them.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "src/core/hub.hpp"
#include "src/core/limits.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

/// Violation counts (vehicle-steps, except overlaps: cell-steps).
struct SafetyCounts {
  long reservation_overlaps = 0;  ///< I1: cells held by two vehicles at once, summed over steps
  long footprint_outside = 0;     ///< I2: vehicle-steps with part of the footprint outside own cells
  long cannot_stop = 0;           ///< I3: vehicle-steps whose full-braking stop pose leaves own cells
  long vehicle_contacts = 0;      ///< contacts between rigid bodies (Box2D backend)
  long obstacle_contacts = 0;     ///< contacts of vehicles with static obstacle bodies (Box2D backend, bounded maps)
  /// Sum of all invariant violations and contacts.
  long total() const {
    return reservation_overlaps + footprint_outside + cannot_stop + vehicle_contacts + obstacle_contacts;
  }
};

/// Checks I1-I3 from the hub's reservation lists and the vehicles' poses (not from the hub's owner map).
class SafetyMonitor {
 public:
  /// A monitor for `vehicles` vehicles on `grid`.
  SafetyMonitor(const Grid& grid, const Footprint& fp, const Limits& lim, int vehicles);
  /// Checks the invariants now; adds to `counts`; returns a description of the first violation ("" if none).
  std::string check(const Hub& hub, const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// Test seam: the same check against reservation lists given directly (one list of dense cells per vehicle),
  /// so that a test can hand it states the hub's design prevents (two vehicles holding one cell, I1).
  /// `version` must change whenever any list changes, as the hub's version() does.
  std::string check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                          const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// True when vehicle v broke I2 or I3 at the last check (for drawing it; false before the first check).
  bool violating(int v) const { return v < static_cast<int>(last_ok_.size()) && last_ok_[v] != 3; }
  /// Distances of at least this are reported as this, cells.
  static constexpr double kMarginCap = 1.0;
  /// Smallest safety margin over every vehicle and check so far, cells (kMarginCap before any): the distance from
  /// the footprint, and from its full-braking stop pose, to the boundary of the vehicle's reserved cells, in the
  /// geometry of I2/I3 (the footprint's axis-aligned bounds against the union of reserved cells). Negative
  /// (minus the depth into the deepest unreserved cell) exactly when I2 or I3 is violated. Cheap: a box whose
  /// cells stay the same when grown by the smallest margin so far cannot lower it and is not measured.
  double min_margin() const { return min_margin_; }
  /// Turns the margin measurement on (off by default: it costs about 15 % of an ideal 50x50 run's instructions).
  void set_margin(bool on) { margin_on_ = on; }
  /// True when the margin is measured.
  bool margin_on() const { return margin_on_; }

 private:
  template <class Reserved>
  double margin(const Reserved& reserved, int v, double x, double y, double theta, bool inside) const;
  template <class Reserved>
  std::string check_impl(const Reserved& reserved, std::uint64_t version, const std::vector<VehicleState>& states,
                         double time, SafetyCounts& counts);

  const Grid* grid_;
  Footprint fp_;
  Limits lim_;
  std::vector<int> seen_;        // per cell: the vehicle whose list names it (as of the last rebuild)
  std::vector<long> seen_step_;  // per cell: rebuild in which seen_ was written
  long step_ = 0;                // rebuilds of the map (reservations change only when the hub's version does)
  std::uint64_t hub_version_ = ~0ull;
  long overlaps_ = 0;            // I1 conflicts found at the last rebuild
  std::string overlap_text_;     // description of the first of them
  std::vector<VehicleState> last_;     // poses at the last check
  std::vector<std::uint8_t> last_ok_;  // I2 and I3 held at the last check (bit 0: I2, bit 1: I3)
  std::vector<int> cells_;
  double min_margin_ = kMarginCap;  // see min_margin()
  bool margin_on_ = false;          // see set_margin()
};

}  // namespace hw
