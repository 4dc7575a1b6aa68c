#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/episode.h"
#include "apps/frames_recorder.h"
#include "apps/narrated_episode.h"
#include "apps/summary.h"
#include "apps/trace_writer.h"
#include "apps/trajectory_fingerprint.h"
#include "core/world_loader.h"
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
    if (o.frames.video && !ffmpeg_available())
      throw UsageError("--video needs ffmpeg on PATH (e.g. apt-get install ffmpeg); "
                       "run without --video for the PNG frames only");
  }
  const WorldSpec spec = load_world_for_run(o.world, o.sets, o.strategy, o.seed);
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("out") / spec.name
                                                  : std::filesystem::path(o.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw UsageError("--out " + out.string() + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : ""));

  const EpisodeColumns cols = episode_columns(spec);
  AtomicFile trace((out / "trace.csv").string());
  TraceWriter writer(trace, cols.team, cols.evader, o.trace_sensors);
  // Rendering is off unless --frames: then nothing of GL is created or touched.
  std::unique_ptr<FramesRecorder> recorder;
  if (frames)
    recorder = std::make_unique<FramesRecorder>(spec, *frames, (out / "frames").string(), &writer);
  LiveEpisode episode(spec);
  // --trace-sensors: the writer scans the episode's own physics world as each row is recorded.
  if (o.trace_sensors) writer.set_physics(&episode.physics());
  TrajectoryFingerprint fingerprint(episode.recorder(recorder ? static_cast<Recorder*>(recorder.get()) : &writer));
  episode.simulation().run(&fingerprint);
  EpisodeResult r = episode.result();
  r.fingerprint = fingerprint.finish(r);
  if (recorder) recorder->finish(r.outcome);
  const std::string summary = summary_json(spec, r, !o.reproducible);
  trace.commit();
  // The resolved world (every override, default and draw applied, no randomize block): what
  // `hunt render DIR` reads, and a world that runs this episode again.
  write_file_atomic((out / "world.yaml").string(), world_to_yaml(spec, &strategy_catalog()));
  write_file_atomic((out / "summary.json").string(), summary);
  if (!o.quiet) std::cout << summary;
  if (recorder) {
    if (o.frames.video) encode_video((out / "frames").string(), (out / "frames.mp4").string());
    if (!o.quiet)
      std::cerr << "hunt: " << recorder->frames() << " frames in " << (out / "frames").string()
                << (o.frames.video ? " and " + (out / "frames.mp4").string() : std::string()) << "\n";
  }
  return 0;
}

}  // namespace hunt
