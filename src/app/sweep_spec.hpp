#pragma once
/// \file Sweep files: a base scenario and axes of values; every combination of the axes is one run.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "src/core/scenario.hpp"

namespace hw {

/// One swept key with its values (YAML text), in file order.
struct SweepAxis {
  std::string key;                  ///< run option (planner, vehicles, seed, duration, dynamics) or dotted key
  std::vector<std::string> values;  ///< values as YAML text
  int line = 0;                     ///< where the axis was written (1-based)
  int col = 0;                      ///< column of the axis
};

/// `by: {KEY: FILE}`: per-value overrides for one swept key (e.g. parameters tuned per fleet size). FILE maps each
/// value of KEY to a fragment of scenario keys, applied after `set:` and before the swept values.
struct ByKey {
  std::string key;                                           ///< swept key the entries are indexed by
  std::string file;                                          ///< the fragment file, resolved
  std::map<std::string, std::vector<Override>> entries;      ///< value (YAML text) -> overrides
  int line = 0;                                              ///< where `by.KEY` was written (1-based)
  int col = 0;                                               ///< its column
};

/// What the plots show (CSV column names).
struct PlotSpec {
  std::string x = "vehicles";              ///< x axis column
  std::vector<std::string> y = {"avg_speed"};  ///< one PNG per column
  std::vector<std::string> series;         ///< columns that tell the lines apart (empty: derived, see docs/experiments.md)
};

/// A parsed sweep file.
struct SweepSpec {
  std::string file;                 ///< the sweep file
  std::string base;                 ///< base scenario, resolved (relative to the sweep file's folder)
  std::vector<Override> fixed;      ///< `set:` overrides applied to every run (before the swept ones)
  std::vector<SweepAxis> axes;      ///< swept keys
  std::vector<ByKey> by;            ///< per-value overrides of swept keys
  PlotSpec plot;                    ///< plot settings
};

/// One run of a sweep.
struct SweepRun {
  int id = 0;                                               ///< 1-based run number
  std::vector<std::pair<std::string, std::string>> values;  ///< swept key -> value, in axis order
  std::vector<Override> overrides;                          ///< every override to apply to the base scenario
};

/// Override key a swept key stands for (run options map to scenario keys, e.g. vehicles -> vehicles.count).
std::string sweep_override_key(const std::string& key);

/// Parses a sweep file given as text (`name` is used in messages); throws InputError.
SweepSpec parse_sweep(const std::string& yaml, const std::string& name);

/// Loads a sweep file; throws InputError.
SweepSpec load_sweep(const std::string& path);

/// The overrides a YAML fragment file stands for (nested maps become dotted keys); throws InputError.
std::vector<Override> fragment_overrides(const std::string& path);

/// Every combination of the axes (the last axis varies fastest), numbered from 1. Throws InputError when a `by:`
/// file has no entry for a value of its key.
std::vector<SweepRun> expand_sweep(const SweepSpec& spec);

/// Loads the scenario of every run and builds its simulator once, so that bad values fail before any run starts;
/// errors are reported at the sweep file's axis that produced them. Throws InputError.
void validate_sweep(const SweepSpec& spec, const std::vector<SweepRun>& runs);

/// Quotes `s` for a POSIX shell (single quotes).
std::string shell_quote(const std::string& s);

/// The self-contained `highways run` command line of one run, writing its JSON to `json_path`.
std::string run_command_line(const std::string& exe, const SweepSpec& spec, const SweepRun& run,
                             const std::string& json_path);

}  // namespace hw
