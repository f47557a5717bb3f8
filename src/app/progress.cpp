#include "src/app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace hw {

Progress::Progress(std::string label, double total, std::string unit, bool enabled)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  // Quiet for short runs; on a terminal refresh every second, in logs every 10 s.
  if (elapsed < 2.0 || since < (tty_ ? 1.0 : 10.0)) return;
  last_ = now;
  const double frac = total_ > 0 ? done / total_ : 0.0;
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "%s%s %.1f/%.1f %s (%3.0f%%)  elapsed %.0f s  ETA %.0f s%s", tty_ ? "\r" : "", label_.c_str(),
               done, total_, unit_.c_str(), 100.0 * frac, elapsed, eta, tty_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (printed_ && tty_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace hw
