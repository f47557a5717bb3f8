#include "src/app/mission_log.hpp"

#include <cstdio>
#include <deque>

#include "src/core/vehicle_state.hpp"

namespace hw {

int free_flow_steps(const Grid& grid, DiscreteState from, Cell to) {
  if (from.cell == to) return 0;
  // State index: dense cell * 2 + orientation (H = 0, V = 1). Every edge costs 1: plain breadth-first search.
  std::vector<int> dist(static_cast<std::size_t>(grid.cells()) * 2, -1);
  std::deque<int> queue;
  const auto id = [&grid](Cell c, Orient r) { return grid.index(c) * 2 + (r == Orient::V ? 1 : 0); };
  const int s = id(from.cell, from.r);
  dist[s] = 0;
  queue.push_back(s);
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    const Cell c = grid.cell(u / 2);
    const Orient r = (u % 2) ? Orient::V : Orient::H;
    const int d = dist[u];
    const Dir ways[2] = {r == Orient::H ? Dir::E : Dir::N, r == Orient::H ? Dir::W : Dir::S};
    for (const Dir w : ways) {
      Cell n;
      if (!grid.neighbor(c, w, n)) continue;
      if (n == to) return d + 1;
      const int k = id(n, r);
      if (dist[k] < 0) {
        dist[k] = d + 1;
        queue.push_back(k);
      }
    }
    const int t = id(c, r == Orient::H ? Orient::V : Orient::H);  // turn in place
    if (dist[t] < 0) {
      dist[t] = d + 1;
      queue.push_back(t);
    }
  }
  return -1;
}

MissionLog::MissionLog(const Simulator& sim)
    : open_(sim.world().vehicles.size()), missions_(sim.world().vehicles.size(), 0) {
  for (std::size_t v = 0; v < open_.size(); ++v) {
    missions_[v] = sim.world().vehicles[v].missions;
    open(sim, static_cast<int>(v));
  }
}

void MissionLog::open(const Simulator& sim, int v) {
  const WorldState& w = sim.world();
  const VehicleState& s = w.states[v];
  MissionRecord rec;
  rec.vehicle = v;
  rec.start_s = w.time;
  rec.from = {sim.grid().cell_at(s.x, s.y), orient_of(s.theta)};
  rec.target = w.vehicles[v].target;
  rec.free_flow_steps = w.vehicles[v].has_target ? free_flow_steps(sim.grid(), rec.from, rec.target) : -1;
  rec.cells = w.vehicles[v].odometer;  // odometer at the start; made a difference when the mission closes
  open_[v] = rec;
}

void MissionLog::observe(const Simulator& sim) {
  const WorldState& w = sim.world();
  const double dt = sim.scenario().dt;
  for (std::size_t k = 0; k < open_.size(); ++k) {
    const int v = static_cast<int>(k);
    const VehicleRuntime& r = w.vehicles[k];
    const VehicleState& s = w.states[k];
    MissionRecord& rec = open_[k];
    if (s.v != 0.0) {
      rec.moving_s += dt;
    } else if (s.omega != 0.0) {
      rec.turning_s += dt;
    } else if (!r.active || r.mode == Mode::Idle) {
      rec.idle_s += dt;
    } else if (r.mode == Mode::Waiting) {
      rec.waiting_s += dt;
    } else {
      rec.blocked_s += dt;
    }
    if (r.missions == missions_[k]) continue;
    // Completed in this step (a mission ends with the vehicle at rest: at most one per step).
    missions_[k] = r.missions;
    rec.end_s = r.last_arrival;
    rec.cells = r.odometer - rec.cells;
    done_.push_back(rec);
    open(sim, v);
  }
}

std::string MissionLog::csv() const {
  std::string out =
      "vehicle,start_s,end_s,from_i,from_j,from_r,target_i,target_j,free_flow_steps,cells,moving_s,turning_s,"
      "idle_s,waiting_s,blocked_s\n";
  char line[320];
  for (const MissionRecord& m : done_) {
    std::snprintf(line, sizeof line, "%d,%.2f,%.2f,%d,%d,%c,%d,%d,%d,%.3f,%.2f,%.2f,%.2f,%.2f,%.2f\n", m.vehicle,
                  m.start_s, m.end_s, m.from.cell.i, m.from.cell.j, m.from.r == Orient::V ? 'V' : 'H', m.target.i,
                  m.target.j, m.free_flow_steps, m.cells, m.moving_s, m.turning_s, m.idle_s, m.waiting_s,
                  m.blocked_s);
    out += line;
  }
  return out;
}

}  // namespace hw
