#include "src/core/cpu_clock.hpp"

#include <ctime>

namespace hw {
namespace {

double read(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double thread_cpu_s() { return read(CLOCK_THREAD_CPUTIME_ID); }

double process_cpu_s() { return read(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace hw
