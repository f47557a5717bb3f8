#pragma once
/// \file The run JSON: one object per run with the fields documented in docs/cli.md ("Output: run JSON").
#include <nlohmann/json.hpp>
#include <string>

#include "src/sim/simulator.hpp"

namespace hw {

/// The run JSON for a finished (or stopped) simulation; wall_time_s is the measured wall time, s.
nlohmann::json run_json(const Simulator& sim, double wall_time_s);

/// Writes text to `path` atomically (temporary file, then rename); throws std::runtime_error on failure.
void write_file_atomic(const std::string& path, const std::string& text);

/// Throws InputError (exit 2) if a file cannot be created at `path` (checked before a run starts).
void check_writable(const std::string& path, const std::string& flag);

}  // namespace hw
