#include "report_fit.h"

#include <cmath>
#include <limits>
#include <set>

namespace ves::cli {
namespace {

struct Trial {
  double a, t1, sse;
};

// Best A and T1 for this K: ordinary least squares on the basis (1, e^{-KN}).
Trial solve(const std::vector<double>& n, const std::vector<double>& t, double k) {
  double s1 = 0, se = 0, see = 0, st = 0, set = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double e = std::exp(-k * n[i]);
    s1 += 1;
    se += e;
    see += e * e;
    st += t[i];
    set += e * t[i];
  }
  const double det = s1 * see - se * se;
  if (std::fabs(det) < 1e-300) return {0, 0, std::numeric_limits<double>::infinity()};
  const double a = (see * st - se * set) / det;
  const double t1 = (s1 * set - se * st) / det;
  double sse = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double r = t[i] - (a + t1 * std::exp(-k * n[i]));
    sse += r * r;
  }
  return {a, t1, sse};
}

}  // namespace

double ExponentialFit::operator()(double n) const { return a + t1 * std::exp(-k * n); }

ExponentialFit fitExponential(const std::vector<double>& n, const std::vector<double>& t) {
  ExponentialFit f;
  if (n.size() != t.size() || std::set<double>(n.begin(), n.end()).size() < 3) return f;
  // Coarse log grid over K, then golden-section search around the best.
  double bestK = 0, bestSse = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 600; ++i) {
    const double k = 1e-4 * std::pow(10.0, 5.0 * i / 600.0);  // 1e-4 .. 10
    const double sse = solve(n, t, k).sse;
    if (sse < bestSse) {
      bestSse = sse;
      bestK = k;
    }
  }
  double lo = bestK / 1.02, hi = bestK * 1.02;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (solve(n, t, x1).sse < solve(n, t, x2).sse) hi = x2;
    else lo = x1;
  }
  f.k = (lo + hi) / 2;
  const Trial best = solve(n, t, f.k);
  f.a = best.a;
  f.t1 = best.t1;
  double mean = 0;
  for (double v : t) mean += v;
  mean /= static_cast<double>(t.size());
  double sst = 0;
  for (double v : t) sst += (v - mean) * (v - mean);
  f.r2 = sst > 0 ? 1 - best.sse / sst : 1;
  f.ok = std::isfinite(best.sse);
  return f;
}

}  // namespace ves::cli
