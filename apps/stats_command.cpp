// `hunt stats DIR`: recomputes aggregate.csv from DIR/results.csv (so results from older
// runs or merged shards get the censoring-aware columns), optionally compares two values of
// a swept key seed by seed (paired.csv), and prints the tables as Markdown.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "apps/atomic_file.h"
#include "apps/batch_stats.h"
#include "apps/commands.h"
#include "apps/number_format.h"
#include "apps/paired_comparison.h"
#include "apps/point_aggregate.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

// Display rounding for the Markdown tables only; the CSV files keep every digit.
std::string decimals(double v, int places) {
  const double scale = std::pow(10.0, places);
  return fmt_double(std::round(v * scale) / scale);
}

std::string significant(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return fmt_double(std::strtod(buf, nullptr));
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + cell(c) + " |";
  return out + "\n";
}

// The header row and the alignment row: key columns left, numbers right.
std::string head(const std::vector<std::string>& keys, const std::vector<std::string>& numbers) {
  std::vector<std::string> names = keys, rule(keys.size(), "---");
  names.insert(names.end(), numbers.begin(), numbers.end());
  rule.insert(rule.end(), numbers.size(), "---:");
  std::string out = row(names);
  out += "|";
  for (const auto& r : rule) out += " " + r + " |";
  return out + "\n";
}

std::string or_dash(const std::optional<double>& v) { return v ? fmt_double(*v) : "-"; }

// The mean of recorded fact `k` over a point's episodes that have it, "(m of n)" when some
// do not; "-" when none does.
std::string fact_mean(const ResultsTable& t, size_t point, size_t k) {
  double sum = 0.0;
  long have = 0, runs = 0;
  for (const auto& e : t.episodes) {
    if (e.point != point) continue;
    ++runs;
    if (e.facts[k]) sum += *e.facts[k], ++have;
  }
  if (have == 0) return "-";
  const std::string m = significant(sum / static_cast<double>(have), 4);
  return have == runs ? m : m + " (" + std::to_string(have) + " of " + std::to_string(runs) + ")";
}

std::string aggregate_markdown(const ResultsTable& t, const std::vector<PointAggregate>& points, bool facts) {
  const bool no_keys = t.key_names.empty();
  // A success is a capture in a hunt, goal_reached for a goal-seeking team (DDR).
  bool goal = false;
  for (const auto& a : points) goal = goal || a.goal > 0;
  const std::string what = goal ? "goal reached" : "captured";
  std::vector<std::string> numbers = {"n", what, std::string(goal ? "goal" : "capture") + " rate [95% CI]", "KM median steps [95% CI]", "RMST steps",
                                      "distinct"};
  if (facts)
    for (const auto& f : t.fact_names) numbers.push_back("mean " + f);
  std::string out = head(no_keys ? std::vector<std::string>{"point"} : t.key_names, numbers);
  for (const auto& a : points) {
    std::vector<std::string> c = no_keys ? std::vector<std::string>{std::to_string(a.point)} : a.keys;
    const long wins = a.captured + a.goal;
    const Interval95 ci = wilson_interval(wins, a.runs);
    const KmMedian km = km_median(a.timed);
    c.push_back(std::to_string(a.runs));
    c.push_back(std::to_string(wins));
    c.push_back(decimals(static_cast<double>(wins) / a.runs, 3) + " [" + decimals(ci.lo, 3) + ", " +
                decimals(ci.hi, 3) + "]");
    c.push_back(km.median || km.lo || km.hi
                    ? or_dash(km.median) + " [" + or_dash(km.lo) + ", " + or_dash(km.hi) + "]"
                    : "-");
    c.push_back(decimals(restricted_mean_steps(a.timed), 1));
    c.push_back(a.distinct ? std::to_string(*a.distinct) : "-");
    if (facts)
      for (size_t k = 0; k < t.fact_names.size(); ++k) c.push_back(fact_mean(t, a.point, k));
    out += row(c);
  }
  return out;
}

std::string paired_markdown(const PairedComparison& p) {
  std::string out = "Paired on seed: " + p.spec.key + " = " + p.spec.a + " (A) against " + p.spec.b + " (B).\n\n";
  out += head(p.key_names, {"pairs", "both succeeded", "median A-B steps", "A faster", "B faster", "ties",
                            "sign p", "A only", "B only", "McNemar p"});
  for (const auto& r : p.rows) {
    std::vector<std::string> c = r.keys;
    for (const std::string& s :
         {std::to_string(r.pairs), std::to_string(r.both), or_dash(r.median_diff), std::to_string(r.a_faster),
          std::to_string(r.b_faster), std::to_string(r.ties), significant(r.sign_p, 3),
          std::to_string(r.a_only), std::to_string(r.b_only), significant(r.mcnemar_p, 3)})
      c.push_back(s);
    out += row(c);
  }
  return out;
}

}  // namespace

int stats_command(const StatsOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.table.empty() && o.table != "md" && o.table != "md-paired")
    throw UsageError("--table " + o.table + ": the table formats are md and md-paired");
  if (o.table == "md-paired" && o.paired.empty()) throw UsageError("--table md-paired needs --paired KEY=A,B");
  const fs::path dir(o.dir), results = dir / "results.csv";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(o.dir + ": no such directory");
  if (!fs::is_regular_file(results, ec)) throw UsageError(o.dir + ": no results.csv there (a `hunt batch` output directory?)");
  std::ifstream in(results, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw UsageError(results.string() + ": cannot be read");
  const ResultsTable table = read_results_table(text.str(), results.string());
  const std::vector<PointAggregate> points = aggregate_points(table);
  // Everything is checked before anything is written.
  std::optional<PairedComparison> paired;
  if (!o.paired.empty()) paired = compare_paired(table, parse_paired(o.paired));

  write_file_atomic((dir / "aggregate.csv").string(), aggregate_table_csv(table, points));
  if (paired) write_file_atomic((dir / "paired.csv").string(), paired_csv(*paired));
  if (o.table == "md") {
    out << aggregate_markdown(table, points, o.facts);
    if (paired) out << "\n" << paired_markdown(*paired);
  } else if (o.table == "md-paired") {
    out << paired_markdown(*paired);
  }
  for (const auto& w : collapse_warnings(table, points)) err << "hunt stats: " << w << "\n";
  if (!o.quiet)
    err << "hunt stats: " << points.size() << " grid points, " << table.episodes.size() << " episodes: "
        << (dir / "aggregate.csv").string() << (paired ? " and " + (dir / "paired.csv").string() : "") << "\n";
  return 0;
}

}  // namespace hunt
