#include "experiments/paired_tests.h"

#include <algorithm>
#include <cmath>

namespace hunt {

double binomial_two_sided_p(long k, long n) {
  if (n <= 0) return 1.0;
  const long m = std::min(k, n - k);
  double tail = 0.0;
  if (n <= 1000) {
    // Σ C(n, i) for i ≤ m, then · 2^(1−n): the binomial coefficients are exact integers in
    // a double while below 2^53 (n up to about 50), so small tests give exact p-values.
    double c = 1.0;
    for (long i = 0; i <= m; ++i) {
      tail += c;
      c = c * static_cast<double>(n - i) / static_cast<double>(i + 1);
    }
    tail = std::ldexp(tail, static_cast<int>(1 - n));
  } else {
    // 2^n overflows: the probabilities in logs (lgamma), C(n, i)/2^n each.
    const double ln2 = std::log(2.0);
    for (long i = 0; i <= m; ++i)
      tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                       n * ln2);
    tail *= 2.0;
  }
  return std::min(1.0, tail);
}

double sign_test_p(long a_better, long b_better) {
  return binomial_two_sided_p(a_better, a_better + b_better);
}

double mcnemar_p(long a_only, long b_only) { return binomial_two_sided_p(a_only, a_only + b_only); }

}  // namespace hunt
