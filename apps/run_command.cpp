#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "output/atomic_file.h"
#include "apps/commands.h"
#include "apps/strategy_hint.h"
#include "render/text.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "render/frames_recorder.h"
#include "engine/narrated_episode.h"
#include "output/output_path.h"
#include "recording/run_outputs.h"
#include "output/staged_dir.h"
#include "engine/summary.h"
#include "engine/text_rules.h"
#include "engine/trajectory_fingerprint.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

namespace hunt {

std::string strategy_option(const std::optional<std::string>& strategy) {
  if (!strategy) return "";
  if (const std::string p = strategy_name_problem(*strategy); !p.empty())
    throw UsageError(p[0] == '\'' ? "--strategy " + p : "--strategy '" + *strategy + "': " + p);
  return *strategy;
}

WorldSpec load_world_for_run(const std::string& path, const std::vector<std::string>& sets,
                             const std::string& strategy, std::optional<uint64_t> seed) {
  std::vector<std::string> overrides = sets;
  // --strategy is an override like any other, so it gets the same validation.
  if (!strategy.empty()) overrides.push_back("team.strategy=" + strategy);
  const WorldTemplate world = [&] {
    try {
      return WorldTemplate::from_file(path, overrides, strategy_catalog());
    } catch (const InputError& e) {
      throw with_strategy_hint(e, path);  // an unknown strategy: which plugin would make it known
    }
  }();
  // A world with randomize entries is drawn for the run's seed: `hunt run` and `hunt probe`
  // at one seed see the same episode as `hunt batch` does.
  WorldSpec spec = world.randomized() ? world.draw(seed ? *seed : world.base().seed) : world.base();
  if (!world.randomized() && seed) spec.seed = *seed;
  // The world's `narrative:` names one the apps know and it fits, before anything runs.
  check_world_narrative(spec);
  return spec;
}

std::string run_line(const EpisodeResult& r, const std::filesystem::path& out, bool trace,
                     std::optional<int> frames, bool video) {
  std::string files = "summary.json, world.yaml";
  if (trace) files += ", trace.csv";
  if (frames) files += ", frames/ (" + std::to_string(*frames) + " PNG)";
  if (video) files += ", frames.mp4";
  return std::string(to_string(r.outcome)) + " after " + std::to_string(r.steps) + " steps; " +
         out.string() + ": " + files;
}

int run_command(const RunOptions& o) {
  if (o.no_trace && o.trace_sensors)
    throw UsageError(
        "run: --trace-sensors adds columns to trace.csv, which --no-trace does not write");
  // Frame options are checked before anything runs or is written (exit 2, nothing written).
  std::optional<FrameSettings> frames;
  if (o.frames.frames) {
    frames = frame_settings(o.frames);
    render::default_font();  // a missing font: exit 2 before anything is written
    if (o.frames.video && !ffmpeg_available())
      throw UsageError(
          "--video needs ffmpeg on PATH (e.g. apt-get install ffmpeg); "
          "run without --video for the PNG frames only");
  }
  const WorldSpec spec = load_world_for_run(o.world, o.sets, strategy_option(o.strategy), o.seed);
  const std::filesystem::path out = o.out.empty()
                                        ? output_child("out", spec.name, "the world's name")
                                        : std::filesystem::path(o.out);
  // The outputs together may take the free space of the directory (or of its nearest existing
  // parent) or --max-bytes, and a run whose trace cannot fit is refused before anything is made
  // (recording/run_outputs.h). So is a run of more frames than a directory should hold.
  if (frames) check_frame_count(spec.max_steps, frames->every);
  RunOutputs outputs(spec, out, TraceOptions{!o.no_trace, o.trace_sensors}, o.max_bytes,
                     episode_columns(spec));
  // Rendering is off unless --frames: then nothing of GL is created or touched. The frames are
  // drawn into a staging directory and replace the earlier ones only with the other outputs.
  const std::filesystem::path frames_dir = output_child(out, "frames", "output");
  std::unique_ptr<StagedDir> frames_stage;
  std::unique_ptr<FramesRecorder> recorder;
  if (frames) {
    // A link or a file at DIR/frames (or DIR/frames.mp4) is refused before the run starts.
    if (o.frames.video) outputs.out().require_file_slot("frames.mp4");
    frames_stage = std::make_unique<StagedDir>(outputs.out(), "frames");
    recorder = std::make_unique<FramesRecorder>(spec, *frames, frames_stage->path(),
                                                &outputs.recorder(), &outputs.budget());
  }
  Episode episode(spec);
  parts_of(episode)
      .world.disable_snapshots();  // nobody snapshots it: memory stays flat in long runs
  // --trace-sensors: the writer scans the episode's own physics world as each row is recorded.
  if (o.trace_sensors) outputs.trace().set_physics(&parts_of(episode).world);
  episode.set_recorder(recorder ? static_cast<Recorder*>(recorder.get()) : &outputs.recorder());
  episode.run();
  const EpisodeResult r = episode.result();
  if (recorder) recorder->finish(r.outcome);
  const std::string summary = summary_json(spec, r, !o.reproducible);

  // Every output is written whole first; only then are they renamed into place, so a failure
  // anywhere before leaves the earlier summary, world, trace and frames together as they were.
  outputs.finish(spec, summary);
  std::unique_ptr<AtomicFile> video;
  if (recorder && o.frames.video) {
    video = std::make_unique<AtomicFile>(outputs.out(), "frames.mp4");
    encode_video(frames_stage->path(), *video, &outputs.budget());
  }
  // The frames go with the set when DIR/frames holds only frames (or is not there); a frames
  // directory that also holds files of yours gets its frames replaced one by one first.
  if (frames_stage && !frames_stage->switchable_whole(kFrameFileRegex)) {
    frames_stage->commit(kFrameFileRegex);
    frames_stage.reset();
  }
  outputs.commit(frames_stage.get(), video.get());

  if (o.json)
    std::cout << summary;
  else if (!o.quiet)
    std::cout << run_line(r, out, !o.no_trace,
                          recorder ? std::optional<int>(recorder->frames()) : std::nullopt,
                          o.frames.video)
              << "\n";
  return 0;
}

}  // namespace hunt
