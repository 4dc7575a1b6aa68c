// results.csv read by the names in its header rather than by position, so columns added
// later (a trajectory fingerprint, per-episode random draws, recorded facts) shift nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hunt {

struct ResultsTable {
  struct Episode {
    size_t point = 0;
    uint64_t seed = 0;
    std::vector<std::string> keys;  // the swept values, as in key_names
    std::string outcome;
    double steps = 0.0;
    // The first tick a robot saw the evader (summary.json's first_seen); none when it was
    // never found, or when the file has no first_seen column (has_first_seen).
    std::optional<double> first_seen;
    std::optional<double> wall_seconds;        // empty with --reproducible
    std::string fingerprint;                   // "" when results.csv has no fingerprint column
    std::vector<std::optional<double>> facts;  // as fact_names; empty cell → nullopt
    std::string raw;                           // the row as written (no '\n')
  };
  // The swept keys: the columns after `point` up to the first `seed`, without those named
  // random:… (per-episode draws, different in every row, not grid coordinates).
  std::vector<std::string> key_names;
  bool has_fingerprint = false;
  bool has_first_seen = false;  // the file has a first_seen column (older hunts wrote none)
  // The sweep every row was run by (results.csv's sweep_fingerprint column; "" in files of
  // older hunts). A file whose rows name two sweeps is refused.
  std::string sweep_fingerprint;
  // The recorded summary facts (the sweep's `record:`), the columns after wall_seconds.
  std::vector<std::string> fact_names;
  std::vector<Episode> episodes;  // by grid point, then seed
  std::string header;             // the header line as written
  size_t complete_bytes = 0;      // where the complete rows end (a torn last row after)
};

// What a row must agree with when the sweep is known (--resume, validation): its point is one
// of the sweep's, its seed one of its seeds, its key columns that point's values, its
// sweep_fingerprint the sweep's.
struct ResultsSchema {
  std::string sweep_fingerprint;
  size_t points = 0;
  std::set<uint64_t> seeds;
  std::function<std::vector<std::string>(size_t)> keys;  // a point's swept values, as written
};

// The one reader of results.csv (hunt stats, --paired, --resume, --merge, hunt figures, hunt
// view): RFC 4180 records, so a quoted value may hold a comma, a quote or a newline. A torn last
// row (no line end: an interrupted write) is left out; any other row that breaks the schema is
// a UsageError at WHERE:LINE:COLUMN: a field count other than the header's, a number the writer
// never writes, an outcome not in the vocabulary, a second row of one (point, seed), key
// columns that disagree within a grid point, rows of more than one sweep, and with `schema`
// a row that is not an episode of that sweep.
ResultsTable read_results_table(const std::string& csv, const std::string& where,
                                const ResultsSchema* schema = nullptr);

// The strict number grammars of results.csv: a count is digits only (as std::to_string writes
// it), a real is what fmt_double writes (finite; no '+', space, "nan" or "inf").
bool parse_count(const std::string& text, uint64_t& out);
bool parse_real(const std::string& text, double& out);

// Success ends an episode early: captured, or goal_reached for goal-seeking teams.
bool is_success(const std::string& outcome);

}  // namespace hunt
