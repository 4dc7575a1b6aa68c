// Frames of a run: live (FramesRecorder, a Recorder beside the trace writer) or afterwards
// from a saved trace (render_command.cpp). Both feed the same FramePipeline with SceneFrames
// built from the same numbers — the live path rounds poses, headings and ideal points through
// the very text trace.csv holds — so `hunt render DIR` redraws `hunt run --frames` exactly.
//
// Which steps: 0, K, 2K, ... (--every K) and always the last step, which also shows the
// outcome. Frames are named by their step (frame_000400.png is step 400; with --every 100 the
// files are frame_000000.png, frame_000100.png, ...), so a frame is found from a step and a
// video encoder takes them with a glob in name order; the step is also in each frame's header.
//
// The sensors overlay needs sector readings: the pipeline keeps its own Box2D world of the
// spec, moves the agents to the drawn poses and scans there, so both paths draw the readings
// at the drawn pose. The circles and fan overlays come from the strategies' decisions, which
// the run directory holds beside trace.csv (shapes.csv, fan.csv), as the live path draws them.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "output/atomic_file.h"
#include "hunt/errors.h"
#include "render/frame_options.h"
#include "output/byte_budget.h"
#include "engine/simulation.h"
#include "hunt/world_spec.h"
#include "render/frame_writer.h"
#include "render/scene.h"

namespace hunt {

namespace physics {
class Box2dWorld;
}

// The names frames are written under (frame_<step>.png): what an earlier render's frames
// directory holds, and what a new render replaces.
inline constexpr const char* kFrameFileRegex = R"(frame_\d{6,}\.png)";

// Parsed, validated frame settings.
struct FrameSettings {
  int every = 1;
  int width = 800, height = 800;
  render::Overlays overlays;
};

// Validates the command-line strings (UsageError on a bad --every, --size or --overlay).
FrameSettings frame_settings(const FrameCliOptions& o);
// The most frames one run or render may write: a directory of more files is no longer a
// movie anyone steps through, and each frame is a file (--every K thins them out).
constexpr int kMaxFrames = 100000;
// The frames of steps 0..last_step with --every K: 0, K, 2K, ... and the last step.
uint64_t frame_count(int last_step, int every);
// UsageError (before anything is drawn or written) when frame_count passes kMaxFrames,
// naming the count, the limit and the --every that fits.
void check_frame_count(int last_step, int every);
// The frame sizes --size accepts (each side, in pixels). At 8192x8192 one RGBA frame is 256 MiB,
// and the pipeline holds several at once (the encoder queue): larger would only exhaust memory.
constexpr int kMinFrameSide = 16, kMaxFrameSide = 8192;
// "WxH" → (W, H); UsageError unless both are decimal integers within 16..8192.
std::pair<int, int> parse_size(const std::string& s);

class FramePipeline {
 public:
  // Frames go to `dir` (created; earlier frame_*.png there are removed first). Each PNG is
  // charged to `budget` when given (output/byte_budget.h).
  FramePipeline(const WorldSpec& spec, const FrameSettings& settings, const std::string& dir,
                ByteBudget* budget = nullptr);
  ~FramePipeline();
  // Every step, in order.
  void push(render::SceneFrame frame);
  // Draws the last pushed step (always) with the outcome; waits for the files.
  void finish(std::optional<Outcome> outcome);
  int frames() const { return writer_.frames(); }
  uint64_t bytes() const { return writer_.bytes(); }

 private:
  void draw(render::SceneFrame& f);

  const WorldSpec& spec_;
  FrameSettings settings_;
  render::SceneOptions scene_;
  render::Trails trails_;
  std::optional<render::SceneFrame> pending_;
  std::unique_ptr<physics::Box2dWorld> physics_;  // sensors overlay only
  render::FrameWriter writer_;
  bool finished_ = false;
};

// The live path: forwards every record to `next` (the trace writer), then feeds the pipeline.
class FramesRecorder final : public Recorder {
 public:
  FramesRecorder(const WorldSpec& spec, const FrameSettings& settings, const std::string& dir,
                 Recorder* next, ByteBudget* budget = nullptr);
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  void finish(Outcome outcome) { pipeline_.finish(outcome); }
  int frames() const { return pipeline_.frames(); }
  uint64_t bytes() const { return pipeline_.bytes(); }

 private:
  Recorder* next_;
  FramePipeline pipeline_;
};

// Numbers as trace.csv writes and reads them back (shared by both paths).
double trace_float(double v);     // a position: fmt_float, parsed
double trace_double12(double v);  // a heading in degrees or an ideal coordinate
double trace_time(double v);      // step × dt: fmt_double12, parsed

// The scene frame of a live state, with the trace's rounding and state names.
render::SceneFrame scene_frame_from_state(const WorldSpec& spec, const SimState& state,
                                          const TickRecord& tick);

// ffmpeg on PATH (searched like a shell does).
bool ffmpeg_available();
// Encodes DIR/frame_*.png, in name (= step) order, into `mp4`'s temporary file; the caller
// commits it (with the outputs it goes with). Throws std::runtime_error; with a `budget`,
// ffmpeg is held to what is left of it (-fs) and a video that reaches that is
// OutputBudgetError.
void encode_video(const std::string& frames_dir, AtomicFile& mp4, ByteBudget* budget = nullptr,
                  int fps = 25);
// The same, committed at once.
void encode_video(const std::string& frames_dir, const std::string& mp4, int fps = 25);

}  // namespace hunt
