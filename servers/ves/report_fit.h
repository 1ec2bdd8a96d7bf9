#pragma once
// The thesis's model of completion time against agent count (Figure 19):
// T(N) = A + T1 * exp(-K * N), fitted by least squares. For a fixed K the
// model is linear in A and T1, so K is searched and A, T1 solved exactly.
#include <vector>

namespace ves::cli {

struct ExponentialFit {
  double a = 0, t1 = 0, k = 0, r2 = 0;
  bool ok = false;  // needs at least 3 points with distinct N
  double operator()(double n) const;
};

ExponentialFit fitExponential(const std::vector<double>& n, const std::vector<double>& t);

}  // namespace ves::cli
