#include "src/app/track_maneuvers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <numbers>

#include "src/sim/safety_monitor.hpp"


namespace hw {
namespace {

constexpr double kV = std::numbers::pi / 2.0;  // heading V, rad

ManeuverSegment go(Orient axis, int sign, Cell target, Cell grant = {}, double release_s = -1.0) {
  ManeuverSegment s;
  s.kind = ManeuverSegment::Kind::Translate;
  s.axis = axis;
  s.sign = sign;
  s.target = target;
  s.grant = grant;
  s.release_s = release_s;
  return s;
}

ManeuverSegment turn(double heading) {
  ManeuverSegment s;
  s.kind = ManeuverSegment::Kind::Rotate;
  s.heading = heading;
  return s;
}

double centre(int i) { return i + 0.5; }

}  // namespace

const std::vector<Maneuver>& track_maneuvers() {
  static const std::vector<Maneuver> all = {
      {"one_cell", "one cell east, rest to rest", 20, {5, 5}, Orient::H, {go(Orient::H, 1, {6, 5})}},
      {"ten_cells", "ten cells east (cruise at v_max)", 20, {5, 5}, Orient::H, {go(Orient::H, 1, {15, 5})}},
      {"turn_90", "90-degree turn in place, H to V", 20, {5, 5}, Orient::H, {turn(kV)}},
      {"l_route", "4 cells east, turn, 3 cells north", 20, {5, 5}, Orient::H,
       {go(Orient::H, 1, {9, 5}), turn(kV), go(Orient::V, 1, {9, 8})}},
      {"stop_and_go", "7 cells east; grant reaches only 2 cells until t=4 s: stop, wait, go", 20, {5, 5},
       Orient::H, {go(Orient::H, 1, {12, 5}, {7, 5}, 4.0)}},
      {"late_grant", "7 cells east; grant of 2 cells extended at t=2.5 s while braking", 20, {5, 5}, Orient::H,
       {go(Orient::H, 1, {12, 5}, {7, 5}, 2.5)}},
      {"torus_seam", "5 cells east across x=L, turn, 8 cells south across y=0", 20, {17, 5}, Orient::H,
       {go(Orient::H, 1, {2, 5}), turn(kV), go(Orient::V, -1, {2, 17})}},
  };
  return all;
}

TrackTrace drive_maneuver(const Maneuver& m, Dynamics& dyn, double dt, double settle_s, double limit_s,
                          const Limits& limits) {
  const Grid grid(m.grid_size, true);
  std::vector<VehicleState> state(1);
  state[0] = {centre(m.start.i), centre(m.start.j), orient_angle(m.heading), 0.0, 0.0};
  dyn.reset(state);
  std::vector<MotionGoal> goal(1);
  TrackTrace tr;
  tr.samples.push_back({0.0, state[0]});
  std::size_t seg = 0;
  const double tol = dyn.arrive_tol();
  const double rest = dyn.rest_tol();
  const long max_steps = std::lround(limit_s / dt);
  long settle_left = std::lround(settle_s / dt);
  // The cells the maneuver holds (the monitor's reservation list) and their version.
  SafetyMonitor monitor(grid, Footprint{}, limits, 1);
  monitor.set_margin(true);
  SafetyCounts counts;
  std::vector<std::vector<int>> held(1);
  std::uint64_t version = 0;
  Cell leg_start = m.start;
  auto hold_cells = [&](double now) {
    std::vector<int> cells;
    if (seg < m.segments.size() && m.segments[seg].kind == ManeuverSegment::Kind::Translate) {
      const ManeuverSegment& g = m.segments[seg];
      const Cell aim = (g.release_s >= 0.0 && now < g.release_s - 1e-9) ? g.grant : g.target;
      for (Cell c = leg_start;; c = g.axis == Orient::H ? grid.offset(c, g.sign, 0) : grid.offset(c, 0, g.sign)) {
        cells.push_back(grid.index(c));
        if (c == aim || cells.size() > static_cast<std::size_t>(grid.cells())) break;
      }
    } else {
      cells.push_back(grid.index(grid.cell_at(state[0].x, state[0].y)));
    }
    if (cells != held[0]) {
      held[0] = std::move(cells);
      ++version;
    }
  };
  for (long k = 0; k < max_steps && settle_left > 0; ++k) {
    const double t = k * dt;
    const VehicleState& s = state[0];
    const Cell here = grid.cell_at(s.x, s.y);
    if (seg < m.segments.size()) {
      const ManeuverSegment& g = m.segments[seg];
      if (g.kind == ManeuverSegment::Kind::Translate) {
        const Cell aim = (g.release_s >= 0.0 && t < g.release_s - 1e-9) ? g.grant : g.target;
        goal[0] = {MotionGoal::Kind::Translate, g.axis, g.sign, centre(aim.i), centre(aim.j), orient_angle(g.axis)};
      } else {
        goal[0] = {MotionGoal::Kind::Rotate, orient_of(s.theta), 1, centre(here.i), centre(here.j), g.heading};
      }
    } else {
      goal[0] = {MotionGoal::Kind::Hold, orient_of(s.theta), 1, centre(here.i), centre(here.j),
                 orient_angle(orient_of(s.theta))};
      --settle_left;
    }
    dyn.step(goal, dt, state);
    const double now = (k + 1) * dt;
    tr.samples.push_back({now, state[0]});
    hold_cells(now);
    monitor.check_lists(held, version, state, now, counts);
    // Executor: the segment is done when the vehicle is at rest on its target (the simulator's rule).
    if (seg < m.segments.size()) {
      const ManeuverSegment& g = m.segments[seg];
      const VehicleState& n = state[0];
      bool done = false;
      if (g.kind == ManeuverSegment::Kind::Translate) {
        const bool full = !(g.release_s >= 0.0 && now < g.release_s - 1e-9);
        const double to_go = g.axis == Orient::H ? grid.ahead(n.x, centre(g.target.i), g.sign)
                                                 : grid.ahead(n.y, centre(g.target.j), g.sign);
        done = full && std::abs(to_go) <= tol && std::abs(n.v) <= rest;
      } else {
        done = std::abs(n.theta - g.heading) <= tol && std::abs(n.omega) <= rest;
      }
      if (done) {
        leg_start = grid.cell_at(n.x, n.y);
        if (++seg == m.segments.size()) tr.arrival_s = now;
      }
    }
  }
  tr.min_margin_cells = monitor.min_margin();
  tr.violations = counts.footprint_outside + counts.cannot_stop;
  return tr;
}

TrackMetrics compare_traces(const std::string& name, const Grid& grid, const TrackTrace& ref, const TrackTrace& test) {
  TrackMetrics r;
  r.name = name;
  const std::size_t n = std::max(ref.samples.size(), test.samples.size());
  double sq = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const VehicleState& a = ref.samples[std::min(k, ref.samples.size() - 1)].s;
    const VehicleState& b = test.samples[std::min(k, test.samples.size() - 1)].s;
    r.max_pos_err = std::max(r.max_pos_err, std::hypot(grid.delta(a.x, b.x), grid.delta(a.y, b.y)));
    r.max_heading_err_deg = std::max(r.max_heading_err_deg, std::abs(b.theta - a.theta) * 180.0 / std::numbers::pi);
    sq += (b.v - a.v) * (b.v - a.v);
  }
  r.rms_speed_err = n ? std::sqrt(sq / n) : 0.0;
  r.arrival_ref_s = ref.arrival_s;
  r.min_margin_cells = test.min_margin_cells;
  r.min_margin_ref_cells = ref.min_margin_cells;
  r.violations = test.violations;
  r.arrival_dt_s = (ref.arrival_s < 0 || test.arrival_s < 0) ? INFINITY : test.arrival_s - ref.arrival_s;
  return r;
}

TrackMetrics worst_of(const std::vector<TrackMetrics>& all) {
  TrackMetrics w;
  w.name = "worst";
  for (const TrackMetrics& m : all) {
    w.max_pos_err = std::max(w.max_pos_err, m.max_pos_err);
    w.max_heading_err_deg = std::max(w.max_heading_err_deg, m.max_heading_err_deg);
    if (std::abs(m.arrival_dt_s) > std::abs(w.arrival_dt_s)) w.arrival_dt_s = m.arrival_dt_s;
    w.rms_speed_err = std::max(w.rms_speed_err, m.rms_speed_err);
    w.min_margin_cells = std::min(w.min_margin_cells, m.min_margin_cells);
    w.min_margin_ref_cells = std::min(w.min_margin_ref_cells, m.min_margin_ref_cells);
    w.violations += m.violations;
  }
  return w;
}

void run_gnuplot_script(const std::string& gp, const std::string& dat, const std::string& png) {
  namespace fs = std::filesystem;
  const std::string log = png + ".log.tmp";
  const std::string cmd = "gnuplot '" + gp + "' > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::string msg;
  if (rc != 0) {
    std::ifstream in(log);
    for (std::string l; std::getline(in, l);) msg += (msg.empty() ? "" : " / ") + l;
  }
  fs::remove(dat);
  fs::remove(gp);
  fs::remove(log);
  if (rc != 0) {
    fs::remove(png + ".tmp");
    throw std::runtime_error("gnuplot failed for " + png + (msg.empty() ? "" : ": " + msg));
  }
  fs::rename(png + ".tmp", png);
}

}  // namespace hw
