// The safety monitor's fast path (reserved runs, the at-rest memo, vehicle ranges on two threads) against its exact
// path and against a brute-force count written here, on many random poses and reservation lists: the same counts,
// the same first message and the same violating vehicles at every step. Poses are drawn near cell edges, at the
// seam, mid-turn and at rest; lists are runs along rows and columns, with cells added and dropped.
#include "src/sim/safety_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "src/core/bang_bang.hpp"
#include "src/core/footprint.hpp"
#include "src/core/grid.hpp"
#include "src/core/hub.hpp"
#include "src/core/rng.hpp"
#include "src/sim/worker_pool.hpp"

namespace hw {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

struct Brute {
  long overlaps = 0, outside = 0, cannot_stop = 0;
};

// I1-I3 by definition: every footprint cell must be named by the vehicle's own list.
Brute brute_force(const Grid& g, const Footprint& fp, const Limits& lim, const std::vector<std::vector<int>>& lists,
                  const std::vector<VehicleState>& states, std::vector<bool>& bad) {
  Brute b;
  std::vector<int> holder(g.cells(), -1);
  for (int v = 0; v < static_cast<int>(lists.size()); ++v)
    for (int c : lists[v]) {
      if (holder[c] != -1 && holder[c] != v) ++b.overlaps;
      holder[c] = v;
    }
  std::vector<int> cells;
  auto inside = [&](int v, double x, double y, double th) {
    footprint_cells(g, fp, x, y, th, cells);
    for (int c : cells)
      if (c < 0 || std::find(lists[v].begin(), lists[v].end(), c) == lists[v].end()) return false;
    return true;
  };
  bad.assign(states.size(), false);
  for (int v = 0; v < static_cast<int>(states.size()); ++v) {
    const VehicleState& s = states[v];
    if (!inside(v, s.x, s.y, s.theta)) {
      ++b.outside;
      bad[v] = true;
    }
    const double stop = std::copysign(braking_distance(s.v, Axis1D{lim.v_max, lim.u_max}), s.v);
    const bool along_x = orient_of(s.theta) == Orient::H;
    if (stop != 0.0 && !inside(v, s.x + (along_x ? stop : 0.0), s.y + (along_x ? 0.0 : stop), s.theta)) {
      ++b.cannot_stop;
      bad[v] = true;
    }
  }
  return b;
}

/// A random fleet on `grid`: each vehicle drives back and forth along a run of cells it mostly holds.
struct RandomFleet {
  RandomFleet(const Grid& g, int n, std::uint64_t seed) : grid(g), rng(seed), lists(n), list_versions(n), states(n) {
    for (int v = 0; v < n; ++v) {
      teleport(v);
      new_list(v);
    }
  }
  double coord(double c, int extent) const {
    if (!grid.wrap()) return std::clamp(c, 0.0, std::nextafter(static_cast<double>(extent), 0.0));
    if (c < 0) c += extent;
    if (c >= extent) c -= extent;
    return c;
  }
  // Near-boundary values of a coordinate inside cell k: the footprint's edges on a cell edge, a hair either side.
  double near_edge(int k) {
    static const double offs[] = {0.5, 0.35, 0.65, 0.25, 0.75, 0.15, 0.85, 0.0, 0.999};
    const double hair[] = {0.0, 1e-7, -1e-7, 1e-4, -1e-4, 2e-8, -2e-8};
    return k + offs[rng.below(9)] + hair[rng.below(7)];
  }
  void teleport(int v) {
    VehicleState& s = states[v];
    s.theta = rng.below(2) ? 0.0 : kHalfPi;
    // Along its axis anywhere near an edge; across it on the lane's centre line, now and then off it.
    const bool along_x = s.theta == 0.0, off = rng.below(10) == 0;
    const int i = static_cast<int>(rng.below(grid.width())), j = static_cast<int>(rng.below(grid.height()));
    s.x = coord(along_x || off ? near_edge(i) : i + 0.5, grid.width());
    s.y = coord(!along_x || off ? near_edge(j) : j + 0.5, grid.height());
    s.v = 0.0;
    s.omega = 0.0;
  }
  // A run of cells through the vehicle's cell along its heading (or across), sometimes with a gap, an extra cell,
  // a perpendicular tail (a turn), or empty.
  void new_list(int v) {
    const VehicleState& s = states[v];
    std::vector<int>& l = lists[v];
    ++list_versions[v];
    l.clear();
    const int kind = static_cast<int>(rng.below(10));
    if (kind == 0) return;  // holds nothing
    const bool along_x = (orient_of(s.theta) == Orient::H) != (kind == 1);
    const Cell here = grid.cell_at(s.x, s.y);
    const int back = static_cast<int>(rng.below(3)), ahead = static_cast<int>(rng.below(5));
    auto add = [&](int i, int j) {
      const int c = box_cell_index(grid, i, j);
      if (c >= 0 && std::find(l.begin(), l.end(), c) == l.end()) l.push_back(c);
    };
    for (int k = -back; k <= ahead; ++k) add(here.i + (along_x ? k : 0), here.j + (along_x ? 0 : k));
    if (kind == 2 && l.size() > 1) l.erase(l.begin() + static_cast<long>(rng.below(l.size())));  // a gap
    if (kind == 3) add(here.i + (along_x ? 0 : 1), here.j + (along_x ? 1 : 0));                  // one cell across
    if (kind == 4)
      for (int k = 1; k <= 2; ++k) add(here.i + (along_x ? ahead : k), here.j + (along_x ? k : ahead));  // a turn
    if (kind == 5) add(static_cast<int>(rng.below(grid.width())), static_cast<int>(rng.below(grid.height())));
  }
  // One step: most vehicles move a little along their axis; some rest, turn, change speed, jump or change lists.
  // `bad`: the vehicles that broke I2 or I3 last step (most get a fresh list around them, as a planner would).
  bool step(const std::vector<bool>& bad) {
    bool lists_changed = false;
    for (int v = 0; v < static_cast<int>(states.size()); ++v) {
      VehicleState& s = states[v];
      const int what = static_cast<int>(rng.below(100));
      const bool along_x = orient_of(s.theta) == Orient::H;
      const bool turning = s.theta != 0.0 && s.theta != kHalfPi;
      if (turning && what < 70) {  // turns end after a few steps, at a rest heading
        if (rng.below(3) == 0) s.theta = rng.below(2) ? 0.0 : kHalfPi;
        s.omega = 0.0;
      } else if (what < 60) {  // drive on
        const double dx = (rng.uniform() - 0.2) * 0.03;
        if (along_x) s.x = coord(s.x + dx, grid.width()); else s.y = coord(s.y + dx, grid.height());
        s.v = rng.below(4) == 0 ? 0.0 : std::copysign(rng.uniform() * 0.9, dx);
        s.omega = 0.0;
      } else if (what < 72) {  // at rest, same pose
        s.v = 0.0;
        s.omega = 0.0;
      } else if (what < 77) {  // snap onto a near-edge value along its axis
        if (along_x) s.x = coord(near_edge(floor_int(s.x)), grid.width());
        else s.y = coord(near_edge(floor_int(s.y)), grid.height());
        // speeds whose stop pose ends on a cell edge: v = sqrt(2 u d) for the gap d to the next edge
        const double front = (along_x ? s.x : s.y) + 0.35;
        const double gap = std::ceil(front) - front;
        s.v = rng.below(2) ? std::sqrt(2.0 * gap) : rng.uniform();
      } else if (what < 81) {  // turning in place, mostly on a cell centre
        if (rng.below(8) != 0) {
          s.x = floor_int(s.x) + 0.5;
          s.y = floor_int(s.y) + 0.5;
        }
        s.theta = rng.uniform() * kHalfPi;
        s.v = 0.0;
        s.omega = rng.below(2) ? 0.5 : 0.0;
      } else if (what < 88) {
        teleport(v);
        if (rng.below(4) != 0) {
          new_list(v);
          lists_changed = true;
        }
      } else if (what < 89) {  // Box2D-like heading noise
        s.theta = (rng.below(2) ? 0.0 : kHalfPi) + (rng.uniform() - 0.5) * 1e-6;
      }
      if (rng.below(40) == 0 || (v < static_cast<int>(bad.size()) && bad[v] && rng.below(3) != 0)) {
        new_list(v);
        lists_changed = true;
      }
    }
    return lists_changed;
  }
  const Grid& grid;
  Rng rng;
  std::vector<std::vector<int>> lists;
  std::vector<std::uint64_t> list_versions;  // bumped whenever lists[v] is redrawn
  std::vector<VehicleState> states;
};

void compare_over_steps(const Grid& grid, int vehicles, int steps, std::uint64_t seed, long* updates = nullptr) {
  Footprint fp;
  Limits lim;
  SafetyMonitor fast(grid, fp, lim, vehicles), exact(grid, fp, lim, vehicles), split(grid, fp, lim, vehicles);
  SafetyMonitor versioned(grid, fp, lim, vehicles);  // per-vehicle list versions: the map updated, not rebuilt
  exact.set_fast_path(false);
  WorkerPool pool(2);
  split.set_pool(&pool, 1);
  SafetyCounts cf, ce, cs, cv;
  RandomFleet fleet(grid, vehicles, seed);
  std::uint64_t version = 1;
  long violations = 0;
  Brute total;  // cumulative, as the monitors count
  std::vector<bool> bad;
  for (int k = 0; k < steps; ++k) {
    if (fleet.step(bad)) ++version;
    const double t = 0.01 * k;
    const std::string mf = fast.check_lists(fleet.lists, version, fleet.states, t, cf);
    const std::string me = exact.check_lists(fleet.lists, version, fleet.states, t, ce);
    const std::string ms = split.check_lists(fleet.lists, version, fleet.states, t, cs);
    const std::string mv = versioned.check_lists(fleet.lists, version, fleet.list_versions, fleet.states, t, cv);
    const Brute b = brute_force(grid, fp, lim, fleet.lists, fleet.states, bad);
    violations += b.outside + b.cannot_stop;
    total.overlaps += b.overlaps;
    total.outside += b.outside;
    total.cannot_stop += b.cannot_stop;
    ASSERT_EQ(ce.reservation_overlaps, total.overlaps) << "step " << k;
    ASSERT_EQ(ce.footprint_outside, total.outside) << "step " << k;
    ASSERT_EQ(ce.cannot_stop, total.cannot_stop) << "step " << k;
    ASSERT_EQ(mf, me) << "step " << k;
    ASSERT_EQ(ms, me) << "step " << k;
    ASSERT_EQ(mv, me) << "step " << k;
    ASSERT_EQ(cv.reservation_overlaps, ce.reservation_overlaps) << "step " << k;
    ASSERT_EQ(cv.footprint_outside, ce.footprint_outside) << "step " << k;
    ASSERT_EQ(cv.cannot_stop, ce.cannot_stop) << "step " << k;
    ASSERT_EQ(versioned.cell_walks(), fast.cell_walks()) << "step " << k;
    ASSERT_EQ(cf.reservation_overlaps, ce.reservation_overlaps) << "step " << k;
    ASSERT_EQ(cf.footprint_outside, ce.footprint_outside) << "step " << k;
    ASSERT_EQ(cf.cannot_stop, ce.cannot_stop) << "step " << k;
    ASSERT_EQ(cs.footprint_outside, ce.footprint_outside) << "step " << k;
    ASSERT_EQ(cs.cannot_stop, ce.cannot_stop) << "step " << k;
    ASSERT_EQ(cs.reservation_overlaps, ce.reservation_overlaps) << "step " << k;
    for (int v = 0; v < vehicles; ++v) {
      ASSERT_EQ(fast.violating(v), exact.violating(v)) << "step " << k << " vehicle " << v;
      ASSERT_EQ(split.violating(v), exact.violating(v)) << "step " << k << " vehicle " << v;
      ASSERT_EQ(versioned.violating(v), exact.violating(v)) << "step " << k << " vehicle " << v;
      ASSERT_EQ(exact.violating(v), bad[v]) << "step " << k << " vehicle " << v;
    }
  }
  // The mix: both violations and clean vehicle-steps, and the fast path saved at least a quarter of the cell walks.
  EXPECT_GT(violations, steps / 10);
  EXPECT_LT(violations, static_cast<long>(steps) * vehicles / 2);
  EXPECT_LT(fast.cell_walks() * 4, exact.cell_walks() * 3) << "the fast path was hardly used: " << fast.cell_walks()
                                                        << " of " << exact.cell_walks() << " walks";
  EXPECT_EQ(split.cell_walks(), fast.cell_walks());
  // The versioned monitor rebuilds its map while an I1 conflict is there (most checks of these fleets) and updates
  // it from the changed lists otherwise.
  EXPECT_LE(versioned.map_rebuilds(), fast.map_rebuilds());
  if (updates != nullptr) *updates = fast.map_rebuilds() - versioned.map_rebuilds();
}

// The production path: the monitor reading a real hub's lists and per-vehicle list versions, while vehicles are
// granted cells, release all or part of them (a vehicle may then stand on a cell it no longer holds) and are
// re-granted, against a monitor rebuilding its map from copies of the same lists at every change and a brute-force
// count. The hub keeps the lists disjoint, so after the first check every change goes through the update.
void compare_with_hub(const Grid& grid, int vehicles, int steps, std::uint64_t seed) {
  Footprint fp;
  Limits lim;
  SafetyMonitor live(grid, fp, lim, vehicles), copy(grid, fp, lim, vehicles);
  SafetyCounts cl, cc;
  RandomFleet fleet(grid, vehicles, seed);
  Rng rng(seed + 100);
  Hub hub(grid, vehicles);
  std::vector<std::vector<int>> wanted = fleet.lists, held(vehicles);
  for (int v = 0; v < vehicles; ++v) hub.request(v, fleet.lists[v]);
  std::vector<bool> bad;
  long violations = 0, partial_releases = 0, changes = 0;
  for (int k = 0; k < steps; ++k) {
    const std::uint64_t before = hub.version();
    fleet.step(bad);
    for (int v = 0; v < vehicles; ++v) {
      if (fleet.lists[v] != wanted[v]) {  // a new list: keep what it shares with the old one, or drop all, then ask
        wanted[v] = fleet.lists[v];
        if (rng.below(2) == 0) {
          hub.release_except(v, {});
        } else {
          hub.release_except(v, wanted[v]);
        }
        hub.request(v, wanted[v]);
      } else if (rng.below(30) == 0 && !hub.reserved(v).empty()) {  // release a random part of the list
        std::vector<int> keep;
        for (int c : hub.reserved(v))
          if (rng.below(2) == 0) keep.push_back(c);
        hub.release_except(v, keep);
        ++partial_releases;
      } else if (rng.below(20) == 0) {  // ask again for the whole list (cells freed by others may be granted now)
        hub.request(v, wanted[v]);
      }
    }
    changes += hub.version() != before;
    for (int v = 0; v < vehicles; ++v) held[v].assign(hub.reserved(v).begin(), hub.reserved(v).end());
    const double t = 0.01 * k;
    const std::string ml = live.check(hub, fleet.states, t, cl);
    const std::string mc = copy.check_lists(held, hub.version(), fleet.states, t, cc);
    const Brute b = brute_force(grid, fp, lim, held, fleet.states, bad);
    violations += b.outside + b.cannot_stop;
    ASSERT_EQ(b.overlaps, 0);
    ASSERT_EQ(ml, mc) << "step " << k;
    ASSERT_EQ(cl.reservation_overlaps, 0) << "step " << k;
    ASSERT_EQ(cl.footprint_outside, cc.footprint_outside) << "step " << k;
    ASSERT_EQ(cl.cannot_stop, cc.cannot_stop) << "step " << k;
    ASSERT_EQ(live.cell_walks(), copy.cell_walks()) << "step " << k;
    for (int v = 0; v < vehicles; ++v) {
      ASSERT_EQ(live.violating(v), bad[v]) << "step " << k << " vehicle " << v;
      ASSERT_EQ(copy.violating(v), bad[v]) << "step " << k << " vehicle " << v;
    }
  }
  EXPECT_GT(violations, steps / 10);
  EXPECT_GT(partial_releases, steps / 10);
  EXPECT_GT(changes, steps / 2);
  EXPECT_EQ(live.map_rebuilds(), 1);  // the first check; every later change updated the map
}

TEST(SafetyMonitorFastPath, AgreesWithTheExactPathOnATorus) { compare_over_steps(Grid(7, true), 12, 20000, 1); }

TEST(SafetyMonitorFastPath, AgreesWithTheExactPathOnABoundedGrid) {
  compare_over_steps(Grid(9, 6, false, {}), 12, 20000, 2);
}

TEST(SafetyMonitorFastPath, AgreesWithTheExactPathOnATinyTorusWhereRunsWrapAround) {
  // Three vehicles on four cells: conflicts come and go, so the versioned monitor's map goes through updates that
  // meet a new conflict (the update must give way to the rebuild) as well as through rebuilds.
  long updates = 0;
  compare_over_steps(Grid(2, true), 3, 20000, 3, &updates);
  EXPECT_GT(updates, 10);
}

// The map updated from changed lists: a cell handed from one vehicle to another in one change is no conflict; a
// changed list naming a cell another (unchanged) list holds is one, counted and described as by a rebuild.
TEST(SafetyMonitorFastPath, AnUpdatedMapFindsAConflictThatAChangedListMakes) {
  const Grid grid(6, true);
  Footprint fp;
  Limits lim;
  SafetyMonitor versioned(grid, fp, lim, 2), rebuilt(grid, fp, lim, 2);
  SafetyCounts cv, cr;
  const std::vector<VehicleState> states = {{0.5, 0.5, 0.0, 0.0, 0.0}, {3.5, 0.5, 0.0, 0.0, 0.0}};
  const int a = grid.index({0, 0}), b = grid.index({1, 0}), c = grid.index({3, 0}), d = grid.index({2, 0});
  std::vector<std::vector<int>> lists = {{a, b}, {c}};
  std::vector<std::uint64_t> versions = {1, 1};
  std::uint64_t version = 1;
  auto check = [&](double t) {
    const std::string mv = versioned.check_lists(lists, version, versions, states, t, cv);
    const std::string mr = rebuilt.check_lists(lists, version, states, t, cr);
    EXPECT_EQ(mv, mr) << "t " << t;
    EXPECT_EQ(cv.reservation_overlaps, cr.reservation_overlaps) << "t " << t;
    EXPECT_EQ(cv.footprint_outside, cr.footprint_outside) << "t " << t;
    return mv;
  };
  EXPECT_EQ(check(0.0), "");
  // b handed from 0 to 1 in one change: both lists changed, no conflict, the map updated.
  lists = {{a}, {c, d, b}};
  ++versions[0];
  ++versions[1];
  ++version;
  EXPECT_EQ(check(0.1), "");
  EXPECT_EQ(cv.reservation_overlaps, 0);
  EXPECT_EQ(versioned.map_rebuilds(), 1);
  // Vehicle 1 now also names a, which vehicle 0 (its list unchanged) holds: I1.
  lists[1].push_back(a);
  ++versions[1];
  ++version;
  EXPECT_NE(check(0.2).find("I1 violated"), std::string::npos);
  EXPECT_EQ(cv.reservation_overlaps, 1);
  // The conflict persists while nothing changes, and goes when vehicle 1 lets a go.
  EXPECT_NE(check(0.3).find("I1 violated"), std::string::npos);
  EXPECT_EQ(cv.reservation_overlaps, 2);
  lists[1].pop_back();
  ++versions[1];
  ++version;
  EXPECT_EQ(check(0.4), "");
  EXPECT_EQ(cv.reservation_overlaps, 2);
  // Vehicle 0 lets its own cell go: it stands outside its cells (I2), which only an updated map can tell.
  lists[0].clear();
  ++versions[0];
  ++version;
  EXPECT_NE(check(0.5).find("I2 violated at t=0.5 s: vehicle 0"), std::string::npos);
  EXPECT_TRUE(versioned.violating(0));
  EXPECT_FALSE(versioned.violating(1));
}

TEST(SafetyMonitorFastPath, AgreesWithTheExactPathOnAManyVehicleFleet) {
  compare_over_steps(Grid(30, true), 300, 400, 4);
}

TEST(SafetyMonitorFastPath, UpdatesItsMapFromTheHubsChangedListsExactlyOnATorus) {
  compare_with_hub(Grid(7, true), 12, 20000, 5);
}

TEST(SafetyMonitorFastPath, UpdatesItsMapFromTheHubsChangedListsExactlyOnABoundedGrid) {
  compare_with_hub(Grid(9, 6, false, {}), 12, 20000, 6);
}

}  // namespace
}  // namespace hw
