#include "src/sim/stall_group_replan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "src/sim/stall_detector.hpp"

namespace hw {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMemberFinalHold = 2.0;  // a member's end cell stays taken this long past the window, s

// Time intervals per dense cell during which the cell is taken (by vehicles outside the group, or members already
// planned). Two intervals meet if they overlap (open intervals: touching is not meeting).
class TakenTable {
 public:
  explicit TakenTable(int cells) : cells_(cells) {}
  void add(int c, double lo, double hi) { cells_[c].push_back({lo, hi}); }
  bool free(int c, double lo, double hi) const {
    for (const auto& [a, b] : cells_[c])
      if (lo < b && a < hi) return false;
    return true;
  }

 private:
  std::vector<std::vector<std::pair<double, double>>> cells_;
};

// One member's plan in ticks: the decisions from its start, and the cells it takes over which tick ranges.
struct MemberPath {
  std::vector<Decision> decisions;
  Cell end;
  int end_tick = 0;
};

struct Node {
  int cell;
  Orient r;
  int k;
  int parent;
  Decision d;
};

}  // namespace

bool group_member_ok(const WorldState& w, const StallPriority& prio, int v) {
  if (v < 0 || v >= static_cast<int>(w.vehicles.size()) || !can_plan_now(w, v) || prio.pushing(w, v)) return false;
  const VehicleState& s = w.states[v];
  const Grid& g = w.hub.grid();
  const int c = g.index(g.cell_at(s.x, s.y));
  const int o = w.hub.owner(c);
  return w.hub.occupant(c) == v && (o < 0 || o == v);
}

std::vector<int> collect_group(const SimModel& m, const WorldState& w, const StallPriority& prio, int seed) {
  const Grid& g = m.grid;
  std::vector<int> out{seed};
  const VehicleState& s = w.states[seed];
  std::vector<int> cells{g.index(g.cell_at(s.x, s.y))}, depth{0};
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (depth[k] >= kGroupRadius) continue;
    for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
      Cell nb;
      if (!g.neighbor(g.cell(cells[k]), d, nb) || g.blocked(nb)) continue;
      const int n = g.index(nb);
      if (std::find(cells.begin(), cells.end(), n) != cells.end()) continue;
      cells.push_back(n);
      depth.push_back(depth[k] + 1);
      const int q = w.hub.occupant(n);
      if (static_cast<int>(out.size()) < kGroupMaxVehicles && q >= 0 &&
          std::find(out.begin(), out.end(), q) == out.end() && group_member_ok(w, prio, q))
        out.push_back(q);
    }
  }
  return out;
}

bool search_group(const SimModel& m, const WorldState& w, const std::vector<int>& members_in, GroupPlan& out) {
  out = GroupPlan{};
  const Grid& g = m.grid;
  const Limits& lim = m.sc.limits;
  if (!lim.unit_time || members_in.empty()) return false;
  const double now = w.time;
  const double tick = 1.0 / lim.v_max;  // one move, one wait step, s
  const int rot_ticks = std::max(1, static_cast<int>(std::lround(turn_time(lim) / tick)));
  const int K = static_cast<int>(std::floor(kGroupWindow / tick));
  const auto t_of = [&](int k) { return now + k * tick; };
  const int n_cells = g.cells();
  const auto is_member = [&](int v) { return std::find(members_in.begin(), members_in.end(), v) != members_in.end(); };

  // What vehicles outside the group take: their published stays (widened), the cells they occupy or hold now, and
  // for a vehicle that is failed or has no target its cell for good.
  TakenTable outside(n_cells);
  for (int v = 0; v < static_cast<int>(w.vehicles.size()); ++v) {
    if (is_member(v)) continue;
    const auto& st = w.hub.trajectory(v).steps;
    for (std::size_t k = 0; k < st.size(); ++k) {
      const double t_in = st[k].t, t_out = k + 1 < st.size() ? st[k + 1].t : kInf;
      if (t_out < now) continue;
      outside.add(g.index(st[k].s.cell), t_in - tick - kGroupMargin, t_out + kGroupMargin);
    }
    const VehicleRuntime& r = w.vehicles[v];
    const bool for_good = !r.active || !r.has_target;
    for (int c : w.hub.reserved(v)) outside.add(c, now - 1.0, for_good ? kInf : now + tick + kGroupMargin);
    const VehicleState& s = w.states[v];
    outside.add(g.index(g.cell_at(s.x, s.y)), now - 1.0, for_good ? kInf : now + tick + kGroupMargin);
  }

  std::vector<int> order = members_in;
  std::vector<int> failed_before;
  std::vector<char> closed;
  long budget = kGroupNodes;
  for (int attempt = 0; attempt < kGroupOrders && budget > 0; ++attempt) {
    ++out.orders;
    TakenTable taken = outside;
    std::vector<MemberPath> paths;
    int failed = -1;
    for (std::size_t i = 0; i < order.size() && failed < 0; ++i) {
      const int v = order[i];
      // The members not planned yet stand in their cells for the first step at least (else a member would plan
      // through a cell that cannot be left in time).
      std::vector<int> unplanned;
      for (std::size_t j = i + 1; j < order.size(); ++j) {
        const VehicleState& sj = w.states[order[j]];
        unplanned.push_back(g.index(g.cell_at(sj.x, sj.y)));
      }
      const auto clear = [&](int c, double lo, double hi) {
        if (lo < now + tick && std::find(unplanned.begin(), unplanned.end(), c) != unplanned.end()) return false;
        return taken.free(c, lo, hi);
      };
      const VehicleState& s = w.states[v];
      const Cell c0 = g.cell_at(s.x, s.y);
      const Orient r0 = orient_of(s.theta);
      const Cell goal = w.vehicles[v].target;
      const auto h = [&](int c) { return distance_to_go(g, g.cell(c), goal); };
      closed.assign(static_cast<std::size_t>(n_cells) * 2 * (K + 1), 0);
      const auto key = [&](int c, Orient r, int k) {
        return (static_cast<std::size_t>(k) * n_cells + c) * 2 + (r == Orient::H ? 0 : 1);
      };
      std::vector<Node> nodes;
      // (f, h, node index): smallest f, then the one nearer its target, then the first made (deterministic).
      using Entry = std::tuple<int, int, int>;
      std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
      nodes.push_back({g.index(c0), r0, 0, -1, Decision::Wait});
      open.push({h(g.index(c0)), h(g.index(c0)), 0});
      int found = -1;
      while (!open.empty() && budget > 0) {
        const int ni = std::get<2>(open.top());  // not a structured binding: clang 14 cannot capture one in a lambda
        open.pop();
        const Node nd = nodes[ni];
        const std::size_t kk = key(nd.cell, nd.r, nd.k);
        if (closed[kk]) continue;
        closed[kk] = 1;
        --budget;
        ++out.expanded;
        const bool at_goal = g.cell(nd.cell) == goal;
        if (nd.k >= K || at_goal) {  // the window's end, or the target: it stands there a moment at least
          if (clear(nd.cell, t_of(nd.k), t_of(nd.k) + (at_goal ? kMemberFinalHold : tick))) {
            found = ni;
            break;
          }
          if (nd.k >= K) continue;
        }
        const auto push = [&](int c, Orient r, int k, Decision d) {
          if (k > K) k = K;
          if (closed[key(c, r, k)]) return;
          const int hc = h(c);
          nodes.push_back({c, r, k, ni, d});
          open.push({k + hc, hc, static_cast<int>(nodes.size()) - 1});
        };
        const double t0 = t_of(nd.k);
        if (clear(nd.cell, t0, t_of(nd.k + 1))) push(nd.cell, nd.r, nd.k + 1, Decision::Wait);
        if (clear(nd.cell, t0, t_of(nd.k + rot_ticks))) push(nd.cell, toggled(nd.r), nd.k + rot_ticks, Decision::Rot);
        for (Decision d : {Decision::N, Decision::S, Decision::E, Decision::W}) {
          if (!allowed(nd.r, d)) continue;
          const std::optional<DiscreteState> nx = transition(g, {g.cell(nd.cell), nd.r}, d);
          if (!nx) continue;
          const int c = g.index(nx->cell);
          if (clear(nd.cell, t0, t_of(nd.k + 1)) && clear(c, t0, t_of(nd.k + 1))) push(c, nd.r, nd.k + 1, d);
        }
      }
      if (found < 0) {
        failed = static_cast<int>(i);
        break;
      }
      // The member's decisions, and what it takes: each step's cell over the step, then its end cell.
      MemberPath p;
      std::vector<int> chain;
      for (int k = found; k > 0; k = nodes[k].parent) chain.push_back(k);
      std::reverse(chain.begin(), chain.end());
      int prev = 0;
      for (int k : chain) {
        const Node& a = nodes[prev];
        const Node& b = nodes[k];
        taken.add(a.cell, t_of(a.k), t_of(b.k));
        if (b.cell != a.cell) taken.add(b.cell, t_of(a.k), t_of(b.k));
        p.decisions.push_back(b.d);
        prev = k;
      }
      const Node& e = nodes[found];
      taken.add(e.cell, t_of(e.k), g.cell(e.cell) == goal ? t_of(e.k) + kMemberFinalHold : t_of(K) + kMemberFinalHold);
      p.end = g.cell(e.cell);
      p.end_tick = e.k;
      paths.push_back(std::move(p));
    }
    if (failed >= 0) {
      // The member that found no plan goes first next time; if it failed before, it leaves the group instead and
      // stands where it is (then it is outside: its cell is taken for the window).
      const int v = order[failed];
      order.erase(order.begin() + failed);
      if (std::find(failed_before.begin(), failed_before.end(), v) == failed_before.end()) {
        failed_before.push_back(v);
        order.insert(order.begin(), v);
      } else {
        const VehicleState& s = w.states[v];
        outside.add(g.index(g.cell_at(s.x, s.y)), now - 1.0, t_of(K) + kMemberFinalHold);
        if (order.empty()) return false;
      }
      continue;
    }
    // Adopted only if it brings the group closer to its targets.
    long before = 0, after = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const VehicleState& s = w.states[order[i]];
      before += distance_to_go(g, g.cell_at(s.x, s.y), w.vehicles[order[i]].target);
      after += distance_to_go(g, paths[i].end, w.vehicles[order[i]].target);
    }
    if (after >= before) return false;
    out.vehicles = order;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const VehicleState& s = w.states[order[i]];
      // Waits merged; trailing waits cut to kGroupFinalWait (then the member plans as usual).
      std::vector<Decision> ds;
      std::vector<double> waits;
      for (Decision d : paths[i].decisions) {
        if (d == Decision::Wait && !ds.empty() && ds.back() == Decision::Wait) {
          waits.back() += tick;
        } else {
          ds.push_back(d);
          if (d == Decision::Wait) waits.push_back(tick);
        }
      }
      const bool at_goal = paths[i].end == w.vehicles[order[i]].target;
      if (!ds.empty() && ds.back() == Decision::Wait) {
        if (at_goal) {
          ds.pop_back();  // (cannot happen: the search stops on arrival)
          waits.pop_back();
        } else {
          waits.back() = std::min(waits.back(), kGroupFinalWait);
        }
      } else if (!at_goal) {
        ds.push_back(Decision::Wait);  // short of its target: it waits a moment where it ends, then plans again
        waits.push_back(std::min(tick, kGroupFinalWait));
      }
      out.trajectories.push_back(
          make_trajectory(g, {g.cell_at(s.x, s.y), orient_of(s.theta)}, now, ds, waits, lim));
    }
    return true;
  }
  return false;
}

int StallGroupReplan::plan_round(const SimModel& m, WorldState& w, const StallPriority& prio,
                                 const std::function<void(const GroupPlan&)>& adopt) {
  int adopted = 0;
  const int n = m.sc.vehicle_count;
  std::vector<std::pair<double, int>> seeds;
  for (int v = 0; v < n; ++v) {
    const VehicleRuntime& r = w.vehicles[v];
    if (r.active && r.has_target && w.time - r.last_progress >= kGroupAfter &&
        w.time - r.group_seeded_at >= kGroupCooldown && group_member_ok(w, prio, v))
      seeds.push_back({r.last_progress, v});
  }
  std::sort(seeds.begin(), seeds.end());  // oldest first, then by index
  std::vector<int> used;
  for (const auto& [since, v] : seeds) {
    if (adopted >= kGroupsPerRound) break;
    if (std::find(used.begin(), used.end(), v) != used.end() || !group_member_ok(w, prio, v)) continue;
    w.vehicles[v].group_seeded_at = w.time;
    std::vector<int> members = collect_group(m, w, prio, v);
    members.erase(std::remove_if(members.begin() + 1, members.end(),
                                 [&](int q) { return std::find(used.begin(), used.end(), q) != used.end(); }),
                  members.end());
    GroupPlan p;
    ++searched_;
    if (!search_group(m, w, members, p)) continue;
    used.insert(used.end(), p.vehicles.begin(), p.vehicles.end());
    adopt(p);
    ++adopted;
    ++adopted_;
    members_ += static_cast<long>(p.vehicles.size());
  }
  return adopted;
}

}  // namespace hw
