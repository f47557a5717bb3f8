#pragma once
/// \file `highways run --snapshot FILE.png --at S`: one PNG of the platform view at a chosen time.
#include <string>

#include "src/sim/simulator.hpp"

namespace hw {

/// Side of snapshot images, pixels.
inline constexpr int kSnapshotSize = 1024;

/// Throws InputError (exit 2) unless `path` is a writable .png and 0 <= at <= duration (at < 0 means the end).
void check_snapshot(const std::string& path, double at, double duration);
/// The snapshot time: `at`, or `duration` when at < 0, s.
double snapshot_time(double at, double duration);
/// Renders the simulator's current state at size x size pixels and writes it to `path` as PNG.
void write_snapshot(const Simulator& sim, const std::string& path, int size = kSnapshotSize);

}  // namespace hw
