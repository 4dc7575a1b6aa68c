#include "recording/run_outputs.h"

#include "io/world_writer.h"
#include "output/output_path.h"
#include "output/output_set.h"
#include "recording/trace_budget.h"
#include "hunt/errors.h"
#include "strategies/catalog.h"

namespace hunt {

namespace {

// The directory made (MadeDirs has noted what was missing) and held by its descriptor.
OutputDir make_dir(const std::filesystem::path& dir) {
  OutputDir d = OutputDir::open(dir, /*create=*/true);
  return d;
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
      out_(make_dir(dir)),
      // Locked (a second writer is refused), and cleared of the temporaries a killed run's
      // manifest names (output/output_lock.h).
      lock_(OutputLock::acquire(out_)),
      shapes_((out_.attach(lock_), out_), &budget_),
      fan_(out_, &budget_),
      geometry_(&shapes_, &fan_),
      chain_(nullptr, nullptr) {
  // Every name this run replaces is checked before it starts: a link, or a directory where a
  // file goes, is refused now rather than after the episode.
  for (const char* name : {"trace.csv", "world.yaml", "summary.json"}) out_.require_file_slot(name);
  if (!trace.write) return;
  trace_file_.emplace(out_, "trace.csv");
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
  world_.emplace(out_, "world.yaml");
  budget_.take(world.size(), world_->path());
  world_->write(world);
  summary_.emplace(out_, "summary.json");
  budget_.take(summary_json.size(), summary_->path());
  summary_->write(summary_json);
  if (trace_file_) trace_file_->finish();
  shapes_.finish();
  fan_.finish();
  world_->finish();
  summary_->finish();
}

void RunOutputs::commit(StagedDir* frames, AtomicFile* video) {
  OutputSet set(out_);
  if (frames) set.add(*frames);
  if (video) set.add(*video);
  // No trace this time: an earlier run's would describe another episode.
  if (trace_file_)
    set.add(*trace_file_);
  else
    set.remove("trace.csv");
  shapes_.add_to(set);
  fan_.add_to(set);
  set.add(*world_);
  set.add(*summary_);  // last: a directory with a new summary has the new trace and world
  set.commit();
  made_.keep();
}

}  // namespace hunt
