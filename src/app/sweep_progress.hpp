#pragma once
/// \file A progress bar for many runs on stderr: bar, done/total, elapsed and ETA; safe to call from threads.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

namespace hw {

/// "[#####.....] 12/40 runs (30%) elapsed 12 s ETA 28 s", refreshed at most once a second (every 10 s in logs).
class SweepProgress {
 public:
  /// A bar for `total` runs executed by `slots` workers; disabled prints nothing.
  SweepProgress(std::string label, int total, int slots, bool enabled = true);
  /// Worker `slot` has finished fraction `f` (0..1) of its current run.
  void partial(int slot, double f);
  /// Worker `slot` has finished its run.
  void done(int slot);
  /// Prints the final line (when anything was printed) and ends it.
  void finish();
  /// The text of the bar for `done` of `total` runs after `elapsed` s (ETA extrapolated linearly), for tests.
  static std::string format(const std::string& label, double done, int total, double elapsed);

 private:
  void print_locked(bool force);
  std::mutex mu_;
  std::string label_;
  int total_;
  bool enabled_;
  bool tty_;
  bool printed_ = false;
  int done_ = 0;
  std::vector<double> partial_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hw
