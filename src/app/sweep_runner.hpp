#pragma once
/// \file Runs many scenarios on a pool of threads in one process; each run builds its own Simulator.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/scenario.hpp"

namespace hw {

/// One run to execute: a scenario file with overrides, optionally writing its run JSON.
struct RunJob {
  std::string scenario;             ///< scenario file
  std::vector<Override> overrides;  ///< applied in order
  std::string json_out;             ///< if not empty: write the run JSON here (atomically)
};

/// The outcome of one run.
struct RunOutcome {
  bool ok = false;       ///< the run finished
  nlohmann::json json;   ///< the run JSON (when ok)
  std::string error;     ///< what went wrong (when not ok)
};

/// Default number of worker threads: the number of cores (at least 1).
int default_jobs();

/// Runs every job on `threads` threads (results in job order); a progress bar labelled `label` goes to stderr
/// unless `progress` is false. A failing run is reported in its outcome; the others go on.
std::vector<RunOutcome> run_jobs(const std::vector<RunJob>& jobs, int threads, const std::string& label,
                                 bool progress);

}  // namespace hw
