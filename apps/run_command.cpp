#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "sim/atomic_file.h"
#include "apps/commands.h"
#include "render/text.h"
#include "sim/episode.h"
#include "sim/episode_parts.h"
#include "sim/made_dirs.h"
#include "apps/frames_recorder.h"
#include "sim/narrated_episode.h"
#include "sim/output_lock.h"
#include "sim/output_path.h"
#include "apps/staged_dir.h"
#include "sim/summary.h"
#include "sim/temp_names.h"
#include "sim/trace_budget.h"
#include "sim/trace_writer.h"
#include "sim/trajectory_fingerprint.h"
#include "hunt/world_loader.h"
#include "core/world_writer.h"
#include "strategies/catalog.h"

namespace hunt {

WorldSpec load_world_for_run(const std::string& path, const std::vector<std::string>& sets,
                             const std::string& strategy, std::optional<uint64_t> seed) {
  std::vector<std::string> overrides = sets;
  // --strategy is an override like any other, so it gets the same validation.
  if (!strategy.empty()) overrides.push_back("team.strategy=" + strategy);
  const WorldTemplate world = WorldTemplate::from_file(path, overrides, strategy_catalog());
  // A world with randomize entries is drawn for the run's seed: `hunt run` and `hunt probe`
  // at one seed see the same episode as `hunt batch` does.
  WorldSpec spec = world.randomized() ? world.draw(seed ? *seed : world.base().seed) : world.base();
  if (!world.randomized() && seed) spec.seed = *seed;
  // The world's `narrative:` names one the apps know and it fits, before anything runs.
  check_world_narrative(spec);
  return spec;
}

int run_command(const RunOptions& o) {
  // Frame options are checked before anything runs or is written (exit 2, nothing written).
  std::optional<FrameSettings> frames;
  if (o.frames.frames) {
    frames = frame_settings(o.frames);
    render::default_font();  // a missing font: exit 2 before anything is written
    if (o.frames.video && !ffmpeg_available())
      throw UsageError("--video needs ffmpeg on PATH (e.g. apt-get install ffmpeg); "
                       "run without --video for the PNG frames only");
  }
  const WorldSpec spec = load_world_for_run(o.world, o.sets, o.strategy, o.seed);
  const std::filesystem::path out =
      o.out.empty() ? output_child("out", spec.name, "the world's name") : std::filesystem::path(o.out);
  // The outputs together may take the free space of the directory (or of its nearest existing
  // parent) or --max-bytes; the trace's size is bounded before anything is made, and a run
  // whose trace cannot fit is refused. So is a run of more frames than a directory should hold.
  if (frames) check_frame_count(spec.max_steps, frames->every);
  ByteBudget budget = output_budget(out.string(), o.max_bytes);
  const EpisodeColumns cols = episode_columns(spec);
  const uint64_t trace_limit = check_trace_fits(
      trace_size_bound(spec, cols.team.size(), cols.evader.size(), o.trace_sensors), budget.limit(),
      out.string(), kMaxTraceBytes, o.max_bytes && *o.max_bytes == budget.limit());
  // The directories this run makes are taken away again if it fails before its outputs are
  // in place (a world only the run finds bad, say), so that a refused run leaves nothing.
  MadeDirs made(out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw UsageError("--out " + out.string() + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : ""));
  // One writer at a time: a second `hunt run` into this directory is refused (exit 2). Under the
  // lock, temporaries left by a killed run are removed.
  const OutputLock lock = OutputLock::acquire(out.string());
  remove_stale_temps(lock);

  AtomicFile trace(output_child(out, "trace.csv", "output").string());
  TraceWriter writer(trace, cols.team, cols.evader, o.trace_sensors);
  writer.set_byte_limit(trace_limit);
  writer.set_budget(&budget);
  // Rendering is off unless --frames: then nothing of GL is created or touched. The frames are
  // drawn into a staging directory and replace the earlier ones only with the other outputs.
  const std::filesystem::path frames_dir = output_child(out, "frames", "output");
  std::unique_ptr<StagedDir> frames_stage;
  std::unique_ptr<FramesRecorder> recorder;
  if (frames) {
    frames_stage = std::make_unique<StagedDir>(frames_dir.string());
    recorder = std::make_unique<FramesRecorder>(spec, *frames, frames_stage->path(), &writer, &budget);
  }
  Episode episode(spec);
  episode.parts().world.disable_snapshots();  // nobody snapshots it: memory stays flat in long runs
  // --trace-sensors: the writer scans the episode's own physics world as each row is recorded.
  if (o.trace_sensors) writer.set_physics(&episode.parts().world);
  episode.set_recorder(recorder ? static_cast<Recorder*>(recorder.get()) : &writer);
  episode.run();
  const EpisodeResult r = episode.result();
  if (recorder) recorder->finish(r.outcome);
  const std::string summary = summary_json(spec, r, !o.reproducible);

  // Every output is written whole first; only then are they renamed into place, so a failure
  // anywhere before leaves the earlier summary, world, trace and frames together as they were.
  // The resolved world (every override, default and draw applied, no randomize block): what
  // `hunt render DIR` reads, and a world that runs this episode again.
  AtomicFile world(output_child(out, "world.yaml", "output").string());
  const std::string world_text = world_to_yaml(spec, &strategy_catalog());
  budget.take(world_text.size(), world.path());
  world.write(world_text);
  AtomicFile summary_file(output_child(out, "summary.json", "output").string());
  budget.take(summary.size(), summary_file.path());
  summary_file.write(summary);
  std::unique_ptr<AtomicFile> video;
  if (recorder && o.frames.video) {
    video = std::make_unique<AtomicFile>(output_child(out, "frames.mp4", "output").string());
    encode_video(frames_stage->path(), *video, &budget);
  }
  trace.finish();
  world.finish();
  summary_file.finish();
  // summary.json last: a directory with a new summary has the new trace and world beside it.
  if (frames_stage) frames_stage->commit(kFrameFileRegex);
  if (video) video->commit();
  trace.commit();
  world.commit();
  summary_file.commit();
  made.keep();

  if (!o.quiet) std::cout << summary;
  if (recorder && !o.quiet)
    std::cerr << "hunt: " << recorder->frames() << " frames in " << frames_dir.string()
              << (o.frames.video ? " and " + (out / "frames.mp4").string() : std::string()) << "\n";
  return 0;
}

}  // namespace hunt
