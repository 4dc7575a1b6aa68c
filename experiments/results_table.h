// results.csv read by the names in its header rather than by position, so columns added
// later (a trajectory fingerprint, per-episode random draws, recorded facts) shift nothing.
#pragma once

#include <cstdint>
#include <optional>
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
    std::optional<double> wall_seconds;        // empty with --reproducible
    std::string fingerprint;                   // "" when results.csv has no fingerprint column
    std::vector<std::optional<double>> facts;  // as fact_names; empty cell → nullopt
  };
  // The swept keys: the columns after `point` up to the first `seed`, without those named
  // random:… (per-episode draws, different in every row, not grid coordinates).
  std::vector<std::string> key_names;
  bool has_fingerprint = false;
  // The sweep every row was run by (results.csv's sweep_fingerprint column; "" in files of
  // older hunts). A file whose rows name two sweeps is refused.
  std::string sweep_fingerprint;
  // The recorded summary facts (the sweep's `record:`), the columns after wall_seconds.
  std::vector<std::string> fact_names;
  std::vector<Episode> episodes;  // by grid point, then seed
};

// Parses results.csv text. A row whose field count differs from the header's (a torn last
// row) is skipped, as is an unterminated last line. Throws UsageError naming `where` for a
// header without point/seed/outcome/steps/wall_seconds, an unreadable number, or rows of
// more than one sweep, or a value the writer never writes (at FILE:LINE:COLUMN).
ResultsTable read_results_table(const std::string& csv, const std::string& where);

// The strict number grammars of results.csv: a count is digits only (as std::to_string writes
// it), a real is what fmt_double writes (finite; no '+', space, "nan" or "inf").
bool parse_count(const std::string& text, uint64_t& out);
bool parse_real(const std::string& text, double& out);

// Success ends an episode early: captured, or goal_reached for goal-seeking teams.
bool is_success(const std::string& outcome);

}  // namespace hunt
