#include "hunt/results_table.h"

#include <algorithm>
#include <stdexcept>

#include "experiments/batch.h"
#include "hunt/errors.h"

namespace hunt {

bool is_success(const std::string& outcome) {
  return outcome == "captured" || outcome == "goal_reached";
}

ResultsTable read_results_table(const std::string& csv, const std::string& where) {
  std::vector<std::string> lines;
  for (size_t start = 0, nl; (nl = csv.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(csv.substr(start, nl - start));
  if (lines.empty()) throw UsageError(where + ": empty (no header)");
  const std::vector<std::string> head = csv_split(lines[0]);
  if (head[0] != "point")
    throw UsageError(where + ": not a results.csv (its first column is not 'point')");
  const size_t seed = std::find(head.begin(), head.end(), "seed") - head.begin();
  if (seed == head.size()) throw UsageError(where + ": no column 'seed' in its header");
  // The result columns come after the swept keys; looking only there keeps a swept key from
  // being mistaken for one.
  auto col = [&](const std::string& name, bool required) -> std::optional<size_t> {
    for (size_t i = seed + 1; i < head.size(); ++i)
      if (head[i] == name) return i;
    if (required) throw UsageError(where + ": no column '" + name + "' in its header");
    return std::nullopt;
  };
  const size_t outcome = *col("outcome", true), steps = *col("steps", true),
               wall = *col("wall_seconds", true);
  const std::optional<size_t> fingerprint = col("fingerprint", false);
  const std::optional<size_t> sweep_fingerprint = col("sweep_fingerprint", false);
  std::vector<size_t> keys;
  ResultsTable t;
  for (size_t i = 1; i < seed; ++i)
    if (head[i].rfind("random:", 0) != 0) {
      keys.push_back(i);
      t.key_names.push_back(head[i]);
    }
  t.has_fingerprint = fingerprint.has_value();
  std::vector<size_t> facts;
  for (size_t i = wall + 1; i < head.size(); ++i)
    if (i != fingerprint) facts.push_back(i), t.fact_names.push_back(head[i]);
  for (size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> f = csv_split(lines[l]);
    if (f.size() != head.size()) continue;
    ResultsTable::Episode e;
    try {
      size_t used = 0;
      e.point = std::stoull(f[0], &used);
      if (used != f[0].size()) throw std::invalid_argument(f[0]);
      e.seed = std::stoull(f[seed], &used);
      if (used != f[seed].size()) throw std::invalid_argument(f[seed]);
      e.steps = std::stod(f[steps]);
      if (!f[wall].empty()) e.wall_seconds = std::stod(f[wall]);
      for (size_t i : facts)
        e.facts.push_back(f[i].empty() ? std::nullopt : std::optional<double>(std::stod(f[i])));
    } catch (const std::exception&) {
      throw UsageError(where + ": malformed results row: " + lines[l]);
    }
    for (size_t k : keys) e.keys.push_back(f[k]);
    e.outcome = f[outcome];
    if (fingerprint) e.fingerprint = f[*fingerprint];
    // One file, one experiment: rows of two sweeps (files concatenated or appended by hand)
    // would be summarised as if they were one sample.
    if (sweep_fingerprint) {
      if (t.sweep_fingerprint.empty()) t.sweep_fingerprint = f[*sweep_fingerprint];
      if (f[*sweep_fingerprint] != t.sweep_fingerprint)
        throw UsageError(where + ": rows of more than one sweep (sweep_fingerprint " +
                         t.sweep_fingerprint + " and " + f[*sweep_fingerprint] + " at line " +
                         std::to_string(l + 1) +
                         "): results of different experiments are never summarised together");
    }
    t.episodes.push_back(std::move(e));
  }
  std::stable_sort(t.episodes.begin(), t.episodes.end(), [](const auto& a, const auto& b) {
    return a.point != b.point ? a.point < b.point : a.seed < b.seed;
  });
  return t;
}

}  // namespace hunt
