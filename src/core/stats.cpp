#include "src/core/stats.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Continued fraction of the regularized incomplete beta function (modified Lentz).
double beta_cf(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return h;
}

/// Regularized incomplete beta function I_x(a, b), 0 <= x <= 1.
double inc_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(ln_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_cf(a, b, x) / a;
  return 1.0 - front * beta_cf(b, a, 1.0 - x) / b;
}

/// P(T <= t) for Student's t with `dof` degrees of freedom.
double t_cdf(double t, int dof) {
  const double nu = dof;
  const double tail = 0.5 * inc_beta(0.5 * nu, 0.5, nu / (nu + t * t));  // P(T > |t|)
  return t >= 0 ? 1.0 - tail : tail;
}

}  // namespace

double t_quantile(double p, int dof) {
  if (dof < 1 || !(p > 0.0 && p < 1.0)) return kNaN;
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -t_quantile(1.0 - p, dof);
  // P(T <= t) grows with t: bracket, then bisect to double precision.
  double lo = 0.0, hi = 1.0;
  while (t_cdf(hi, dof) < p && hi < 1e12) hi *= 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-13 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (t_cdf(mid, dof) < p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double t95(int n) { return n < 2 ? kNaN : t_quantile(0.975, n - 1); }

MeanCi mean_ci95(const std::vector<double>& xs) {
  MeanCi r;
  double sum = 0.0;
  for (double x : xs) {
    if (std::isnan(x)) continue;
    sum += x;
    ++r.n;
  }
  if (r.n == 0) {
    r.mean = r.half = kNaN;
    return r;
  }
  r.mean = sum / r.n;
  double ss = 0.0;
  for (double x : xs)
    if (!std::isnan(x)) ss += (x - r.mean) * (x - r.mean);
  r.sd = r.n > 1 ? std::sqrt(ss / (r.n - 1)) : 0.0;
  r.half = r.n > 1 ? t95(r.n) * r.sd / std::sqrt(static_cast<double>(r.n)) : kNaN;
  return r;
}

MeanCi paired_diff_ci95(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_diff_ci95: samples of different sizes");
  std::vector<double> d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(a[k]) || std::isnan(b[k])) continue;
    d.push_back(a[k] - b[k]);
  }
  return mean_ci95(d);
}

LineFit least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("least_squares: x and y of different sizes");
  if (x.size() < 2) throw std::invalid_argument("least_squares: needs at least two points");
  LineFit f;
  f.n = static_cast<int>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= f.n;
  my /= f.n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("least_squares: all x values are equal");
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double sse = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double e = y[k] - (f.intercept + f.slope * x[k]);
    sse += e * e;
  }
  f.r2 = syy > 0.0 ? 1.0 - sse / syy : 1.0;
  if (f.n >= 3) {
    f.slope_se = std::sqrt(sse / (f.n - 2) / sxx);
    f.slope_half = t_quantile(0.975, f.n - 2) * f.slope_se;
  } else {
    f.slope_se = f.slope_half = kNaN;
  }
  return f;
}

LineFit loglog_fit(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("loglog_fit: x and y of different sizes");
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(x[k] > 0.0) || !(y[k] > 0.0)) throw std::invalid_argument("loglog_fit: values must be positive");
    lx.push_back(std::log(x[k]));
    ly.push_back(std::log(y[k]));
  }
  return least_squares(lx, ly);
}

}  // namespace hw
