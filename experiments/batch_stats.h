// Per-grid-point statistics for aggregate.csv.
#pragma once

#include <vector>

namespace hunt {

struct Interval95 {
  double lo = 0.0, hi = 0.0;
};

// Wilson score interval for k successes in n trials at 95% (z = 1.959964).
Interval95 wilson_interval(long k, long n);
double mean_of(const std::vector<double>& v);
// Median (mean of the two middle values when the count is even).
double median_of(std::vector<double> v);
// Nearest-rank percentile: the ceil(q·n)-th smallest value, q in (0, 1].
double percentile_of(std::vector<double> v, double q);

}  // namespace hunt
