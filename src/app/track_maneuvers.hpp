#pragma once
/// \file The fixed maneuvers of `highways track`: scripted single-vehicle segments driven on a dynamics backend
/// with the simulator's executor rules (goal per step, arrival when at the target within the backend's
/// tolerances), and the comparison of two such runs (ideal vs Box2D).
#include <string>
#include <vector>

#include "src/core/dynamics.hpp"
#include "src/core/grid.hpp"
#include "src/core/limits.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

/// One scripted segment of a maneuver.
struct ManeuverSegment {
  /// Kind of segment.
  enum class Kind { Translate, Rotate };
  Kind kind = Kind::Translate;  ///< drive a leg or turn in place
  Orient axis = Orient::H;      ///< Translate: axis of travel
  int sign = 1;                 ///< Translate: +1 (E/N) or -1 (W/S)
  Cell target;                  ///< Translate: cell to stop in
  Cell grant;                   ///< Translate: the reservation reaches only this cell until `release_s`
  double release_s = -1.0;      ///< Translate: time the rest of the leg is granted, s (< 0: granted from the start)
  double heading = 0.0;         ///< Rotate: target heading, rad
};

/// A named maneuver: start pose and segments, on a torus.
struct Maneuver {
  std::string name;                       ///< name used by --maneuver
  std::string doc;                        ///< one-line description
  int grid_size = 20;                     ///< torus side, cells
  Cell start;                             ///< start cell
  Orient heading = Orient::H;             ///< start orientation
  std::vector<ManeuverSegment> segments;  ///< executed in order
};

/// The fixed set: one_cell, ten_cells, turn_90, l_route, stop_and_go, late_grant, torus_seam.
const std::vector<Maneuver>& track_maneuvers();

/// One sample of a driven maneuver (after each physics step, and at t = 0).
struct TrackSample {
  double t = 0.0;  ///< time, s
  VehicleState s;  ///< state the backend reported
};

/// A maneuver driven on one backend.
struct TrackTrace {
  std::vector<TrackSample> samples;  ///< every step
  double arrival_s = -1.0;           ///< time the last segment finished, s (-1: never within the time limit)
  double min_margin_cells = 1.0;     ///< SafetyMonitor::min_margin() over the run against the maneuver's cells, cells
  long violations = 0;               ///< I2 + I3 vehicle-steps the monitor counted
};

/// Drives `m` on `dyn` (reset here) with physics step dt, then holds for `settle_s`; at most `limit_s` in all.
/// Every step the safety monitor checks the state against the cells the maneuver holds, as the simulator's
/// reservations would: during a leg every cell from the leg's first through the granted one (`grant` until
/// `release_s`, then `target`), while turning or holding the current cell.
/// `limits` are the backend's (the monitor's I3 brakes at limits.u_max).
TrackTrace drive_maneuver(const Maneuver& m, Dynamics& dyn, double dt, double settle_s = 1.0, double limit_s = 200.0,
                          const Limits& limits = Limits{});

/// Accuracy of one backend against the reference run of the same maneuver.
struct TrackMetrics {
  std::string name;                 ///< maneuver
  double max_pos_err = 0.0;         ///< largest distance between the two positions at the same time, cells
  double max_heading_err_deg = 0.0; ///< largest heading difference, degrees
  double arrival_dt_s = 0.0;        ///< arrival time minus the reference's, s
  double rms_speed_err = 0.0;       ///< RMS over samples of the linear speed difference, cells/s
  double arrival_ref_s = 0.0;       ///< the reference's arrival time, s
  double min_margin_cells = 1.0;    ///< the tested run's smallest safety margin (TrackTrace), cells
  double min_margin_ref_cells = 1.0;///< the reference run's, cells
  long violations = 0;              ///< the tested run's I2 + I3 vehicle-steps
};

/// Compares `test` to `ref` sample by sample (the shorter one is held at its last sample).
TrackMetrics compare_traces(const std::string& name, const Grid& grid, const TrackTrace& ref, const TrackTrace& test);

/// Worst case over maneuvers (name "worst"; arrival_dt_s is the one of largest magnitude).
TrackMetrics worst_of(const std::vector<TrackMetrics>& all);

/// Runs gnuplot on script `gp` (which writes `png` + ".tmp"), removes `gp`, the data file `dat` and gnuplot's log,
/// and moves the image into place; throws std::runtime_error with gnuplot's output when it fails.
void run_gnuplot_script(const std::string& gp, const std::string& dat, const std::string& png);

}  // namespace hw
