// The outputs of one run in a directory (trace.csv, shapes.csv, fan.csv, world.yaml, summary.json),
// as `hunt run` and hunt::write_run make them: checked before anything exists (the trace's bound
// against the budget), the missing directories made and taken away again on failure, the directory
// locked (a second writer is refused) and cleared of a killed run's temporaries, every file written
// whole before any replaces the earlier one, summary.json last. What else a run writes (frames,
// the video) goes between finish() and commit(), charged to the same budget. Without a trace
// (`hunt run --no-trace`) there is no trace.csv: an earlier one in the directory is removed
// when the others are switched in, so the directory never pairs this run's summary with
// another run's trace.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "output/byte_budget.h"
#include "hunt/world_spec.h"
#include "output/atomic_file.h"
#include "engine/run_episode.h"
#include "output/made_dirs.h"
#include "output/output_dir.h"
#include "output/output_lock.h"
#include "output/staged_dir.h"
#include "engine/chain_recorder.h"
#include "recording/fan_writer.h"
#include "recording/shapes_writer.h"
#include "recording/trace_writer.h"

namespace hunt {

// What a run writes besides world.yaml and summary.json.
struct TraceOptions {
  bool write = true;     // false: no trace.csv (and an earlier run's is removed with the commit)
  bool sensors = false;  // s0..s8 on every row (`hunt run --trace-sensors`)
};

class RunOutputs {
 public:
  // Throws UsageError (nothing made) for an unusable directory or a trace that cannot fit.
  RunOutputs(const WorldSpec& spec, const std::filesystem::path& dir, bool trace_sensors,
             std::optional<uint64_t> max_bytes);
  // The same for a run whose team is not the strategy spec.team names (a Python object driving
  // it): `columns` are the extra trace columns its strategies fill.
  RunOutputs(const WorldSpec& spec, const std::filesystem::path& dir, TraceOptions trace,
             std::optional<uint64_t> max_bytes, EpisodeColumns columns);
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  // The recorder of the run: the trace writer and the debug geometry's writers (shapes.csv,
  // fan.csv) (with TraceOptions::write false, a recorder that writes nothing).
  Recorder& recorder();
  // The trace writer (throws std::logic_error without a trace).
  TraceWriter& trace();
  ByteBudget& budget() { return budget_; }
  const std::filesystem::path& dir() const { return dir_; }

  // world.yaml (the resolved world) and summary.json, written aside, then every file flushed.
  void finish(const WorldSpec& spec, const std::string& summary_json);
  // Switches them in as one set (output/output_set.h), with the frames and the video a run
  // made beside them when given, summary.json last; keeps the directories made. On a failure
  // the directory holds the earlier set whole.
  void commit(StagedDir* frames = nullptr, AtomicFile* video = nullptr);
  // The output directory, held by its descriptor (output/output_dir.h).
  const OutputDir& out() const { return out_; }

 private:
  std::filesystem::path dir_;
  ByteBudget budget_;
  EpisodeColumns cols_;
  TraceOptions trace_options_;
  uint64_t trace_limit_;
  MadeDirs made_;
  OutputDir out_;
  OutputLock lock_;
  std::optional<AtomicFile> trace_file_;
  std::optional<TraceWriter> writer_;
  ShapesWriter shapes_;
  FanWriter fan_;
  ChainRecorder geometry_;  // shapes_, then fan_
  ChainRecorder chain_;     // writer_, then geometry_
  std::optional<AtomicFile> world_, summary_;
};

}  // namespace hunt
