// aggregate.csv: the statistics of each grid point's episodes, written by `hunt batch`
// and rewritten by `hunt stats` from results.csv.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/results_table.h"
#include "experiments/survival_stats.h"

namespace hunt {

struct PointAggregate {
  size_t point = 0;
  std::vector<std::string> keys;  // the swept values
  long runs = 0, captured = 0, goal = 0, timeout = 0, escaped = 0;
  std::vector<double> success_steps, wall;
  std::vector<TimedRun> timed;   // every run, censored unless it succeeded
  std::optional<long> distinct;  // different fingerprints; absent without that column
  // Runs whose evader no robot ever saw (first_seen empty); absent without that column.
  std::optional<long> never_found;
};

std::vector<PointAggregate> aggregate_points(const ResultsTable& t);

// The aggregate.csv text: point, the keys, runs … mean_wall_seconds, then distinct,
// km_median_steps, km_median_ci95_low/high, rmst_steps, rmst_ci95_low/high, never_found and
// never_found_share.
std::string aggregate_table_csv(const ResultsTable& t, const std::vector<PointAggregate>& points);

// One line per grid point whose seeds gave fewer distinct episodes than runs (the seed
// does not reach the dynamics there, so the runs are replicates of one episode):
// "team.strategy=bcsla, evader.pose[0]=3: 20 seeds gave 1 distinct episode".
std::vector<std::string> collapse_warnings(const ResultsTable& t,
                                           const std::vector<PointAggregate>& points);
std::vector<std::string> collapse_warnings(const std::string& results_csv);

}  // namespace hunt
