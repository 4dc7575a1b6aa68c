// `hunt render DIR`: the frames of an earlier `hunt run` from DIR/trace.csv and the world it
// ran (DIR/world.yaml, the resolved world `hunt run` writes; for older runs, summary.json's
// world_file and seed). Same pipeline as `hunt run --frames`, so the same options give the
// same frames.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "output/atomic_file.h"
#include "apps/commands.h"
#include "render/text.h"
#include "render/frames_recorder.h"
#include "recording/trace_budget.h"
#include "output/output_lock.h"
#include "output/regular_file.h"
#include "output/staged_dir.h"
#include "output/temp_names.h"
#include "recording/fan_reader.h"
#include "recording/shapes_reader.h"
#include "recording/trace_reader.h"
#include "hunt/world_loader.h"
#include "io/recorded_world.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

std::optional<Outcome> outcome_from(const std::string& s) {
  for (Outcome o : {Outcome::Running, Outcome::Captured, Outcome::Timeout, Outcome::GoalReached,
                    Outcome::Escaped})
    if (s == to_string(o)) return o;
  return std::nullopt;
}

}  // namespace

int render_command(const RenderOptions& o) {
  const fs::path dir(o.dir);
  if (!fs::is_regular_file(dir / "trace.csv"))
    throw UsageError(o.dir + ": no trace.csv here (expected the output directory of `hunt run`)");
  const FrameSettings settings = frame_settings(o.frames);
  render::default_font();  // a missing font: exit 2 before anything is written
  if (o.frames.video && !ffmpeg_available())
    throw UsageError(
        "--video needs ffmpeg on PATH (e.g. apt-get install ffmpeg); "
        "run without --video for the PNG frames only");

  nlohmann::json summary;
  if (std::error_code ec; fs::exists(fs::symlink_status(dir / "summary.json", ec))) {
    // A FIFO or device planted as summary.json is refused without blocking or reading it.
    const std::string text =
        read_regular_file_or_throw(dir / "summary.json", "summary.json", uint64_t{64} << 20);
    try {
      summary = nlohmann::json::parse(text);
    } catch (const std::exception&) {
      summary = nullptr;
    }
  }
  WorldSpec spec;
  if (fs::is_regular_file(dir / "world.yaml")) {
    spec = load_recorded_world((dir / "world.yaml").string(), {});
  } else if (summary.is_object() && summary.contains("world_file") &&
             summary["world_file"].is_string()) {
    std::cerr << "hunt: warning: " << o.dir << " has no world.yaml; using "
              << summary["world_file"].get<std::string>()
              << " (overrides given to that run with --set are not known)\n";
    spec = load_recorded_world(summary["world_file"].get<std::string>(), {});
  } else {
    throw UsageError(o.dir + ": no world.yaml and no summary.json naming the world");
  }
  std::optional<Outcome> outcome;
  if (summary.is_object() && summary.contains("outcome") && summary["outcome"].is_string())
    outcome = outcome_from(summary["outcome"].get<std::string>());

  // A malformed trace is found before anything is written, and before the pipeline clears
  // the frames of an earlier render: the whole file is read once first.
  int last_step = 0;
  try {
    TraceReader check((dir / "trace.csv").string());
    ShapesReader shapes((dir / "shapes.csv").string());  // the strategy's circles and lines
    FanReader fan((dir / "fan.csv").string());           // the evader's directions
    std::vector<TraceRow> rows;
    while (check.next_step(rows)) {
      SceneFrame f = scene_frame_from_rows(spec, rows);
      shapes.fill(f);
      fan.fill(f);
      last_step = f.step;
    }
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  check_frame_count(last_step, settings.every);

  fs::path frames_dir = o.out.empty() ? dir / "frames" : fs::path(o.out);
  // "f/" is f; "." and ".." are named by their absolute path (their parent holds the staging).
  if (frames_dir.filename() == "." || frames_dir.filename() == ".." ||
      frames_dir.filename().empty())
    frames_dir = fs::absolute(frames_dir).lexically_normal();
  if (frames_dir.filename().empty() && frames_dir != frames_dir.root_path())
    frames_dir = frames_dir.parent_path();
  // The frames' parent holds the staging directory and frames.mp4; it is locked, so a run or
  // another render writing there is refused (the default: DIR itself).
  fs::path parent = frames_dir.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw UsageError("--out " + o.out + ": cannot create " + parent.string() +
                     (ec ? ": " + ec.message() : ""));
  const OutputLock lock = OutputLock::acquire(parent.string());
  remove_stale_temps(lock);

  // Drawn into a staging directory: the earlier frames stay until the new ones are all there.
  // The frames and the video may take the free space there, or --max-bytes.
  ByteBudget budget = output_budget(parent.string(), o.max_bytes);
  StagedDir stage(frames_dir.string());
  FramePipeline pipeline(spec, settings, stage.path(), &budget);
  try {
    TraceReader reader((dir / "trace.csv").string());
    ShapesReader shapes((dir / "shapes.csv").string());
    FanReader fan((dir / "fan.csv").string());
    std::vector<TraceRow> rows;
    while (reader.next_step(rows)) {
      SceneFrame f = scene_frame_from_rows(spec, rows);
      shapes.fill(f);
      fan.fill(f);
      pipeline.push(std::move(f));
    }
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  pipeline.finish(outcome);
  std::unique_ptr<AtomicFile> video;
  if (o.frames.video) {
    video =
        std::make_unique<AtomicFile>((parent / (frames_dir.filename().string() + ".mp4")).string());
    encode_video(stage.path(), *video, &budget);
  }
  stage.commit(kFrameFileRegex);
  if (video) video->commit();
  if (!o.quiet)
    std::cout << "hunt: " << pipeline.frames() << " frames in " << frames_dir.string() << "\n";
  return 0;
}

}  // namespace hunt
