// `hunt batch` (docs/batch.md): many episodes from a sweep file, in parallel threads,
// resumable, shardable, with results.csv (one row per episode) and aggregate.csv (one
// row per grid point).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hunt {

struct SweepSpec;
struct StopFlags;

struct BatchOptions {
  std::string sweep;
  std::string out;  // default: out/<sweep name>
  int jobs = 0;     // 0: all cores
  int shard_index = 0, shard_count = 1;
  bool resume = false;
  bool quiet = false;
  bool reproducible = false;          // wall_seconds left empty, so files compare byte for byte
  bool traces = false;                // also write each episode's trace.csv + summary.json
  std::optional<uint64_t> max_bytes;  // --max-bytes: the traces' budget when below the free space
  bool dry_run = false;               // validate every grid point, print the plan, write nothing
  std::vector<std::string> merge;     // --merge DIR...: combine shards instead of running
  bool allow_partial = false;         // --merge of an incomplete shard set (else exit status 2)
  bool progress_tty = false;          // set by the caller: stderr is a terminal
  std::string resume_hint = "run again with --resume to finish";  // said when interrupted
  // Read while the batch runs (output/interrupts.h): interrupted stops handing out episodes,
  // abandon also stops the running ones at their next tick. The batch installs no signal
  // handler; null: nothing stops it.
  StopFlags* stop = nullptr;
};

// PARENT/<the sweep's name:>, the one folder convention of a sweep's results: `hunt batch
// SWEEP` writes there with PARENT = out (without --out), and `hunt figures` reads a shipped
// sweep's results there with PARENT = --results. Loads the sweep file for its name (throws
// InputError like load_sweep_file).
std::filesystem::path sweep_results_dir(const std::filesystem::path& parent,
                                        const std::string& sweep_file);
std::filesystem::path sweep_results_dir(const std::filesystem::path& parent,
                                        const SweepSpec& sweep);

// Parses "I/N" (0 <= I < N); throws UsageError.
void parse_shard(const std::string& text, int& index, int& count);

// Loads and validates every grid point's world of a sweep file (what `--dry-run` checks);
// throws InputError at the offending place in the sweep file. With `out`, also checks that
// an existing OUT/results.csv was written by this sweep (OUT/sweep.json holds its
// fingerprint, experiments/sweep_identity.h), so `--resume` can go on, else UsageError.
void validate_sweep_file(const std::string& path, const std::string& out = "");

// Returns the exit status: 0 done, 130 interrupted by o.stop (results so far kept; --resume goes
// on; abandoned episodes' rows are not written).
int batch_command(const BatchOptions& o);

// CSV helpers (exposed for tests).
std::string csv_field(const std::string& s);
std::vector<std::string> csv_split(const std::string& line);

// Writes aggregate.csv text from results.csv text (rows in any order).
std::string aggregate_csv(const std::string& results_csv);

}  // namespace hunt
