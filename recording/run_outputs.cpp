#include "recording/run_outputs.h"

#include "io/world_writer.h"
#include "output/output_path.h"
#include "output/temp_names.h"
#include "recording/trace_budget.h"
#include "hunt/errors.h"
#include "strategies/catalog.h"

namespace hunt {

namespace {

// The directory made (MadeDirs has noted what was missing), locked, and cleared of the
// temporaries a killed run left (their processes are gone: we hold the lock).
OutputLock make_and_lock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError(dir.string() + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : ""));
  OutputLock lock = OutputLock::acquire(dir.string());
  remove_stale_temps(lock);
  return lock;
}

}  // namespace

RunOutputs::RunOutputs(const WorldSpec& spec, const std::filesystem::path& dir, bool trace_sensors,
                       std::optional<uint64_t> max_bytes)
    : RunOutputs(spec, dir, TraceOptions{true, trace_sensors}, max_bytes, episode_columns(spec)) {}

RunOutputs::RunOutputs(const WorldSpec& spec, const std::filesystem::path& dir, TraceOptions trace,
                       std::optional<uint64_t> max_bytes, EpisodeColumns columns)
    : dir_(dir),
      budget_(output_budget(dir.string(), max_bytes)),
      cols_(std::move(columns)),
      trace_options_(trace),
      // The trace's size is bounded before anything is made (recording/trace_budget.h).
      trace_limit_(trace.write
                       ? check_trace_fits(trace_size_bound(spec, cols_.team.size(),
                                                           cols_.evader.size(), trace.sensors),
                                          budget_.limit(), dir.string(), kMaxTraceBytes,
                                          max_bytes && *max_bytes == budget_.limit())
                       : 0),
      made_(dir),
      lock_(make_and_lock(dir)),
      shapes_(output_child(dir, "shapes.csv", "output"), &budget_),
      fan_(output_child(dir, "fan.csv", "output"), &budget_),
      geometry_(&shapes_, &fan_),
      chain_(nullptr, nullptr) {
  if (!trace.write) return;
  trace_file_.emplace(output_child(dir, "trace.csv", "output").string());
  writer_.emplace(*trace_file_, cols_.team, cols_.evader, trace.sensors);
  writer_->set_byte_limit(trace_limit_);
  writer_->set_budget(&budget_);
  chain_ = ChainRecorder(&*writer_, &geometry_);
}

Recorder& RunOutputs::recorder() { return chain_; }

TraceWriter& RunOutputs::trace() {
  if (!writer_) throw std::logic_error("RunOutputs::trace: this run writes no trace");
  return *writer_;
}

void RunOutputs::finish(const WorldSpec& spec, const std::string& summary_json) {
  // The resolved world (every override, default and draw applied, no randomize block): what
  // `hunt render DIR` reads, and a world that runs this episode again.
  const std::string world = world_to_yaml(spec, &strategy_catalog());
  world_.emplace(output_child(dir_, "world.yaml", "output").string());
  budget_.take(world.size(), world_->path());
  world_->write(world);
  summary_.emplace(output_child(dir_, "summary.json", "output").string());
  budget_.take(summary_json.size(), summary_->path());
  summary_->write(summary_json);
  if (trace_file_) trace_file_->finish();
  shapes_.finish();
  fan_.finish();
  world_->finish();
  summary_->finish();
}

void RunOutputs::commit() {
  // summary.json last: a directory with a new summary has the new trace and world beside it.
  if (trace_file_) {
    trace_file_->commit();
  } else {
    // No trace this time: an earlier run's would describe another episode.
    const std::filesystem::path old = output_child(dir_, "trace.csv", "output");
    std::error_code ec;
    std::filesystem::remove(old, ec);
    if (ec)
      throw UsageError(old.string() +
                       ": cannot remove the earlier run's trace (this run writes "
                       "none): " +
                       ec.message());
  }
  shapes_.commit();
  fan_.commit();
  world_->commit();
  summary_->commit();
  made_.keep();
}

}  // namespace hunt
