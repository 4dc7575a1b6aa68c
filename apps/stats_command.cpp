// `hunt stats DIR`: recomputes aggregate.csv from DIR/results.csv (so results from older
// runs or merged shards get the censoring-aware columns), optionally compares two values of
// a swept key seed by seed (paired.csv), and prints the tables as Markdown.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "output/atomic_file.h"
#include "experiments/batch_stats.h"
#include "apps/commands.h"
#include "output/output_lock.h"
#include "output/regular_file.h"
#include "engine/number_format.h"
#include "experiments/paired_comparison.h"
#include "experiments/point_aggregate.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

// Display rounding for the Markdown tables only; the CSV files keep every digit.
std::string decimals(double v, int places) {
  const double scale = std::pow(10.0, places);
  return fmt_double(std::round(v * scale) / scale);
}

std::string significant(double v, int digits) { return fmt_significant(v, digits); }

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

// A row of the Markdown table: the episodes of one grid point, or with --by of every point
// that agrees on the chosen keys.
struct Group {
  std::vector<std::string> keys;
  std::vector<const ResultsTable::Episode*> episodes;
};

std::vector<Group> groups_of(const ResultsTable& t, const std::vector<std::string>& by) {
  std::vector<size_t> at;  // the key columns that name a group
  for (const auto& k : by) {
    const auto it = std::find(t.key_names.begin(), t.key_names.end(), k);
    if (it == t.key_names.end()) throw UsageError("--by " + k + ": not a swept key of this batch");
    at.push_back(static_cast<size_t>(it - t.key_names.begin()));
  }
  std::vector<Group> out;
  std::map<std::vector<std::string>, size_t> index;
  for (const auto& e : t.episodes) {
    std::vector<std::string> key;
    if (by.empty())
      key = t.key_names.empty() ? std::vector<std::string>{std::to_string(e.point)} : e.keys;
    else
      for (size_t a : at) key.push_back(e.keys[a]);
    // Without --by a point is its own group (its keys may repeat in a zip); with it, first seen
    // first.
    const std::vector<std::string> id =
        by.empty() ? std::vector<std::string>{std::to_string(e.point)} : key;
    const auto [it, fresh] = index.emplace(id, out.size());
    if (fresh) out.push_back({key, {}});
    out[it->second].episodes.push_back(&e);
  }
  return out;
}

// A recorded fact over a group's episodes that have it: the mean or the maximum, "(m of n)"
// when some do not; "-" when none does.
std::string fact_cell(const Group& g, size_t k, bool max, int digits) {
  double sum = 0.0, hi = -std::numeric_limits<double>::infinity();
  long have = 0;
  for (const auto* e : g.episodes)
    if (e->facts[k]) sum += *e->facts[k], hi = std::max(hi, *e->facts[k]), ++have;
  if (have == 0) return "-";
  const std::string m = significant(max ? hi : sum / static_cast<double>(have), digits);
  const long n = static_cast<long>(g.episodes.size());
  return have == n ? m : m + " (" + std::to_string(have) + " of " + std::to_string(n) + ")";
}

// A --below FACT=X: the fact's column in results.csv and the threshold.
struct Below {
  std::string fact, text;  // text: X as given, for the column head
  size_t column = 0;
  double x = 0.0;
};

std::vector<Below> parse_below(const ResultsTable& t, const std::vector<std::string>& specs) {
  std::vector<Below> out;
  for (const std::string& s : specs) {
    const size_t eq = s.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw UsageError("--below " + s +
                       ": expected FACT=X, e.g. narrative.evader_wall_clearance=0.3");
    Below b;
    b.fact = s.substr(0, eq);
    b.text = s.substr(eq + 1);
    const auto it = std::find(t.fact_names.begin(), t.fact_names.end(), b.fact);
    if (it == t.fact_names.end()) {
      std::string known;
      for (const auto& f : t.fact_names) known += (known.empty() ? "" : ", ") + f;
      throw UsageError("--below " + s + ": '" + b.fact +
                       "' is not a recorded fact of this batch (" +
                       (known.empty() ? "it records none" : "recorded: " + known) + ")");
    }
    b.column = static_cast<size_t>(it - t.fact_names.begin());
    size_t used = 0;
    try {
      b.x = std::stod(b.text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != b.text.size() || !std::isfinite(b.x))
      throw UsageError("--below " + s + ": '" + b.text + "' is not a finite number");
    out.push_back(b);
  }
  return out;
}

std::string below_head(const Below& b) { return b.fact + " < " + b.text; }

// The runs of a group whose fact is below the threshold, "k of m" over the m that have it;
// "-" when none has it.
std::string below_cell(const Group& g, const Below& b) {
  long have = 0, k = 0;
  for (const auto* e : g.episodes)
    if (const auto& v = e->facts[b.column]) ++have, k += *v < b.x;
  return have == 0 ? "-" : std::to_string(k) + " of " + std::to_string(have);
}

std::string aggregate_markdown(const ResultsTable& t, const StatsOptions& o) {
  const std::vector<Below> below = parse_below(t, o.below);
  const std::vector<Group> groups = groups_of(t, o.by);
  // A success is a capture in a hunt, goal_reached for a goal-seeking team (DDR).
  bool goal = false;
  for (const auto& e : t.episodes) goal = goal || e.outcome == "goal_reached";
  const std::string what = goal ? "goal reached" : "captured";
  std::vector<std::string> numbers = {"n",
                                      what,
                                      std::string(goal ? "goal" : "capture") + " rate [95% CI]",
                                      "KM median steps [95% CI]",
                                      "RMST steps [95% CI]",
                                      "distinct"};
  if (t.has_first_seen) numbers.push_back("never found");
  for (const auto& f : t.fact_names) {
    if (o.facts) numbers.push_back("mean " + f);
    if (o.facts_max) numbers.push_back("max " + f);
  }
  for (const Below& b : below) numbers.push_back(below_head(b));
  const std::vector<std::string> key_head = !o.by.empty() ? o.by
                                            : t.key_names.empty()
                                                ? std::vector<std::string>{"point"}
                                                : t.key_names;
  std::string out = head(key_head, numbers);
  for (const auto& g : groups) {
    std::vector<std::string> c = g.keys;
    std::vector<TimedRun> timed;
    std::set<std::string> prints;
    long wins = 0, never_found = 0;
    for (const auto* e : g.episodes) {
      const bool ok = is_success(e->outcome);
      wins += ok;
      never_found += e->first_seen ? 0 : 1;
      timed.push_back({e->steps, ok});
      prints.insert(e->fingerprint);
    }
    const long n = static_cast<long>(g.episodes.size());
    const Interval95 ci = wilson_interval(wins, n);
    const KmMedian km = km_median(timed);
    c.push_back(std::to_string(n));
    c.push_back(std::to_string(wins));
    c.push_back(decimals(static_cast<double>(wins) / n, 3) + " [" + decimals(ci.lo, 3) + ", " +
                decimals(ci.hi, 3) + "]");
    c.push_back(km.median || km.lo || km.hi
                    ? or_dash(km.median) + " [" + or_dash(km.lo) + ", " + or_dash(km.hi) + "]"
                    : "-");
    const RmstInterval rmst = restricted_mean_interval(timed);
    c.push_back(decimals(restricted_mean_steps(timed), 1) +
                (rmst.lo ? " [" + decimals(*rmst.lo, 1) + ", " + decimals(*rmst.hi, 1) + "]" : ""));
    c.push_back(t.has_fingerprint ? std::to_string(prints.size()) : "-");
    // Runs in which no robot ever saw the evader: a failure of the search, not of the capture.
    if (t.has_first_seen)
      c.push_back(std::to_string(never_found) + " (" +
                  decimals(static_cast<double>(never_found) / static_cast<double>(n), 3) + ")");
    for (size_t k = 0; k < t.fact_names.size(); ++k) {
      if (o.facts) c.push_back(fact_cell(g, k, false, o.digits));
      if (o.facts_max) c.push_back(fact_cell(g, k, true, o.digits));
    }
    for (const Below& b : below) c.push_back(below_cell(g, b));
    out += row(c);
  }
  return out;
}

// The recorded facts turned on their side: a row per fact, a column per row of the md table
// (a grid point, or a --by group), for sweeps with few points and many facts.
std::string facts_markdown(const ResultsTable& t, const StatsOptions& o) {
  const std::vector<Below> below = parse_below(t, o.below);
  const std::vector<Group> groups = groups_of(t, o.by);
  const std::vector<std::string>& names = !o.by.empty() ? o.by : t.key_names;
  std::vector<std::string> columns;
  for (const auto& g : groups) {
    std::string label;
    for (size_t i = 0; i < g.keys.size(); ++i)
      label += (i ? ", " : "") + (names.empty() ? "point " : names[i] + " = ") + g.keys[i];
    columns.push_back(label);
  }
  bool goal = false;
  for (const auto& e : t.episodes) goal = goal || e.outcome == "goal_reached";
  std::string out = head({"fact"}, columns);
  std::vector<std::string> n{"n"}, wins{goal ? "goal reached" : "captured"}, distinct{"distinct"};
  for (const auto& g : groups) {
    std::set<std::string> prints;
    long w = 0;
    for (const auto* e : g.episodes) w += is_success(e->outcome), prints.insert(e->fingerprint);
    n.push_back(std::to_string(g.episodes.size()));
    wins.push_back(std::to_string(w));
    distinct.push_back(t.has_fingerprint ? std::to_string(prints.size()) : "-");
  }
  out += row(n) + row(wins) + row(distinct);
  const bool both = o.facts && o.facts_max;
  for (size_t k = 0; k < t.fact_names.size(); ++k)
    for (const bool max : {false, true}) {
      if (max ? !o.facts_max : (!o.facts && o.facts_max)) continue;
      std::vector<std::string> c{both ? (max ? "max " : "mean ") + t.fact_names[k]
                                      : t.fact_names[k]};
      for (const auto& g : groups) c.push_back(fact_cell(g, k, max, o.digits));
      out += row(c);
    }
  for (const Below& b : below) {
    std::vector<std::string> c{below_head(b)};
    for (const auto& g : groups) c.push_back(below_cell(g, b));
    out += row(c);
  }
  return out;
}

std::string paired_markdown(const PairedComparison& p) {
  std::string out =
      "Paired on seed: " + p.spec.key + " = " + p.spec.a + " (A) against " + p.spec.b + " (B).\n\n";
  out += head(p.key_names, {"pairs", "both succeeded", "median A-B steps", "A faster", "B faster",
                            "ties", "sign p", "A only", "B only", "McNemar p"});
  for (const auto& r : p.rows) {
    std::vector<std::string> c = r.keys;
    for (const std::string& s :
         {std::to_string(r.pairs), std::to_string(r.both), or_dash(r.median_diff),
          std::to_string(r.a_faster), std::to_string(r.b_faster), std::to_string(r.ties),
          significant(r.sign_p, 3), std::to_string(r.a_only), std::to_string(r.b_only),
          significant(r.mcnemar_p, 3)})
      c.push_back(s);
    out += row(c);
  }
  return out;
}

}  // namespace

int stats_command(const StatsOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.table.empty() && o.table != "md" && o.table != "md-paired" && o.table != "md-facts")
    throw UsageError("--table " + o.table + ": the table formats are md, md-paired and md-facts");
  if (o.digits < 1 || o.digits > 17)
    throw UsageError("--digits " + std::to_string(o.digits) + ": from 1 to 17");
  if (o.table == "md-paired" && o.paired.empty())
    throw UsageError("--table md-paired needs --paired KEY=A,B");
  const fs::path dir(o.dir), results = dir / "results.csv";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(o.dir + ": no such directory");
  if (!fs::exists(fs::symlink_status(results, ec)))
    throw UsageError(o.dir + ": no results.csv there (a `hunt batch` output directory?)");
  // It rewrites aggregate.csv (and paired.csv): the folder's lock first, so a batch, merge or
  // other stats writing there is refused rather than raced.
  const OutputLock lock = OutputLock::acquire(dir.string());
  // A FIFO or device in its place is refused without blocking or reading it.
  const std::string text = read_regular_file_or_throw(results, "results.csv");
  const ResultsTable table = read_results_table(text, results.string());
  if (o.table == "md-facts" && table.fact_names.empty())
    throw UsageError("--table md-facts: " + results.string() +
                     " records no facts (see the sweep's record:)");
  const std::vector<PointAggregate> points = aggregate_points(table);
  // Everything is checked before anything is written.
  if (!o.below.empty() && o.table.empty())
    throw UsageError("--below counts runs in the Markdown tables: it needs --table md or md-facts");
  if (o.table == "md-paired" && !o.below.empty())
    throw UsageError("--below counts runs per grid point: not in --table md-paired");
  parse_below(table, o.below);
  std::optional<PairedComparison> paired;
  if (!o.paired.empty()) paired = compare_paired(table, parse_paired(o.paired));

  write_file_atomic((dir / "aggregate.csv").string(), aggregate_table_csv(table, points));
  if (paired) write_file_atomic((dir / "paired.csv").string(), paired_csv(*paired));
  if (o.table == "md") {
    out << aggregate_markdown(table, o);
    if (paired) out << "\n" << paired_markdown(*paired);
  } else if (o.table == "md-paired") {
    out << paired_markdown(*paired);
  } else if (o.table == "md-facts") {
    out << facts_markdown(table, o);
  }
  for (const auto& w : collapse_warnings(table, points)) err << "hunt stats: " << w << "\n";
  if (!o.quiet)
    err << "hunt stats: " << points.size() << " grid points, " << table.episodes.size()
        << " episodes: " << (dir / "aggregate.csv").string()
        << (paired ? " and " + (dir / "paired.csv").string() : "") << "\n";
  return 0;
}

}  // namespace hunt
