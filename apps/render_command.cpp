// `hunt render DIR`: the frames of an earlier `hunt run` from DIR/trace.csv and the world it
// ran (DIR/world.yaml, the resolved world `hunt run` writes; for older runs, summary.json's
// world_file and seed). Same pipeline as `hunt run --frames`, so the same options give the
// same frames.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/frames_recorder.h"
#include "apps/trace_reader.h"
#include "core/world_loader.h"
#include "strategies/catalog.h"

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
  if (o.frames.video && !ffmpeg_available())
    throw UsageError("--video needs ffmpeg on PATH (e.g. apt-get install ffmpeg); "
                     "run without --video for the PNG frames only");

  nlohmann::json summary;
  if (std::ifstream in(dir / "summary.json"); in) {
    try {
      summary = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      summary = nullptr;
    }
  }
  WorldSpec spec;
  if (fs::is_regular_file(dir / "world.yaml")) {
    spec = load_world_file((dir / "world.yaml").string(), {}, strategy_catalog());
  } else if (summary.is_object() && summary.contains("world_file") && summary["world_file"].is_string()) {
    std::cerr << "hunt: warning: " << o.dir << " has no world.yaml; using "
              << summary["world_file"].get<std::string>()
              << " (overrides given to that run with --set are not known)\n";
    spec = load_world_file(summary["world_file"].get<std::string>(), {}, strategy_catalog());
  } else {
    throw UsageError(o.dir + ": no world.yaml and no summary.json naming the world");
  }
  if ((settings.overlays.circles || settings.overlays.fan) && !o.quiet)
    std::cerr << "hunt: note: the circles and fan overlays come from the strategies' decisions, "
                 "which trace.csv does not hold; only `hunt run --frames` draws them\n";

  std::optional<Outcome> outcome;
  if (summary.is_object() && summary.contains("outcome") && summary["outcome"].is_string())
    outcome = outcome_from(summary["outcome"].get<std::string>());

  // A malformed trace is found before anything is written, and before the pipeline clears
  // the frames of an earlier render: the whole file is read once first.
  try {
    TraceReader check((dir / "trace.csv").string());
    std::vector<TraceRow> rows;
    while (check.next_step(rows)) (void)scene_frame_from_rows(spec, rows);
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }

  const fs::path frames_dir = o.out.empty() ? dir / "frames" : fs::path(o.out);
  FramePipeline pipeline(spec, settings, frames_dir.string());
  try {
    TraceReader reader((dir / "trace.csv").string());
    std::vector<TraceRow> rows;
    while (reader.next_step(rows)) pipeline.push(scene_frame_from_rows(spec, rows));
  } catch (const TraceError& e) {
    throw UsageError(e.what());
  }
  pipeline.finish(outcome);
  if (o.frames.video) {
    fs::path fd = frames_dir;
    if (fd.filename().empty()) fd = fd.parent_path();
    encode_video(fd.string(), (fd.parent_path() / (fd.filename().string() + ".mp4")).string());
  }
  if (!o.quiet)
    std::cout << "hunt: " << pipeline.frames() << " frames in " << frames_dir.string() << "\n";
  return 0;
}

}  // namespace hunt
