#pragma once
/// \file A progress line on stderr for long runs: done/total, rate and ETA, refreshed about once a second.
#include <chrono>
#include <string>

namespace hw {

/// Prints "label done/total unit (pct) rate ETA" to stderr once a run has taken longer than a moment.
class Progress {
 public:
  /// A progress reporter for `total` units named `unit` (e.g. "s" simulated, "runs").
  Progress(std::string label, double total, std::string unit, bool enabled = true);
  /// Reports that `done` units are finished; prints at most about once a second.
  void update(double done);
  /// Clears the line (if one was printed).
  void finish();

 private:
  std::string label_;
  double total_;
  std::string unit_;
  bool enabled_;
  bool tty_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hw
