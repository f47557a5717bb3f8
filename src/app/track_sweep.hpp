#pragma once
/// \file `highways track --sweep-mismatch`: every maneuver of `track` on Box2D against the ideal run, with one model
/// mismatch varied at a time (mass, damping, delay, noise, actuator limit) and the rest nominal; per point the worst
/// tracking error and the smallest safety margin over the maneuvers, a CSV, plots and the envelope.
#include <string>
#include <vector>

#include "src/app/track_maneuvers.hpp"
#include "src/core/param_set.hpp"

namespace hw {

/// One axis of the sweep: the values and the `physics:` keys they set (all to the same value).
struct MismatchAxis {
  std::string name;               ///< axis name (file names, CSV)
  std::string label;              ///< axis label with unit
  std::vector<std::string> keys;  ///< physics keys set to the value
  std::vector<double> values;     ///< swept values (the first is nominal)
};

/// The fixed axes: mass_scale 0.5-3, damping 0-2 /s (linear and angular), delay 0-5 steps, noise 0-0.05 (cells and
/// rad), force_limit_scale 0.5-1.
const std::vector<MismatchAxis>& mismatch_axes();

/// One point: one maneuver at one value of one axis (the worst over the noise seeds).
struct MismatchPoint {
  std::string axis;      ///< axis name
  double value = 0.0;    ///< the axis value
  TrackMetrics metrics;  ///< Box2D against ideal (min_margin_cells, max_pos_err, ...)
};

/// Runs the sweep with physics step dt; noisy points take the worst of `seeds` seeds (1..seeds). `extra` adds to
/// every point's physics parameters (e.g. a fixed delay while mass is swept); `accel_scale` scales limits.u_max and
/// alpha_max of both backends.
std::vector<MismatchPoint> run_mismatch_sweep(double dt, int seeds, const ParamSet& extra = {}, double accel_scale = 1.0);

/// For each axis the range around nominal in which every maneuver arrived and kept a positive margin (the
/// envelope), as text.
std::string mismatch_envelope(const std::vector<MismatchPoint>& points);

/// Writes DIR/mismatch_sweep.csv and DIR/mismatch_<axis>.png (gnuplot: worst position error and smallest margin
/// against the value, one line per maneuver); throws std::runtime_error if gnuplot fails.
void write_mismatch_sweep(const std::string& dir, const std::vector<MismatchPoint>& points);

}  // namespace hw
