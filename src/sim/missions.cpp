#include "src/sim/missions.hpp"

#include <utility>

#include "src/sim/faults.hpp"
#include "src/sim/stall_detector.hpp"

namespace hw {

void place_vehicles(const SimModel& m, WorldState& w) {
  const Scenario& sc = m.sc;
  const Grid& grid = m.grid;
  const int n = sc.vehicle_count;
  if (!sc.vehicles.empty()) {
    for (int v = 0; v < n; ++v) {
      const VehicleDef& d = sc.vehicles[v];
      w.states[v] = {cell_centre(d.start.i), cell_centre(d.start.j), orient_angle(d.heading), 0.0, 0.0};
    }
    return;
  }
  // Distinct random start cells (partial Fisher-Yates over free cells), random orientation.
  std::vector<int> free;
  if (sc.starts == StartCells::Homes) {
    free = sc.homes;  // missions.starts: homes
  } else {
    for (int c = 0; c < grid.cells(); ++c)
      if (!grid.blocked(grid.cell(c))) free.push_back(c);
  }
  for (int v = 0; v < n; ++v) {
    const std::size_t k = v + w.rng.below(free.size() - v);
    std::swap(free[v], free[k]);
    const Cell c = grid.cell(free[v]);
    const Orient r = w.rng.below(2) ? Orient::V : Orient::H;
    w.states[v] = {cell_centre(c.i), cell_centre(c.j), orient_angle(r), 0.0, 0.0};
  }
}

void draw_target(const SimModel& m, WorldState& w, int v) {
  const Scenario& sc = m.sc;
  const Grid& grid = m.grid;
  VehicleRuntime& r = w.vehicles[v];
  const VehicleState& s = w.states[v];
  const Cell here = grid.cell_at(s.x, s.y);
  if (!sc.vehicles.empty() && !sc.vehicles[v].random_targets) {
    const auto& list = sc.vehicles[v].targets;
    r.has_target = r.next_target < list.size();
    if (r.has_target) r.target = list[r.next_target++];
    return;
  }
  if (sc.targets == TargetCells::Endpoints) {
    // Uniform over the map's endpoint cells other than the current one.
    for (;;) {
      const Cell c = grid.cell(sc.endpoints[w.rng.below(sc.endpoints.size())]);
      if (c == here) continue;
      r.target = c;
      r.has_target = true;
      return;
    }
  }
  // Uniform over free cells other than the current one.
  for (;;) {
    const Cell c = grid.cell(static_cast<int>(w.rng.below(grid.cells())));
    if (c == here || grid.blocked(c)) continue;
    r.target = c;
    r.has_target = true;
    return;
  }
}

bool complete_mission_if_arrived(const SimModel& m, WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  const VehicleState& s = w.states[v];
  if (!r.has_target || m.grid.cell_at(s.x, s.y) != r.target) return false;
  ++r.missions;
  r.last_arrival = w.time;
  note_mission_time(w, v);  // the finished mission's time, exactly
  r.mission_since = w.time;
  draw_target(m, w, v);
  note_progress(m, w, v);
  fail_after_mission_if_due(m, w, v);
  return true;
}

}  // namespace hw
