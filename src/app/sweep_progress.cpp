#include "src/app/sweep_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hw {

SweepProgress::SweepProgress(std::string label, int total, int slots, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      partial_(static_cast<std::size_t>(std::max(1, slots)), 0.0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string SweepProgress::format(const std::string& label, double done, int total, double elapsed) {
  constexpr int kWidth = 30;
  const double frac = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
  const int fill = static_cast<int>(std::floor(frac * kWidth));
  std::string bar(static_cast<std::size_t>(fill), '#');
  bar.append(static_cast<std::size_t>(kWidth - fill), '.');
  char eta[32] = "ETA ?";
  if (frac >= 1.0) std::snprintf(eta, sizeof eta, "done");
  else if (frac > 0) std::snprintf(eta, sizeof eta, "ETA %.0f s", elapsed * (1.0 - frac) / frac);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s [%s] %d/%d runs (%3.0f%%)  elapsed %.0f s  %s", label.c_str(), bar.c_str(),
                static_cast<int>(std::floor(done + 1e-9)), total, 100.0 * frac, elapsed, eta);
  return buf;
}

void SweepProgress::partial(int slot, double f) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (slot >= 0 && static_cast<std::size_t>(slot) < partial_.size()) partial_[slot] = std::clamp(f, 0.0, 1.0);
  print_locked(false);
}

void SweepProgress::done(int slot) {
  std::lock_guard<std::mutex> lock(mu_);
  ++done_;
  if (slot >= 0 && static_cast<std::size_t>(slot) < partial_.size()) partial_[slot] = 0.0;
  if (enabled_) print_locked(false);
}

void SweepProgress::print_locked(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && (elapsed < 1.0 || since < (tty_ ? 0.5 : 10.0))) return;
  last_ = now;
  double d = done_;
  for (double p : partial_) d += p;
  const std::string line = format(label_, std::min(d, static_cast<double>(total_)), total_, elapsed);
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", line.c_str(), tty_ ? "  " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void SweepProgress::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (!printed_) return;
  print_locked(true);
  if (tty_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace hw
