#include "src/app/track_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "physics/dynamics_factory.hpp"
#include "src/app/run_json.hpp"
#include "src/app/track_maneuvers.hpp"
#include "src/app/track_sweep.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

// Targets of issue 4 (also checked by tests/app/track_maneuvers_test.cpp).
constexpr double kMaxPosErr = 0.01;        // cells
constexpr double kMaxHeadingErrDeg = 0.5;  // degrees
constexpr double kMaxArrivalDt = 0.02;     // s

struct TrackArgs {
  std::string maneuver = "all";
  std::string json;
  std::string plot;
  std::vector<std::string> physics;
  double dt = 0.01;
  bool check = false;
  std::string sweep;  // --sweep-mismatch DIR
  int seeds = 5;      // --seeds: noise seeds per sweep point
  std::uint64_t seed = 1;  // --seed: noise and spread streams
  double accel_scale = 1.0;  // --accel-scale: limits.u_max and alpha_max of both backends, factor
};

nlohmann::json metrics_json(const TrackMetrics& m) {
  nlohmann::json j;
  j["name"] = m.name;
  j["max_pos_err"] = m.max_pos_err;
  j["max_heading_err_deg"] = m.max_heading_err_deg;
  j["arrival_dt_s"] = std::isfinite(m.arrival_dt_s) ? nlohmann::json(m.arrival_dt_s) : nlohmann::json(nullptr);
  j["rms_speed_err"] = m.rms_speed_err;
  j["min_margin_cells"] = m.min_margin_cells;
  j["min_margin_ideal_cells"] = m.min_margin_ref_cells;
  j["violations"] = m.violations;
  return j;
}

ParamSet physics_params(const std::vector<std::string>& items) {
  ParamSet p;
  p.file = "--physics";
  for (const std::string& it : items) {
    const auto eq = it.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--physics", 0, 0, "expected key=value, got '" + it + "'");
    auto number = [&](const std::string& text) {
      try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw InputError("--physics", 0, 0, "value of '" + it.substr(0, eq) + "' is not a number or a list [a, b, ...]");
      }
    };
    const std::string value = it.substr(eq + 1);
    ParamSet::Entry e;
    if (value.size() >= 2 && value.front() == '[' && value.back() == ']') {
      // A list (per-vehicle values, or KEY.spread=[lo,hi]).
      e.is_list = true;
      std::stringstream ss(value.substr(1, value.size() - 2));
      for (std::string item; std::getline(ss, item, ',');) {
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        e.list.push_back(number(item));
      }
      if (e.list.empty()) number("");
    } else {
      e.value = number(value);
    }
    p.values[it.substr(0, eq)] = e;
  }
  return p;
}

void write_plot(const std::string& dir, const Maneuver& m, const TrackTrace& ideal, const TrackTrace& box) {
  namespace fs = std::filesystem;
  const Grid grid(m.grid_size, true);
  const fs::path dat = fs::path(dir) / ("track_" + m.name + ".dat.tmp");
  const fs::path gp = fs::path(dir) / ("track_" + m.name + ".gp.tmp");
  const fs::path png = fs::path(dir) / ("track_" + m.name + ".png");
  {
    std::ofstream out(dat);
    out << "# t x_ideal y_ideal theta_ideal_deg v_ideal x_box2d y_box2d theta_box2d_deg v_box2d pos_err\n";
    const std::size_t n = std::max(ideal.samples.size(), box.samples.size());
    for (std::size_t k = 0; k < n; ++k) {
      const TrackSample& a = ideal.samples[std::min(k, ideal.samples.size() - 1)];
      const TrackSample& b = box.samples[std::min(k, box.samples.size() - 1)];
      const double err = std::hypot(grid.delta(a.s.x, b.s.x), grid.delta(a.s.y, b.s.y));
      const double deg = 180.0 / std::numbers::pi;
      char line[320];
      std::snprintf(line, sizeof line, "%.3f %.7f %.7f %.6f %.7f %.7f %.7f %.6f %.7f %.3e\n", std::max(a.t, b.t),
                    a.s.x, a.s.y, a.s.theta * deg, a.s.v, b.s.x, b.s.y, b.s.theta * deg, b.s.v, err);
      out << line;
    }
    if (!out) throw std::runtime_error("cannot write " + dat.string());
  }
  {
    std::ofstream g(gp);
    g << "set terminal pngcairo size 1200,900 font 'sans,10' noenhanced\n"
      << "set output '" << png.string() << ".tmp'\n"
      << "set multiplot layout 2,2 title 'track " << m.name << ": " << m.doc << " (lines: ideal, points: box2d)'\n"
      << "set grid\nset key bottom right\nset xlabel 't (s)'\n"
      << "set ylabel 'position (cells)'\nset title 'x(t), y(t)'\n"
      << "plot '" << dat.string() << "' u 1:2 w l lw 2 t 'x ideal', '' u 1:6 every 10 w p pt 7 ps 0.5 t 'x box2d', "
      << "'' u 1:3 w l lw 2 t 'y ideal', '' u 1:7 every 10 w p pt 7 ps 0.5 t 'y box2d'\n"
      << "set ylabel 'v (cells/s)'\nset title 'v(t)'\n"
      << "plot '" << dat.string() << "' u 1:5 w l lw 2 t 'ideal', '' u 1:9 every 10 w p pt 7 ps 0.5 t 'box2d'\n"
      << "set ylabel 'theta (deg)'\nset title 'heading theta(t)'\n"
      << "plot '" << dat.string() << "' u 1:4 w l lw 2 t 'ideal', '' u 1:8 every 10 w p pt 7 ps 0.5 t 'box2d'\n"
      << "set ylabel 'cells'\nset title '|position box2d - ideal|'\nset format y '%.1e'\n"
      << "plot '" << dat.string() << "' u 1:10 w l lw 2 t 'position error'\n"
      << "unset multiplot\n";
  }
  run_gnuplot_script(gp.string(), dat.string(), png.string());
}

int do_track(const TrackArgs& a) {
  std::vector<const Maneuver*> chosen;
  std::string names;
  for (const Maneuver& m : track_maneuvers()) {
    names += (names.empty() ? "" : ", ") + m.name;
    if (a.maneuver == "all" || a.maneuver == m.name) chosen.push_back(&m);
  }
  if (chosen.empty()) throw InputError("--maneuver", 0, 0, "unknown maneuver '" + a.maneuver + "' (known: all, " + names + ")");
  if (!(a.dt > 0.0 && a.dt <= 0.1)) throw InputError("--dt", 0, 0, "must be in (0, 0.1] s");
  if (!(a.accel_scale > 0.0 && a.accel_scale <= 1.0)) throw InputError("--accel-scale", 0, 0, "must be in (0, 1]");
  if (!a.json.empty()) check_writable(a.json, "--json");
  if (!a.plot.empty() && !std::filesystem::is_directory(a.plot))
    throw InputError("--plot", 0, 0, "directory '" + a.plot + "' does not exist");
  const ParamSet params = physics_params(a.physics);
  {
    DynamicsDef probe;  // bad --physics values fail here, before any output
    probe.dt = a.dt;
    make_dynamics("box2d", probe, params, "--physics");
  }
  if (!a.sweep.empty()) {
    if (!std::filesystem::is_directory(a.sweep))
      throw InputError("--sweep-mismatch", 0, 0, "directory '" + a.sweep + "' does not exist");
    const std::vector<MismatchPoint> pts = run_mismatch_sweep(a.dt, a.seeds, params, a.accel_scale);
    write_mismatch_sweep(a.sweep, pts);
    std::printf("%s", mismatch_envelope(pts).c_str());
    std::printf("wrote %s/mismatch_sweep.csv and mismatch_<axis>.png\n", a.sweep.c_str());
    return 0;
  }
  std::vector<TrackMetrics> all;
  std::printf("%-12s %12s %14s %12s %14s %10s %10s %6s\n", "maneuver", "max_pos_err", "max_heading_deg", "arrival_dt_s",
              "rms_speed_err", "ideal_s", "margin", "viol");
  for (const Maneuver* m : chosen) {
    DynamicsDef def;
    def.grid = Grid(m->grid_size, true);
    def.dt = a.dt;
    def.limits.u_max *= a.accel_scale;
    def.limits.alpha_max *= a.accel_scale;
    auto ideal = make_dynamics("ideal", def, ParamSet{});
    def.seed = a.seed;
    auto box = make_dynamics("box2d", def, params, "--physics");
    const TrackTrace ti = drive_maneuver(*m, *ideal, a.dt, 1.0, 200.0, def.limits);
    const TrackTrace tb = drive_maneuver(*m, *box, a.dt, 1.0, 200.0, def.limits);
    all.push_back(compare_traces(m->name, def.grid, ti, tb));
    const TrackMetrics& r = all.back();
    std::printf("%-12s %12.2e %14.2e %12.3f %14.2e %10.2f %10.4f %6ld\n", r.name.c_str(), r.max_pos_err,
                r.max_heading_err_deg, r.arrival_dt_s, r.rms_speed_err, r.arrival_ref_s, r.min_margin_cells,
                r.violations);
    if (!a.plot.empty()) write_plot(a.plot, *m, ti, tb);
  }
  const TrackMetrics w = worst_of(all);
  std::printf("%-12s %12.2e %14.2e %12.3f %14.2e %10s %10.4f %6ld\n", "worst", w.max_pos_err, w.max_heading_err_deg,
              w.arrival_dt_s, w.rms_speed_err, "", w.min_margin_cells, w.violations);
  const bool ok = w.max_pos_err <= kMaxPosErr && w.max_heading_err_deg <= kMaxHeadingErrDeg &&
                  std::abs(w.arrival_dt_s) <= kMaxArrivalDt;
  std::printf("targets (pos <= %.2f cell, heading <= %.1f deg, |arrival_dt| <= %.2f s): %s\n", kMaxPosErr,
              kMaxHeadingErrDeg, kMaxArrivalDt, ok ? "met" : "MISSED");
  if (!a.json.empty()) {
    nlohmann::json j;
    j["dt"] = a.dt;
    j["maneuvers"] = nlohmann::json::array();
    for (const TrackMetrics& m : all) {
      nlohmann::json e = metrics_json(m);
      e["arrival_ideal_s"] = m.arrival_ref_s;
      j["maneuvers"].push_back(e);
    }
    j["worst"] = metrics_json(w);
    j["targets_met"] = ok;
    write_file_atomic(a.json, j.dump(2) + "\n");
  }
  return (a.check && !ok) ? 1 : 0;
}

}  // namespace

void add_track_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* cmd = app.add_subcommand("track", "Drive one vehicle through fixed maneuvers on ideal and Box2D dynamics; "
                                              "report tracking errors");
  cmd->add_option("--maneuver", args->maneuver, "Maneuver name or 'all' (one_cell, ten_cells, turn_90, l_route, "
                                                "stop_and_go, late_grant, torus_seam)");
  cmd->add_option("--json", args->json, "Write per-maneuver and worst-case figures to FILE");
  cmd->add_option("--plot", args->plot, "Write DIR/track_<maneuver>.png (gnuplot): x, y, v, theta, error vs t");
  cmd->add_option("--physics", args->physics, "Box2D backend parameter key=value (repeatable), as in physics:");
  cmd->add_option("--dt", args->dt, "Physics step, s (default 0.01)");
  cmd->add_flag("--check", args->check, "Exit 1 if a target is missed");
  cmd->add_option("--seed", args->seed, "Seed of the sensor-noise and spread streams (default 1)");
  cmd->add_option("--sweep-mismatch", args->sweep,
                  "Sweep one model mismatch at a time (mass, damping, delay, noise, actuator limit) over every maneuver; "
                  "write DIR/mismatch_sweep.csv and DIR/mismatch_<axis>.png and print the envelope (--physics adds "
                  "to every point)");
  cmd->add_option("--accel-scale", args->accel_scale,
                  "Plan and track with limits.u_max and alpha_max times this (both backends; default 1)");
  cmd->add_option("--seeds", args->seeds, "Noise seeds per sweep point (worst is kept; default 5)")
      ->check(CLI::Range(1, 100));
  cmd->callback([args, &exit_code] { exit_code = do_track(*args); });
}

}  // namespace hw
