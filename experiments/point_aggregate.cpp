#include "experiments/point_aggregate.h"

#include <map>
#include <set>

#include "experiments/batch.h"
#include "experiments/batch_stats.h"
#include "engine/number_format.h"

namespace hunt {

std::vector<PointAggregate> aggregate_points(const ResultsTable& t) {
  std::map<size_t, PointAggregate> acc;
  std::map<size_t, std::set<std::string>> fingerprints;
  for (const auto& e : t.episodes) {
    PointAggregate& a = acc[e.point];
    if (a.runs == 0) {
      a.point = e.point;
      a.keys = e.keys;
    }
    ++a.runs;
    const bool success = is_success(e.outcome);
    a.captured += e.outcome == "captured";
    a.goal += e.outcome == "goal_reached";
    a.timeout += e.outcome == "timeout";
    a.escaped += e.outcome == "escaped";
    if (success) a.success_steps.push_back(e.steps);
    if (e.wall_seconds) a.wall.push_back(*e.wall_seconds);
    a.timed.push_back({e.steps, success});
    if (t.has_fingerprint) fingerprints[e.point].insert(e.fingerprint);
    if (t.has_first_seen) a.never_found = a.never_found.value_or(0) + (e.first_seen ? 0 : 1);
  }
  std::vector<PointAggregate> out;
  for (auto& [point, a] : acc) {
    if (t.has_fingerprint) a.distinct = static_cast<long>(fingerprints[point].size());
    out.push_back(std::move(a));
  }
  return out;
}

std::string aggregate_table_csv(const ResultsTable& t, const std::vector<PointAggregate>& points) {
  auto opt = [](const std::optional<double>& v) { return v ? fmt_double(*v) : std::string(); };
  std::string out = "point";
  for (const auto& k : t.key_names) out += "," + csv_field(k);
  out +=
      ",runs,captured,goal_reached,timeout,escaped,capture_rate,capture_ci95_low,capture_ci95_high,"
      "success_rate,mean_steps,median_steps,p90_steps,mean_wall_seconds,"
      "distinct,km_median_steps,km_median_ci95_low,km_median_ci95_high,rmst_steps,"
      "rmst_ci95_low,rmst_ci95_high,never_found,never_found_share\n";
  for (const auto& a : points) {
    out += std::to_string(a.point);
    for (const auto& k : a.keys) out += "," + csv_field(k);
    const Interval95 ci = wilson_interval(a.captured, a.runs);
    out += "," + std::to_string(a.runs) + "," + std::to_string(a.captured) + "," +
           std::to_string(a.goal) + "," + std::to_string(a.timeout) + "," +
           std::to_string(a.escaped) + "," + fmt_double(static_cast<double>(a.captured) / a.runs) +
           "," + fmt_double(ci.lo) + "," + fmt_double(ci.hi) + "," +
           fmt_double(static_cast<double>(a.captured + a.goal) / a.runs) + ",";
    if (!a.success_steps.empty())
      out += fmt_double(mean_of(a.success_steps)) + "," + fmt_double(median_of(a.success_steps)) +
             "," + fmt_double(percentile_of(a.success_steps, 0.9));
    else
      out += ",,";
    out += ",";
    if (!a.wall.empty()) out += fmt_double(mean_of(a.wall));
    out += ",";
    if (a.distinct) out += std::to_string(*a.distinct);
    const KmMedian km = km_median(a.timed);
    const RmstInterval rmst = restricted_mean_interval(a.timed);
    out += "," + opt(km.median) + "," + opt(km.lo) + "," + opt(km.hi) + "," +
           fmt_double(restricted_mean_steps(a.timed)) + "," + opt(rmst.lo) + "," + opt(rmst.hi) +
           ",";
    if (a.never_found)
      out += std::to_string(*a.never_found) + "," +
             fmt_double(static_cast<double>(*a.never_found) / static_cast<double>(a.runs));
    else
      out += ",";
    out += "\n";
  }
  return out;
}

std::vector<std::string> collapse_warnings(const ResultsTable& t,
                                           const std::vector<PointAggregate>& points) {
  std::vector<std::string> out;
  for (const auto& a : points) {
    if (!a.distinct || *a.distinct >= a.runs) continue;
    std::string where;
    for (size_t k = 0; k < a.keys.size(); ++k)
      where += (k ? ", " : "") + t.key_names[k] + "=" + a.keys[k];
    if (where.empty()) where = "point " + std::to_string(a.point);
    out.push_back(where + ": " + std::to_string(a.runs) + " seeds gave " +
                  std::to_string(*a.distinct) + " distinct episode" +
                  (*a.distinct == 1 ? "" : "s"));
  }
  return out;
}

std::vector<std::string> collapse_warnings(const std::string& results_csv) {
  const ResultsTable t = read_results_table(results_csv, "results.csv");
  return collapse_warnings(t, aggregate_points(t));
}

}  // namespace hunt
