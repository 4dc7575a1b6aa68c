// The library's sweep API (include/hunt/sweep.h) over the batch engine `hunt batch` runs.
#include "hunt/sweep.h"

#include <fstream>
#include <sstream>

#include "experiments/batch.h"
#include "hunt/errors.h"

namespace hunt {

SweepRun run_sweep(const std::string& sweep_file, const SweepOptions& options) {
  BatchOptions o;
  o.sweep = sweep_file;
  o.out = options.out.empty() ? sweep_results_dir("out", sweep_file).string() : options.out;
  o.jobs = options.jobs;
  o.resume = options.resume;
  o.shard_index = options.shard_index;
  o.shard_count = options.shard_count;
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw UsageError("shard " + std::to_string(o.shard_index) + "/" +
                     std::to_string(o.shard_count) + ": need 0 <= index < count");
  o.traces = options.traces;
  o.max_bytes = options.max_bytes;
  if (o.max_bytes && !o.traces) throw UsageError("max_bytes bounds the traces: set traces too");
  o.reproducible = options.reproducible;
  o.quiet = !options.progress;
  o.resume_hint = "run it again with resume to finish";
  const int status = batch_command(o);
  return {o.out, status == 0};
}

void merge_sweep_shards(const std::vector<std::string>& shard_dirs, const std::string& out,
                        bool allow_partial) {
  if (shard_dirs.empty()) throw UsageError("merge: no shard directories");
  BatchOptions o;
  o.merge = shard_dirs;
  o.out = out;
  o.allow_partial = allow_partial;
  o.quiet = true;
  batch_command(o);
}

ResultsTable read_sweep_results(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "results.csv";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError(file.string() + ": no results there (expected a sweep's directory)");
  std::stringstream text;
  text << in.rdbuf();
  return read_results_table(text.str(), file.string());
}

}  // namespace hunt
