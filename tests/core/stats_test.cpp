// Student-t intervals, paired differences and least-squares fits against values from statistical tables and
// hand computation (statistics.md: t(0.975, n-1) = 4.30 for n = 3, 2.78 for n = 5, 2.26 for n = 10).
#include "src/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hw {
namespace {

TEST(Stats, StudentTQuantilesMatchTables) {
  EXPECT_NEAR(t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 2), 4.3026527, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 4), 2.7764451, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 30), 2.0422725, 1e-6);
  EXPECT_NEAR(t_quantile(0.95, 10), 1.8124611, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 100000), 1.959986, 1e-4);  // tends to the normal quantile
  EXPECT_NEAR(t_quantile(0.025, 4), -2.7764451, 1e-6);     // symmetric
  EXPECT_EQ(t_quantile(0.5, 7), 0.0);
  EXPECT_TRUE(std::isnan(t_quantile(0.975, 0)));
  EXPECT_TRUE(std::isnan(t_quantile(1.0, 3)));
  EXPECT_NEAR(t95(5), 2.7764451, 1e-6);
  EXPECT_TRUE(std::isnan(t95(1)));
}

TEST(Stats, MeanIntervalIsTTimesStandardError) {
  const MeanCi m = mean_ci95({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(m.half, 2.7764451 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
  EXPECT_NEAR(m.lo(), 3.0 - m.half, 1e-12);
  EXPECT_TRUE(m.excludes_zero());
  // NaN samples are skipped, one sample has no interval.
  const MeanCi one = mean_ci95({NAN, 0.7});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.7);
  EXPECT_TRUE(std::isnan(one.half));
  EXPECT_FALSE(one.excludes_zero());
  EXPECT_FALSE(mean_ci95({-1, 1, -2, 2}).excludes_zero());
}

TEST(Stats, PairedDifferencesAreTighterThanSeparateIntervals) {
  // Seeds shift both samples together; b is a + 0.1 with a little noise.
  const std::vector<double> a = {0.50, 0.60, 0.55, 0.70, 0.65};
  const std::vector<double> b = {0.61, 0.69, 0.66, 0.80, 0.74};
  const MeanCi d = paired_diff_ci95(b, a);
  EXPECT_EQ(d.n, 5);
  // differences 0.11 0.09 0.11 0.10 0.09: mean 0.10, squared deviations sum to 0.0004, sd = 0.01
  EXPECT_NEAR(d.mean, 0.10, 1e-12);
  EXPECT_NEAR(d.sd, 0.01, 1e-12);
  EXPECT_NEAR(d.half, 2.7764451 * 0.01 / std::sqrt(5.0), 1e-8);
  EXPECT_TRUE(d.excludes_zero());
  // The two separate intervals overlap: only the paired comparison sees the difference.
  EXPECT_LT(mean_ci95(a).hi(), mean_ci95(b).hi());
  EXPECT_GT(mean_ci95(a).hi(), mean_ci95(b).lo());
  // Pairs with a NaN are dropped, mismatched sizes rejected.
  EXPECT_EQ(paired_diff_ci95({1, NAN, 3}, {0, 1, 1}).n, 2);
  EXPECT_THROW(paired_diff_ci95({1, 2}, {1}), std::invalid_argument);
}

TEST(Stats, LeastSquaresSlopeAndInterval) {
  const LineFit f = least_squares({1, 2, 3, 4, 5}, {2.1, 3.9, 6.2, 7.8, 10.1});
  EXPECT_EQ(f.n, 5);
  EXPECT_NEAR(f.slope, 1.99, 1e-12);
  EXPECT_NEAR(f.intercept, 0.05, 1e-12);
  EXPECT_NEAR(f.slope_se, 0.0597215762, 1e-9);
  EXPECT_NEAR(f.slope_half, 0.1900607096, 1e-7);  // t(0.975, 3) = 3.182446
  EXPECT_GT(f.r2, 0.99);
  const LineFit exact = least_squares({0, 1, 2}, {1, 3, 5});
  EXPECT_NEAR(exact.slope, 2.0, 1e-12);
  EXPECT_NEAR(exact.slope_se, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(least_squares({0, 1}, {0, 1}).slope_se));
  EXPECT_THROW(least_squares({1, 1, 1}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(least_squares({1}, {1}), std::invalid_argument);
}

TEST(Stats, LogLogFitRecoversTheExponent) {
  // y = 3 x^1.5 times noise factors 1.05 0.97 1.02 0.99 1.01
  const LineFit f = loglog_fit({20, 40, 80, 160, 320},
                               {281.74456516497355, 736.1782392871986, 2189.5577635677946, 6010.857376448055,
                                17344.732087870372});
  EXPECT_NEAR(f.slope, 1.4917375708, 1e-8);
  EXPECT_NEAR(f.slope_se, 0.0150923205, 1e-8);
  EXPECT_NEAR(f.slope_half, 0.0480304997, 1e-7);
  EXPECT_NEAR(std::exp(f.intercept), 3.0, 0.2);
  EXPECT_THROW(loglog_fit({1, 2}, {1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace hw
