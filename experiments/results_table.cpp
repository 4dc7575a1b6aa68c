#include "hunt/results_table.h"

#include <algorithm>
#include <charconv>
#include <map>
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

// One RFC 4180 record: its fields with the line and column each starts at, and where the
// record starts and ends in the text.
struct Record {
  struct Field {
    std::string text;
    size_t line, col;
  };
  std::vector<Field> fields;
  size_t line = 1, begin = 0, end = 0;  // end: just past its '\n'
};

// The records of `csv`. A record that does not end in '\n' (a torn last row: an interrupted
// write) is not returned; `complete_bytes` tells where the complete ones end. A quote that
// opens in the middle of a field, text after a closing quote, a NUL or a CR byte (the writer
// writes none) is an error at its place.
std::vector<Record> read_records(const std::string& csv, const std::string& where,
                                 size_t& complete_bytes) {
  std::vector<Record> out;
  size_t line = 1, line_start = 0;
  size_t i = 0;
  complete_bytes = 0;
  auto fail = [&](size_t at, const std::string& what) {
    return UsageError(where + ":" + std::to_string(line) + ":" +
                      std::to_string(at - line_start + 1) + ": " + what);
  };
  while (i < csv.size()) {
    Record r;
    r.line = line;
    r.begin = i;
    bool ended = false;
    while (!ended) {
      Record::Field f{"", line, i - line_start + 1};
      if (i < csv.size() && csv[i] == '"') {
        ++i;
        for (;;) {
          if (i >= csv.size()) {
            // An open quote at the end is a torn value, unless what it would swallow holds
            // whole rows (a line starting "POINT,"): then it is a stray quote, not a tear.
            for (size_t k = f.text.find('\n'); k != std::string::npos;
                 k = f.text.find('\n', k + 1)) {
              size_t d = k + 1;
              while (d < f.text.size() && f.text[d] >= '0' && f.text[d] <= '9') ++d;
              if (d > k + 1 && d < f.text.size() && f.text[d] == ',')
                throw UsageError(where + ":" + std::to_string(f.line) + ":" +
                                 std::to_string(f.col) +
                                 ": a quote that is never closed (it would swallow the rows "
                                 "after it)");
            }
            return out;
          }
          const char c = csv[i];
          if (c == '"') {
            if (i + 1 < csv.size() && csv[i + 1] == '"') {
              f.text += '"';
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          if (c == '\0') throw fail(i, "a NUL byte (results.csv is text)");
          if (c == '\n') {
            ++line;
            line_start = i + 1;
          }
          f.text += c;
          ++i;
        }
        if (i < csv.size() && csv[i] != ',' && csv[i] != '\n')
          throw fail(i, "text after the closing quote of a field");
      } else {
        while (i < csv.size() && csv[i] != ',' && csv[i] != '\n') {
          const char c = csv[i];
          if (c == '"') throw fail(i, "a quote inside a field that does not start with one");
          if (c == '\0') throw fail(i, "a NUL byte (results.csv is text)");
          if (c == '\r') throw fail(i, "a carriage return (hunt writes '\\n' line ends)");
          f.text += c;
          ++i;
        }
      }
      r.fields.push_back(std::move(f));
      if (i >= csv.size()) return out;  // no '\n': torn
      if (csv[i] == '\n') {
        ended = true;
        ++line;
        line_start = i + 1;
      }
      ++i;
    }
    r.end = i;
    complete_bytes = i;
    out.push_back(std::move(r));
  }
  return out;
}

bool known_outcome(const std::string& o) {
  return o == "captured" || o == "goal_reached" || o == "timeout" || o == "escaped";
}

}  // namespace

bool is_success(const std::string& outcome) {
  return outcome == "captured" || outcome == "goal_reached";
}

ResultsTable read_results_table(const std::string& csv, const std::string& where,
                                const ResultsSchema* schema) {
  size_t complete = 0;
  const std::vector<Record> records = read_records(csv, where, complete);
  if (records.empty()) throw UsageError(where + ": empty (no header)");
  std::vector<std::string> head;
  for (const auto& f : records[0].fields) head.push_back(f.text);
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
  const std::optional<size_t> first_seen = col("first_seen", false);
  const std::optional<size_t> sweep_fingerprint = col("sweep_fingerprint", false);
  std::vector<size_t> keys;
  ResultsTable t;
  for (size_t i = 1; i < seed; ++i)
    if (head[i].rfind("random:", 0) != 0) {
      keys.push_back(i);
      t.key_names.push_back(head[i]);
    }
  t.has_fingerprint = fingerprint.has_value();
  t.has_first_seen = first_seen.has_value();
  std::vector<size_t> facts;
  for (size_t i = wall + 1; i < head.size(); ++i)
    if (i != fingerprint && i != first_seen) facts.push_back(i), t.fact_names.push_back(head[i]);
  t.header = csv.substr(0, records[0].end - 1);
  t.complete_bytes = complete;
  std::map<std::pair<size_t, uint64_t>, size_t> lines_of;  // (point, seed) → its line
  std::map<size_t, std::pair<std::vector<std::string>, size_t>> keys_of;  // point → keys, line
  for (size_t r = 1; r < records.size(); ++r) {
    const Record& rec = records[r];
    const size_t l = rec.line;
    if (rec.fields.size() != head.size())
      throw UsageError(where + ":" + std::to_string(l) + ":1: a row of " +
                       std::to_string(rec.fields.size()) + " fields, the header has " +
                       std::to_string(head.size()) +
                       " (only a torn last row, one without its line end, is left out)");
    std::vector<std::string> f;
    for (const auto& x : rec.fields) f.push_back(x.text);
    auto at = [&](size_t i) {
      return where + ":" + std::to_string(rec.fields[i].line) + ":" +
             std::to_string(rec.fields[i].col) + ": " + head[i] + ": ";
    };
    // A value the writer never writes is refused where it is: one `nan` in steps would
    // otherwise reach the Kaplan–Meier loop, and a "-1" point would wrap to 2^64 − 1.
    auto bad = [&](size_t i, const std::string& want) {
      return UsageError(at(i) + "'" + f[i] + "' is not " + want);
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
    if (first_seen && !f[*first_seen].empty())
      e.first_seen = static_cast<double>(count(*first_seen));
    for (size_t i : facts)
      e.facts.push_back(f[i].empty() ? std::nullopt : std::optional<double>(real(i)));
    for (size_t k : keys) e.keys.push_back(f[k]);
    e.outcome = f[outcome];
    if (!known_outcome(e.outcome))
      throw bad(outcome, "an outcome (captured, goal_reached, timeout or escaped)");
    if (fingerprint) e.fingerprint = f[*fingerprint];
    // One file, one experiment: rows of two sweeps (files concatenated or appended by hand)
    // would be summarised as if they were one sample.
    if (sweep_fingerprint) {
      if (t.sweep_fingerprint.empty()) t.sweep_fingerprint = f[*sweep_fingerprint];
      if (f[*sweep_fingerprint] != t.sweep_fingerprint)
        throw UsageError(where + ": rows of more than one sweep (sweep_fingerprint " +
                         t.sweep_fingerprint + " and " + f[*sweep_fingerprint] + " at line " +
                         std::to_string(l) +
                         "): results of different experiments are never summarised together");
    }
    // One row per episode: a second row of (point, seed) would be counted twice.
    if (const auto [it, fresh] = lines_of.emplace(std::make_pair(e.point, e.seed), l); !fresh)
      throw UsageError(at(0) + "a second row of grid point " + f[0] + ", seed " + f[seed] +
                       " (the first is at line " + std::to_string(it->second) + ")");
    // A grid point has one set of swept values: its key columns agree on every row.
    if (const auto [it, fresh] = keys_of.emplace(e.point, std::make_pair(e.keys, l));
        !fresh && it->second.first != e.keys)
      for (size_t k = 0; k < keys.size(); ++k)
        if (it->second.first[k] != e.keys[k])
          throw UsageError(at(keys[k]) + "'" + e.keys[k] + "' at grid point " + f[0] +
                           ", which has '" + it->second.first[k] + "' at line " +
                           std::to_string(it->second.second));
    if (schema) {
      if (e.point >= schema->points)
        throw UsageError(at(0) + "grid point " + f[0] + " is not in the sweep (it has " +
                         std::to_string(schema->points) + ")");
      if (!schema->seeds.count(e.seed))
        throw UsageError(at(seed) + "seed " + f[seed] + " is not one of the sweep's seeds");
      const std::vector<std::string> want = schema->keys(e.point);
      for (size_t k = 0; k < keys.size() && k < want.size(); ++k)
        if (want[k] != e.keys[k])
          throw UsageError(at(keys[k]) + "'" + e.keys[k] + "' is not the value of grid point " +
                           f[0] + " ('" + want[k] + "')");
      if (sweep_fingerprint && f[*sweep_fingerprint] != schema->sweep_fingerprint)
        throw UsageError(at(*sweep_fingerprint) + "the row of grid point " + f[0] + ", seed " +
                         f[seed] + " was run by another sweep (sweep_fingerprint " +
                         f[*sweep_fingerprint] + ", not " + schema->sweep_fingerprint +
                         "): results of different experiments are never mixed");
    }
    e.raw = csv.substr(rec.begin, rec.end - 1 - rec.begin);
    t.episodes.push_back(std::move(e));
  }
  std::stable_sort(t.episodes.begin(), t.episodes.end(), [](const auto& a, const auto& b) {
    return a.point != b.point ? a.point < b.point : a.seed < b.seed;
  });
  return t;
}

}  // namespace hunt
