#include "experiments/results_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "experiments/batch.h"
#include "hunt/errors.h"

namespace hunt {

bool parse_count(const std::string& text, uint64_t& out) {
  // Digits only, as std::to_string writes them: no sign, space, leading zero or "0x".
  if (text.empty() || (text.size() > 1 && text[0] == '0')) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool parse_real(const std::string& text, double& out) {
  // What fmt_double writes: an optional '-', digits, '.', an exponent; finite. from_chars
  // alone would take "nan", "inf" and "infinity", which the writer never writes.
  const size_t digit = text.size() > 1 && text[0] == '-' ? 1 : 0;
  if (text.empty() || text[digit] < '0' || text[digit] > '9') return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

namespace {

// The fields of one line with the 1-based column each starts at.
std::vector<std::pair<std::string, size_t>> split_columns(const std::string& line) {
  std::vector<std::pair<std::string, size_t>> out;
  std::string cur;
  size_t start = 0;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back(cur, start + 1);
      cur.clear();
      start = i + 1;
    } else {
      cur += c;
    }
  }
  out.emplace_back(cur, start + 1);
  return out;
}

}  // namespace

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
    const auto fc = split_columns(lines[l]);
    if (fc.size() != head.size()) continue;
    std::vector<std::string> f;
    for (const auto& [text, c] : fc) f.push_back(text);
    // A value the writer never writes is refused where it is: one `nan` in steps would
    // otherwise reach the Kaplan–Meier loop, and a "-1" point would wrap to 2^64 − 1.
    auto bad = [&](size_t i, const std::string& want) {
      return UsageError(where + ":" + std::to_string(l + 1) + ":" + std::to_string(fc[i].second) +
                        ": " + head[i] + ": '" + f[i] + "' is not " + want);
    };
    auto count = [&](size_t i) {
      uint64_t v = 0;
      if (!parse_count(f[i], v)) throw bad(i, "a whole number (digits only)");
      return v;
    };
    auto real = [&](size_t i) {
      double v = 0;
      if (!parse_real(f[i], v)) throw bad(i, "a finite number");
      return v;
    };
    ResultsTable::Episode e;
    e.point = count(0);
    e.seed = count(seed);
    e.steps = static_cast<double>(count(steps));
    if (!f[wall].empty()) e.wall_seconds = real(wall);
    for (size_t i : facts)
      e.facts.push_back(f[i].empty() ? std::nullopt : std::optional<double>(real(i)));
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
