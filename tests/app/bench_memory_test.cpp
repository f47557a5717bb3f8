// Process memory figures used by `highways bench`.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "src/app/bench_memory.hpp"

namespace hw {

TEST(BenchMemory, PeakFollowsATouchedAllocationAndCanBeReset) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine make peak-RSS figures meaningless";
#endif
  if (!reset_peak_rss()) GTEST_SKIP() << "/proc/self/clear_refs not writable";
  const double before = peak_rss_mib();
  EXPECT_GT(before, 0.0);
  {
    const std::size_t n = 64u << 20;  // 64 MiB, touched so it is resident
    std::unique_ptr<char[]> big(new char[n]);
    std::memset(big.get(), 1, n);
    EXPECT_GT(peak_rss_mib(), before + 50.0);
    EXPECT_GT(static_cast<unsigned char>(big[n - 1]), 0);
  }
  ASSERT_TRUE(reset_peak_rss());
  EXPECT_LT(peak_rss_mib(), before + 50.0);  // the freed block is no longer resident
}

}  // namespace hw
