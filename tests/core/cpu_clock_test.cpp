// CPU-time clocks (src/core/cpu_clock.*): used for plan() times, run and sweep CPU figures and the benchmarks.
#include "src/core/cpu_clock.hpp"

#include <gtest/gtest.h>

namespace hw {

TEST(CpuClock, ThreadCpuTimeAdvancesWithWork) {
  const double t0 = thread_cpu_s();
  const double p0 = process_cpu_s();
  volatile double x = 0;
  for (int i = 0; i < 20000000; ++i) x = x + 1e-9 * i;
  EXPECT_GT(thread_cpu_s(), t0);
  EXPECT_GT(process_cpu_s(), p0);
  EXPECT_GE(process_cpu_s(), thread_cpu_s());  // the process's time includes this thread's
}

}  // namespace hw
