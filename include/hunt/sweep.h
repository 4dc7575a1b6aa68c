// Sweeps from a program of its own, as `hunt batch` runs them (docs/batch.md): the same sweep
// files (hunt/sweep_spec.h: load_sweep_file), the same DIR/results.csv, aggregate.csv and
// sweep.json, on threads, resumable and in shards, and the results read back
// (hunt/results_table.h). A sweep may name any strategy registered before it is loaded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hunt/errors.h"
#include "hunt/results_table.h"
#include "hunt/sweep_spec.h"

namespace hunt {

struct SweepOptions {
  std::string out;      // the results directory (default: out/<the sweep's name>)
  int jobs = 0;         // threads (0: all cores)
  bool resume = false;  // go on with OUT/results.csv (else an existing one is refused)
  int shard_index = 0, shard_count = 1;  // run only the episodes k with k mod count == index
  bool traces = false;                   // also OUT/traces/p<point>_s<seed>/ per episode
  std::optional<uint64_t> max_bytes;     // the traces' budget (default: the free space)
  bool reproducible = false;             // wall_seconds left empty: files compare byte for byte
  bool progress = false;                 // progress lines on stderr
};

struct SweepRun {
  std::filesystem::path out;  // where the results are
  bool complete = false;      // false: interrupted, the episodes done kept (resume goes on)
};

// Runs the sweep file's episodes still missing from OUT. Throws InputError at the place in the
// sweep (or world) file that is wrong, UsageError for an unusable OUT or results of another
// sweep there (or of a changed plugin: include/hunt/plugin_loader.h), before anything runs.
SweepRun run_sweep(const std::string& sweep_file, const SweepOptions& options = {});

// Combines the results of a sweep's shard directories into `out` (`hunt batch --merge`); an
// incomplete set is a UsageError unless `allow_partial`.
void merge_sweep_shards(const std::vector<std::string>& shard_dirs, const std::string& out,
                        bool allow_partial = false);

// DIR/results.csv of a sweep (throws UsageError when there is none or it is malformed).
ResultsTable read_sweep_results(const std::filesystem::path& dir);

}  // namespace hunt
