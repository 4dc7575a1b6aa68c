// Time-to-success statistics of a grid point's episodes when some runs never succeed: a
// run that times out or escapes is right-censored at its steps, not dropped, so slow
// strategies are not flattered by averaging only their successes.
#pragma once

#include <optional>
#include <vector>

namespace hunt {

// One episode: its steps, and whether it ended in success (captured or goal_reached) or
// was censored there (timeout, escaped, anything else).
struct TimedRun {
  double steps = 0.0;
  bool success = false;
};

// The Kaplan–Meier median with its 95% interval; a value is absent when the curve (or the
// band) never comes down to 0.5 within the data.
struct KmMedian {
  std::optional<double> median, lo, hi;
};

// Kaplan–Meier product-limit estimate S(t) = Π_{t_i ≤ t} (1 − d_i/n_i) (runs censored at t_i
// still count as at risk at t_i); median = smallest t with S(t) ≤ 0.5. The interval is
// Brookmeyer–Crowley: the times where the pointwise 95% band of S crosses 0.5, the band
// from Greenwood's variance on the log(−log S) scale.
KmMedian km_median(const std::vector<TimedRun>& runs);

// Restricted mean time to success: the mean of every run's steps, a censored run counted at
// the steps it was censored at, so the mean is restricted to max_steps when the runs are
// censored by the step cap. 0 for no runs.
double restricted_mean_steps(const std::vector<TimedRun>& runs);

// A 95% interval for that restricted mean: mean ± z·s/√n (the normal approximation; s the
// sample standard deviation of the runs' steps), clipped to the runs' smallest and largest
// steps (a mean cannot leave them, so the bounds never pass max_steps). Every run's restricted
// steps are observed when no run is censored before the cap. Absent for fewer than two runs.
struct RmstInterval {
  std::optional<double> lo, hi;
};
RmstInterval restricted_mean_interval(const std::vector<TimedRun>& runs);

}  // namespace hunt
