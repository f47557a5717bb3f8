#include "src/app/track_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "physics/dynamics_factory.hpp"

namespace hw {
namespace {

constexpr double kSweepLimitS = 60.0;  // a maneuver that has not finished by then counts as never arrived, s

bool noisy(const MismatchAxis& a) {
  return std::find(a.keys.begin(), a.keys.end(), "position_noise") != a.keys.end();
}

}  // namespace

const std::vector<MismatchAxis>& mismatch_axes() {
  static const std::vector<MismatchAxis> axes = {
      {"mass_scale", "mass_scale (body mass / controller model)", {"mass_scale"},
       {1.0, 0.5, 0.75, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0}},
      {"damping", "linear_damping = angular_damping (1/s)", {"linear_damping", "angular_damping"},
       {0.0, 0.25, 0.5, 1.0, 1.5, 2.0}},
      {"delay_steps", "delay_steps (physics steps of 0.01 s)", {"delay_steps"}, {0, 1, 2, 3, 4, 5}},
      {"noise", "position_noise (cells) = heading_noise (rad)", {"position_noise", "heading_noise"},
       {0.0, 0.0025, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05}},
      {"force_limit_scale", "force_limit_scale (actuator / controller saturation)", {"force_limit_scale"},
       {1.0, 0.9, 0.8, 0.7, 0.6, 0.5}},
  };
  return axes;
}

std::vector<MismatchPoint> run_mismatch_sweep(double dt, int seeds, const ParamSet& extra, double accel_scale) {
  std::vector<MismatchPoint> out;
  for (const Maneuver& m : track_maneuvers()) {
    DynamicsDef def;
    def.grid = Grid(m.grid_size, true);
    def.dt = dt;
    def.limits.u_max *= accel_scale;
    def.limits.alpha_max *= accel_scale;
    auto ideal = make_dynamics("ideal", def, ParamSet{});
    const TrackTrace ti = drive_maneuver(m, *ideal, dt, 1.0, kSweepLimitS, def.limits);
    for (const MismatchAxis& a : mismatch_axes()) {
      for (double v : a.values) {
        ParamSet p = extra;
        p.file = "--sweep-mismatch";
        for (const std::string& k : a.keys) p.values[k] = {v, 0, 0};
        MismatchPoint pt{a.name, v, {}};
        const int n = noisy(a) || !extra.values.empty() ? std::max(seeds, 1) : 1;
        for (int s = 1; s <= n; ++s) {
          def.seed = static_cast<std::uint64_t>(s);
          auto box = make_dynamics("box2d", def, p, "--sweep-mismatch");
          const TrackMetrics r = compare_traces(m.name, def.grid, ti, drive_maneuver(m, *box, dt, 1.0, kSweepLimitS, def.limits));
          if (s == 1) {
            pt.metrics = r;
            continue;
          }
          TrackMetrics& w = pt.metrics;
          w.max_pos_err = std::max(w.max_pos_err, r.max_pos_err);
          w.max_heading_err_deg = std::max(w.max_heading_err_deg, r.max_heading_err_deg);
          if (std::abs(r.arrival_dt_s) > std::abs(w.arrival_dt_s)) w.arrival_dt_s = r.arrival_dt_s;
          w.rms_speed_err = std::max(w.rms_speed_err, r.rms_speed_err);
          w.min_margin_cells = std::min(w.min_margin_cells, r.min_margin_cells);
          w.violations = std::max(w.violations, r.violations);
        }
        out.push_back(pt);
      }
    }
  }
  return out;
}

std::string mismatch_envelope(const std::vector<MismatchPoint>& points) {
  std::ostringstream os;
  for (const MismatchAxis& a : mismatch_axes()) {
    // Worst margin over the maneuvers per value, in the axis order (nominal first, then away from it).
    std::map<double, double> worst;
    for (const MismatchPoint& p : points) {
      if (p.axis != a.name) continue;
      // A maneuver that never finished counts as outside the envelope (margin -1): it is still oscillating.
      const double m = std::isfinite(p.metrics.arrival_dt_s) ? p.metrics.min_margin_cells : -1.0;
      auto [it, fresh] = worst.emplace(p.value, m);
      if (!fresh) it->second = std::min(it->second, m);
    }
    const double nominal = a.values.front();
    double lo = nominal, hi = nominal;  // the contiguous range around nominal with a positive margin
    for (auto it = worst.find(nominal); it != worst.end() && it->second > 0.0; ++it) hi = it->first;
    for (auto it = std::make_reverse_iterator(std::next(worst.find(nominal))); it != worst.rend() && it->second > 0.0;
         ++it)
      lo = it->first;
    char line[256];
    std::snprintf(line, sizeof line, "%-18s every maneuver arrives with margin > 0 for %g .. %g (worst margin there %.4f)\n",
                  a.name.c_str(), lo, hi, [&] {
                    double w = 1.0;
                    for (const auto& [v, m] : worst)
                      if (v >= lo && v <= hi) w = std::min(w, m);
                    return w;
                  }());
    os << line;
  }
  return os.str();
}

void write_mismatch_sweep(const std::string& dir, const std::vector<MismatchPoint>& points) {
  namespace fs = std::filesystem;
  {
    std::ofstream csv(fs::path(dir) / "mismatch_sweep.csv");
    csv << "axis,value,maneuver,max_pos_err,max_heading_err_deg,arrival_dt_s,rms_speed_err,min_margin_cells,"
           "violations\n";
    for (const MismatchPoint& p : points) {
      const TrackMetrics& m = p.metrics;
      char line[320];
      std::snprintf(line, sizeof line, "%s,%g,%s,%.6e,%.6e,%s,%.6e,%.6f,%ld\n", p.axis.c_str(), p.value,
                    m.name.c_str(), m.max_pos_err, m.max_heading_err_deg,
                    std::isfinite(m.arrival_dt_s) ? std::to_string(m.arrival_dt_s).c_str() : "", m.rms_speed_err,
                    m.min_margin_cells, m.violations);
      csv << line;
    }
    if (!csv) throw std::runtime_error("cannot write " + (fs::path(dir) / "mismatch_sweep.csv").string());
  }
  std::vector<std::string> maneuvers;
  std::string names;  // gnuplot word list
  for (const Maneuver& m : track_maneuvers()) {
    maneuvers.push_back(m.name);
    names += (names.empty() ? "" : " ") + m.name;
  }
  for (const MismatchAxis& a : mismatch_axes()) {
    const fs::path dat = fs::path(dir) / ("mismatch_" + a.name + ".dat.tmp");
    const fs::path gp = fs::path(dir) / ("mismatch_" + a.name + ".gp.tmp");
    const fs::path png = fs::path(dir) / ("mismatch_" + a.name + ".png");
    {
      std::ofstream out(dat);
      for (const std::string& name : maneuvers) {  // one gnuplot data block per maneuver, values ascending
        std::vector<const MismatchPoint*> rows;
        for (const MismatchPoint& p : points)
          if (p.axis == a.name && p.metrics.name == name) rows.push_back(&p);
        std::sort(rows.begin(), rows.end(), [](auto* x, auto* y) { return x->value < y->value; });
        out << "# " << name << "\n";
        for (const MismatchPoint* p : rows)
          out << p->value << " " << std::max(p->metrics.max_pos_err, 1e-7) << " " << p->metrics.min_margin_cells << "\n";
        out << "\n\n";
      }
    }
    {
      std::ofstream g(gp);
      g << "set terminal pngcairo size 1200,500 font 'sans,10' noenhanced\n"
        << "set output '" << png.string() << ".tmp'\n"
        << "set multiplot layout 1,2 title 'track under model mismatch: " << a.name
        << " varied, everything else nominal (box2d vs ideal, default gains and force_margin)'\n"
        << "set grid\nset key outside bottom center horizontal\nset xlabel '" << a.label << "'\n"
        << "set logscale y\nset format y '%.0e'\nset ylabel 'cells'\nset title 'worst position error'\n"
        << "plot for [k=0:" << maneuvers.size() - 1 << "] '" << dat.string()
        << "' index k u 1:2 w lp pt 7 ps 0.6 t word('" << names << "', k + 1)\n"
        << "unset logscale y\nset format y '%.2f'\nset title 'smallest safety margin (I2/I3 hold while > 0)'\n"
        << "set arrow from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb 'red'\n"
        << "plot for [k=0:" << maneuvers.size() - 1 << "] '" << dat.string()
        << "' index k u 1:3 w lp pt 7 ps 0.6 t word('" << names << "', k + 1)\n"
        << "unset multiplot\n";
    }
    run_gnuplot_script(gp.string(), dat.string(), png.string());
  }
}

}  // namespace hw
