#pragma once
/// \file Independent check of the reservation invariants every physics step:
/// I1 reserved sets disjoint, I2 footprint inside own reserved cells, I3 can stop inside them.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "src/core/footprint.hpp"
#include "src/core/hub.hpp"
#include "src/core/limits.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

class WorkerPool;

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
///
/// Every vehicle is checked at every step, exactly. The fast path only avoids repeating work whose answer cannot
/// have changed: each vehicle keeps a *reserved run*, a rectangle of (unwrapped) cells that its list holds, made
/// by walking its cells once and extending along its axis of travel; while its list is unchanged, I2 and I3 hold
/// when the footprint's cell range (at the pose and at the stop pose) lies inside that rectangle: four integer
/// comparisons each, no cell listed. Only a vehicle whose range leaves its run (it crossed into a cell outside it)
/// or whose list changed walks its cells again (the exact path). A vehicle at rest on an unchanged pose with an
/// unchanged list and no violation last step keeps its answer.
class SafetyMonitor {
 public:
  /// A monitor for `vehicles` vehicles on `grid`.
  SafetyMonitor(const Grid& grid, const Footprint& fp, const Limits& lim, int vehicles);
  /// Checks the invariants now; adds to `counts`; returns a description of the first violation ("" if none).
  /// One monitor checks one hub (it keeps the hub's version and list versions between checks).
  std::string check(const Hub& hub, const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// check() in three parts, for a caller that checks vehicle ranges between other per-vehicle work of the step:
  /// begin_check (I1: the cell map from the hub's lists, for `vehicles` vehicles), check_vehicles over ranges that
  /// together cover every vehicle once, in vehicle order, then end_check (adds to `counts`, returns the first
  /// violation's description). Together exactly what check() does; the hub's lists must not change in between.
  void begin_check(const Hub& hub, int vehicles, double time);
  /// I2 and I3 of vehicles [begin, end) (see begin_check).
  void check_vehicles(const Hub& hub, const std::vector<VehicleState>& states, int begin, int end);
  /// The end of a check begun by begin_check: counts and describes the violations in vehicle order.
  std::string end_check(const Hub& hub, const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// Test seam: the same check against reservation lists given directly (one list of dense cells per vehicle),
  /// so that a test can hand it states the hub's design prevents (two vehicles holding one cell, I1).
  /// `version` must change whenever any list changes, as the hub's version() does.
  std::string check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                          const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// Test seam: the same with a version per list (`list_versions[v]` changes whenever lists[v] does, as the hub's
  /// list_version() does), which lets the monitor update its cell map from the changed lists only, as check() does.
  std::string check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                          const std::vector<std::uint64_t>& list_versions, const std::vector<VehicleState>& states,
                          double time, SafetyCounts& counts);
  /// Full rebuilds of the cell map so far (test seam: with per-vehicle list versions, only the first check, and the
  /// checks while an I1 conflict is there, rebuild it; the others update it from the changed lists).
  long map_rebuilds() const { return step_; }
  /// True when vehicle v broke I2 or I3 at the last check (for drawing it; false before the first check).
  bool violating(int v) const { return v < static_cast<int>(last_ok_.size()) && last_ok_[v] != 3; }
  /// Test seam: false makes every vehicle take the exact path (cell walk) at every step: no reserved runs, no
  /// at-rest memo. The answers are the same either way (tests/sim/safety_monitor_fast_path_test.cpp).
  void set_fast_path(bool on) { fast_ = on; }
  /// Distances of at least this are reported as this, cells.
  static constexpr double kMarginCap = 1.0;
  /// Smallest safety margin over every vehicle and check so far, cells (kMarginCap before any): the distance from
  /// the footprint, and from its full-braking stop pose, to the boundary of the vehicle's reserved cells, in the
  /// geometry of I2/I3 (the footprint's axis-aligned bounds against the union of reserved cells). Negative
  /// (minus the depth into the deepest unreserved cell) exactly when I2 or I3 is violated. Cheap: a box whose
  /// cells stay the same when grown by the smallest margin so far cannot lower it and is not measured.
  double min_margin() const { return min_margin_; }
  /// Turns the margin measurement on (off by default: it costs about 15 % of an ideal 50x50 run's instructions).
  /// While it is on, the per-vehicle checks run on one thread (the margin's shortcut reads the running minimum).
  void set_margin(bool on) { margin_on_ = on; }
  /// True when the margin is measured.
  bool margin_on() const { return margin_on_; }
  /// Splits the per-vehicle checks into contiguous vehicle ranges run on `pool` (nullptr: one thread). The
  /// results do not depend on the split: each vehicle's check reads only its own list, pose and memo. Fewer than
  /// `min_per_thread` vehicles per slice run on the calling thread alone.
  void set_pool(WorkerPool* pool, int min_per_thread = 256) {
    pool_ = pool;
    min_per_thread_ = min_per_thread;
  }
  /// Exact-path checks (cell walks of one footprint range) so far; the fast path's answers cost none.
  long cell_walks() const { return walks_; }

 private:
  /// Rectangle of unwrapped cells [i0, i1] x [j0, j1] that the vehicle's list holds (empty when i0 > i1), with its
  /// edges as coordinates and the footprint's half extents at the heading it was made for.
  struct Run {
    int i0 = 1, i1 = 0, j0 = 1, j1 = 0;
    double x0 = 1.0, x1 = 0.0, y0 = 1.0, y1 = 0.0;  ///< i0, i1 + 1, j0, j1 + 1, cells
    double theta = std::numeric_limits<double>::quiet_NaN();  ///< heading of hx, hy, rad (NaN: none)
    double hx = 0.0, hy = 0.0;                      ///< footprint_box's half extents at theta, cells
    /// True if every cell of `b` is in the run.
    bool contains(const CellBox& b) const { return b.i0 >= i0 && b.i1 <= i1 && b.j0 >= j0 && b.j1 <= j1; }
    /// contains(footprint_box(fp, x, y, theta)) for the run's own heading, without the floors: floor(e) >= i0 iff
    /// e >= i0, and floor(e) <= i1 iff e < i1 + 1, with e computed exactly as footprint_box computes it.
    bool contains_at(double x, double y) const {
      return x - hx + kFootprintSlack >= x0 && x + hx - kFootprintSlack < x1 && y - hy + kFootprintSlack >= y0 &&
             y + hy - kFootprintSlack < y1;
    }
  };

  template <class Reserved>
  double margin(const Reserved& reserved, int v, double x, double y, double theta, bool inside) const;
  /// `list_version(v)` changes whenever v's list does (Hub::list_version), or is nullptr: no per-vehicle versions.
  template <class Reserved, class ListVersion>
  void begin_impl(const Reserved& reserved, const ListVersion& list_version, std::uint64_t version, int n,
                  double time);
  template <class Reserved>
  std::string end_impl(const Reserved& reserved, const std::vector<VehicleState>& states, double time,
                       SafetyCounts& counts);
  template <class Reserved, class ListVersion>
  std::string check_impl(const Reserved& reserved, const ListVersion& list_version, std::uint64_t version,
                         const std::vector<VehicleState>& states, double time, SafetyCounts& counts);
  /// The cell -> vehicle map from every list (the exact rebuild); notes the I1 conflicts.
  template <class Reserved, class ListVersion>
  void rebuild_map(const Reserved& reserved, const ListVersion& list_version, int n, double time);
  /// The map updated for the lists whose version moved, when the map was exact (no conflict) before: their old
  /// cells taken out, then their new cells put in. False when a new cell is named by another list (an I1
  /// conflict): the map is then half updated and must be rebuilt.
  template <class Reserved, class ListVersion>
  bool update_map(const Reserved& reserved, const ListVersion& list_version, int n);
  /// Keeps a copy of v's list `mine` (cell indices) and, if it differs from the copy kept, notes the change.
  template <class List>
  void store_list(int v, const List& mine);
  /// Checks vehicles [begin, end); returns the cell walks; `bad`: vehicles that broke I2 or I3.
  template <class Reserved>
  long check_range(const Reserved& reserved, const std::vector<VehicleState>& states, bool rebuilt, int begin,
                   int end, std::vector<int>& scratch, long& bad);
  template <class Reserved>
  bool box_inside(const Reserved& reserved, int v, double x, double y, double theta, std::vector<int>& scratch) const;
  bool owned(int v, int i, int j) const;
  Run make_run(int v, const CellBox& b, double theta) const;

  const Grid* grid_;
  Footprint fp_;
  Limits lim_;
  bool fast_ = true;
  WorkerPool* pool_ = nullptr;
  int min_per_thread_ = 256;
  std::vector<int> seen_;        // per cell: the vehicle whose list names it (as of the last rebuild)
  std::vector<long> seen_step_;  // per cell: rebuild in which seen_ was written
  long step_ = 0;                // full rebuilds of the map (a cell is in the map iff seen_step_[c] == step_)
  long changes_ = 0;             // checks at which the hub's version had changed (list_step_ counts in these)
  std::uint64_t hub_version_ = ~0ull;
  bool map_exact_ = false;       // the map is exactly the lists' cells, no conflict, and list_version_ is current
  std::vector<std::uint64_t> list_version_;  // per vehicle: its list's version as of the map
  std::vector<int> changed_;     // scratch: vehicles whose list version moved
  long overlaps_ = 0;            // I1 conflicts found at the last rebuild
  std::string overlap_text_;     // description of the first of them
  std::vector<std::vector<int>> lists_;  // per vehicle: its list as of the last rebuild
  std::vector<long> list_step_;          // per vehicle: value of changes_ when its list last changed
  std::vector<Run> runs_;                // per vehicle: its reserved run (valid while its list is unchanged)
  std::vector<VehicleState> last_;     // poses at the last check
  std::vector<std::uint8_t> last_ok_;  // I2 and I3 held at the last check (bit 0: I2, bit 1: I3)
  std::vector<std::vector<int>> scratch_;  // per vehicle range: cells of the exact path
  std::vector<long> part_walks_;           // per vehicle range: cell walks of this check
  std::vector<long> part_bad_;             // per vehicle range: vehicles that broke I2 or I3 in this check
  long walks_ = 0;
  bool rebuilt_ = false;  // this check found the hub's version changed (set by begin_impl)
  long bad_ = 0;          // vehicles that broke I2 or I3 in this check so far
  std::vector<int> cells_;
  double min_margin_ = kMarginCap;  // see min_margin()
  bool margin_on_ = false;          // see set_margin()
};

}  // namespace hw
