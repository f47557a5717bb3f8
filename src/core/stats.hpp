#pragma once
/// \file Small-sample statistics for results tables: Student-t intervals of a mean, paired differences, and the
/// least-squares line (with its slope interval) used for log-log scaling exponents. See /work/shared/statistics.md.
#include <vector>

namespace hw {

/// Quantile of Student's t distribution with `dof` degrees of freedom: the t with P(T <= t) = p (0 < p < 1).
/// Returns NaN for dof < 1 or p outside (0, 1).
double t_quantile(double p, int dof);

/// Two-sided 95 % t factor t(0.975, n - 1) for n samples (NaN when n < 2).
double t95(int n);

/// Mean of a sample with its 95 % confidence half-width.
struct MeanCi {
  int n = 0;            ///< number of samples (NaN samples are skipped)
  double mean = 0.0;    ///< sample mean (NaN when n = 0)
  double sd = 0.0;      ///< sample standard deviation, n - 1 in the denominator (0 when n < 2)
  double half = 0.0;    ///< 95 % half-width t(0.975, n - 1) * sd / sqrt(n) (NaN when n < 2)
  /// Lower end of the interval.
  double lo() const { return mean - half; }
  /// Upper end of the interval.
  double hi() const { return mean + half; }
  /// True when the interval lies wholly above or wholly below 0 (false when it is undefined).
  bool excludes_zero() const { return n >= 2 && (lo() > 0.0 || hi() < 0.0); }
};

/// Mean and t-based 95 % interval of `xs`, skipping NaN entries.
MeanCi mean_ci95(const std::vector<double>& xs);

/// Paired comparison: mean and 95 % interval of the differences a[k] - b[k] (pairs with a NaN are skipped).
/// Throws std::invalid_argument when the sizes differ.
MeanCi paired_diff_ci95(const std::vector<double>& a, const std::vector<double>& b);

/// A least-squares line y = intercept + slope * x.
struct LineFit {
  int n = 0;                 ///< points used
  double slope = 0.0;        ///< least-squares slope
  double intercept = 0.0;    ///< least-squares intercept
  double slope_se = 0.0;     ///< standard error of the slope (NaN when n < 3)
  double slope_half = 0.0;   ///< 95 % half-width of the slope, t(0.975, n - 2) * slope_se (NaN when n < 3)
  double r2 = 0.0;           ///< coefficient of determination
};

/// Ordinary least squares of y on x. Throws std::invalid_argument when the sizes differ, n < 2 or all x are equal.
LineFit least_squares(const std::vector<double>& x, const std::vector<double>& y);

/// Least squares of log(y) on log(x): the slope is the scaling exponent of y ~ x^slope. Throws
/// std::invalid_argument as least_squares does, or when a value is not positive.
LineFit loglog_fit(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hw
