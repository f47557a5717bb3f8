#include "src/sim/stall_detector.hpp"

#include <algorithm>

#include "src/core/distance_table.hpp"

namespace hw {
// A detour around a shelf block is progress, not a stall: the route length, not the Manhattan distance.
int distance_to_go(const Grid& grid, Cell from, Cell target) {
  if (!grid.has_obstacles()) return grid.manhattan(from, target);
  const std::int32_t d = distance_table_for(grid).distance(from, target);
  return d == DistanceTable::kUnreachable ? grid.cells() : d;
}

void note_progress(const SimModel& m, WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  const VehicleState& s = w.states[v];
  const Cell c = m.grid.cell_at(s.x, s.y);
  r.best_distance = r.has_target ? distance_to_go(m.grid, c, r.target) : 0;
  r.last_progress = w.time;
  r.progress_cell = m.grid.index(c);
}

namespace {
// Keeps the longest reading of a clock over the run: its length (s), whose it was and when it was read (s).
void keep_longest(double t, int v, double now, double& max_s, int& max_vehicle, double& max_at_s) {
  if (t > max_s) {
    max_s = t;
    max_vehicle = v;
    max_at_s = now;
  }
}
}  // namespace

void note_mission_time(WorldState& w, int v) {
  keep_longest(w.time - w.vehicles[v].mission_since, v, w.time, w.mission_time_max_s, w.mission_time_max_vehicle,
               w.mission_time_max_at_s);
}

void update_stalls(const SimModel& m, WorldState& w) {
  const Grid& grid = m.grid;
  const double after = m.sc.monitor.stall_after;
  const int n = m.sc.vehicle_count;
  auto stalled = [&](int v) {
    const VehicleRuntime& r = w.vehicles[v];
    return r.active && r.has_target && w.time - r.last_progress >= after;
  };
  for (int v = 0; v < n; ++v) {
    VehicleRuntime& r = w.vehicles[v];
    const VehicleState& s = w.states[v];
    const Cell c = grid.cell_at(s.x, s.y);
    if (!r.active || !r.has_target) {
      r.last_progress = w.time;
      r.progress_cell = grid.index(c);
      r.mission_since = w.time;
    } else {
      note_mission_time(w, v);
      const int d = distance_to_go(grid, c, r.target);
      if (d < r.best_distance) {
        r.best_distance = d;
        r.last_progress = w.time;
        r.progress_cell = grid.index(c);  // where it got closer
      }
      keep_longest(w.time - r.last_progress, v, w.time, w.no_progress_max_s, w.no_progress_max_vehicle,
                   w.no_progress_max_at_s);
    }
    if (r.stall_event >= 0 && !stalled(v)) {
      StallEvent& e = w.stalls[r.stall_event];
      if (--e.open == 0) e.cleared_s = w.time;
      r.stall_event = -1;
    }
  }
  // New stalled vehicles join the event of a stalled neighbour, or open a new one with their stalled neighbours.
  std::vector<int> group;
  for (int v = 0; v < n; ++v) {
    if (!stalled(v) || w.vehicles[v].stall_event >= 0) continue;
    group.assign(1, v);
    int event = -1;
    for (std::size_t k = 0; k < group.size(); ++k) {
      const VehicleState& s = w.states[group[k]];
      const Cell c = grid.cell_at(s.x, s.y);
      for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
        Cell nb;
        if (!grid.neighbor(c, d, nb)) continue;
        const int u = w.hub.occupant(grid.index(nb));
        if (u < 0 || !stalled(u)) continue;
        if (w.vehicles[u].stall_event >= 0) {
          event = w.vehicles[u].stall_event;
          continue;
        }
        if (std::find(group.begin(), group.end(), u) == group.end()) group.push_back(u);
      }
    }
    if (event < 0) {
      if (w.stalls.size() >= kMaxStallEvents) return;
      event = static_cast<int>(w.stalls.size());
      w.stalls.push_back({w.time, -1.0, {}, {}, 0});
    }
    StallEvent& e = w.stalls[event];
    for (int u : group) {
      const VehicleState& s = w.states[u];
      if (std::find(e.vehicles.begin(), e.vehicles.end(), u) == e.vehicles.end()) {  // a vehicle may rejoin
        e.vehicles.push_back(u);
        e.cells.push_back(grid.cell_at(s.x, s.y));
      }
      ++e.open;
      w.vehicles[u].stall_event = event;
    }
  }
}

long standing_stalls_open(const SimModel& m, const WorldState& w) {
  const Grid& grid = m.grid;
  std::vector<char> moving(w.stalls.size(), 0);
  for (std::size_t v = 0; v < w.vehicles.size(); ++v) {
    const VehicleRuntime& r = w.vehicles[v];
    if (r.stall_event < 0 || r.progress_cell < 0) continue;
    const Cell here = grid.cell_at(w.states[v].x, w.states[v].y);
    if (grid.manhattan(here, grid.cell(r.progress_cell)) > 1) moving[static_cast<std::size_t>(r.stall_event)] = 1;
  }
  long n = 0;
  for (std::size_t e = 0; e < w.stalls.size(); ++e) n += w.stalls[e].cleared_s < 0 && !moving[e] ? 1 : 0;
  return n;
}

}  // namespace hw
