#include "experiments/survival_stats.h"

#include <algorithm>
#include <cmath>

namespace hunt {

KmMedian km_median(const std::vector<TimedRun>& runs) {
  std::vector<TimedRun> r = runs;
  std::sort(r.begin(), r.end(),
            [](const TimedRun& a, const TimedRun& b) { return a.steps < b.steps; });
  const double z = 1.959963984540054;
  KmMedian m;
  double s = 1.0, greenwood = 0.0;  // S(t) and Σ d_i / (n_i (n_i − d_i))
  size_t i = 0;
  while (i < r.size() && !(m.median && m.lo && m.hi)) {
    const double t = r[i].steps;
    const double at_risk = static_cast<double>(r.size() - i);
    double d = 0.0;
    size_t j = i;
    // r[i] always counts: a NaN (which equals nothing, itself included) must not stop the walk.
    for (; j < r.size() && (j == i || r[j].steps == t); ++j) d += r[j].success;
    i = j;
    if (d == 0.0) continue;  // censoring only: S and its variance do not change
    s *= 1.0 - d / at_risk;
    double lo = 0.0, hi = 1.0;  // S = 0: Greenwood's variance is infinite, the band says nothing
    if (s > 0.0) {
      greenwood += d / (at_risk * (at_risk - d));
      // Log-log band: S^exp(±z·se), se of log(−log S) = sqrt(Greenwood sum) / |log S|.
      const double se = std::sqrt(greenwood) / std::fabs(std::log(s));
      lo = std::pow(s, std::exp(z * se));
      hi = std::pow(s, std::exp(-z * se));
    }
    // A product of fractions that is exactly 1/2 (6 of 12 left) may round just above it.
    const double half = 0.5 + 1e-12;
    if (!m.median && s <= half) m.median = t;
    if (!m.lo && lo <= half) m.lo = t;
    if (!m.hi && hi <= half) m.hi = t;
  }
  return m;
}

double restricted_mean_steps(const std::vector<TimedRun>& runs) {
  if (runs.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& r : runs) sum += r.steps;
  return sum / static_cast<double>(runs.size());
}

RmstInterval restricted_mean_interval(const std::vector<TimedRun>& runs) {
  RmstInterval ci;
  if (runs.size() < 2) return ci;
  const double n = static_cast<double>(runs.size());
  const double mean = restricted_mean_steps(runs);
  double ss = 0.0;
  for (const auto& r : runs) ss += (r.steps - mean) * (r.steps - mean);
  const double half = 1.959963984540054 * std::sqrt(ss / (n - 1.0) / n);
  // A mean of steps in [min, max] lies there: the bounds are clipped to the runs' range (so
  // never past max_steps).
  double lo = runs.front().steps, hi = lo;
  for (const auto& r : runs) lo = std::min(lo, r.steps), hi = std::max(hi, r.steps);
  ci.lo = std::max(lo, mean - half);
  ci.hi = std::min(hi, mean + half);
  return ci;
}

}  // namespace hunt
