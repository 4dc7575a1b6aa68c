#include "render/frames_recorder.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <stdexcept>
#include <vector>

#include "engine/number_format.h"
#include "recording/fan_writer.h"
#include "recording/shapes_writer.h"
#include "physics/box2d_world.h"

extern char** environ;

namespace hunt {

namespace fs = std::filesystem;

std::pair<int, int> parse_size(const std::string& s) {
  // from_chars, not sscanf("%d"): an out-of-range width (4294967312) is refused, never
  // wrapped into a small one.
  const std::string usage = "--size " + s + ": expected WIDTHxHEIGHT, e.g. 800x800";
  const size_t x = s.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= s.size()) throw UsageError(usage);
  auto number = [&](const char* b, const char* e) {
    long long v = 0;
    if (b == e || !std::isdigit(static_cast<unsigned char>(*b))) throw UsageError(usage);
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range)
      throw UsageError("--size " + s + ": width and height must be within " +
                       std::to_string(kMinFrameSide) + ".." + std::to_string(kMaxFrameSide));
    if (r.ec != std::errc() || r.ptr != e) throw UsageError(usage);
    return v;
  };
  const long long w = number(s.data(), s.data() + x);
  const long long h = number(s.data() + x + 1, s.data() + s.size());
  if (w < kMinFrameSide || h < kMinFrameSide || w > kMaxFrameSide || h > kMaxFrameSide)
    throw UsageError("--size " + s + ": width and height must be within " +
                     std::to_string(kMinFrameSide) + ".." + std::to_string(kMaxFrameSide));
  return {static_cast<int>(w), static_cast<int>(h)};
}

FrameSettings frame_settings(const FrameCliOptions& o) {
  FrameSettings s;
  if (o.every < 1) throw UsageError("--every " + std::to_string(o.every) + ": must be at least 1");
  s.every = o.every;
  std::tie(s.width, s.height) = parse_size(o.size);
  try {
    s.overlays = render::parse_overlays(o.overlay);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--overlay: ") + e.what());
  }
  return s;
}

uint64_t frame_count(int last_step, int every) {
  const uint64_t last = static_cast<uint64_t>(std::max(0, last_step));
  const uint64_t k = static_cast<uint64_t>(std::max(1, every));
  return last / k + 1 + (last % k != 0 ? 1 : 0);  // 0, K, 2K, ... and the last step
}

void check_frame_count(int last_step, int every) {
  const uint64_t n = frame_count(last_step, every);
  if (n <= static_cast<uint64_t>(kMaxFrames)) return;
  // With K > last / (kMaxFrames - 1), last / K ≤ kMaxFrames - 2, so at most kMaxFrames frames.
  const uint64_t k = static_cast<uint64_t>(std::max(0, last_step)) / (kMaxFrames - 1) + 1;
  throw UsageError("--every " + std::to_string(every) + ": " + std::to_string(n) +
                   " frames of steps 0.." + std::to_string(last_step) + ", more than the " +
                   std::to_string(kMaxFrames) + " a run or render may write; use --every " +
                   std::to_string(k) + " or more");
}

double trace_float(double v) { return std::strtod(fmt_float(v).c_str(), nullptr); }
double trace_double12(double v) {
  std::string s;
  append_double12(s, v);
  return std::strtod(s.c_str(), nullptr);
}
double trace_time(double v) { return std::strtod(fmt_double12(v).c_str(), nullptr); }

render::SceneFrame scene_frame_from_state(const WorldSpec& spec, const SimState& state,
                                          const TickRecord& tick) {
  render::SceneFrame f;
  f.step = state.tick;
  f.time = trace_time(state.tick * spec.dt);
  f.leader = tick.team && tick.team->leader > 0 ? tick.team->leader : 0;
  if (tick.team) {
    // As shapes.csv holds them, so `hunt render` draws the same frames again.
    for (const DebugCircle& c : tick.team->circles)
      f.circles.push_back({Vec2(shape_number(c.center.x()), shape_number(c.center.y())),
                           shape_number(c.radius), c.label});
    for (const DebugLine& l : tick.team->lines)
      f.lines.push_back({Vec2(shape_number(l.from.x()), shape_number(l.from.y())),
                         Vec2(shape_number(l.to.x()), shape_number(l.to.y())), l.label});
  }
  // As fan.csv holds them (to 0.01°), for the same reason.
  if (tick.evader) f.evader_directions = fan_as_recorded(tick.evader->directions);
  const int n = static_cast<int>(spec.robots.size());
  for (int i = 0; i <= n; ++i) {
    const AgentState& s = state.agents[i];
    const AgentSpec& a = i < n ? spec.robots[i] : spec.evader;
    render::SceneAgent g;
    g.id = s.id;
    g.evader = i == n;
    g.pose.p = Vec2(trace_float(s.pose.p.x()), trace_float(s.pose.p.y()));
    g.pose.heading = deg2rad(trace_double12(rad2deg(s.pose.heading)));
    g.body() = a.body();
    g.failed = s.failed;
    const AgentDecision* d =
        i < n && i < static_cast<int>(tick.robot.size()) ? tick.robot[i] : nullptr;
    if (i < n) {  // the same names trace.csv writes
      g.state = s.failed ? "failed" : d ? d->state : tick.team ? "idle" : "start";
      if (d && d->ideal)
        g.ideal = Vec2(trace_double12(d->ideal->x()), trace_double12(d->ideal->y()));
    } else {
      g.state = tick.evader ? tick.evader->state : "start";
    }
    f.agents.push_back(std::move(g));
  }
  return f;
}

namespace {

render::FrameWriterOptions writer_options(const std::string& dir, int max_steps,
                                          ByteBudget* budget) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) {  // stale frames of an earlier run would mix in
    static const std::regex frame_re(kFrameFileRegex);
    std::vector<fs::path> old;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (std::regex_match(e.path().filename().string(), frame_re)) old.push_back(e.path());
    for (const auto& p : old) fs::remove(p, ec);
  }
  render::FrameWriterOptions o;
  o.dir = dir;
  // Named by step with at least six digits, more when max_steps needs them, so that name
  // order is step order.
  o.digits = std::max(6, static_cast<int>(std::to_string(std::max(0, max_steps)).size()));
  // Two encoders: PNG encoding (~4-6 ms a frame) is the larger half of a frame's cost, and
  // the drawing thread mostly waits for llvmpipe, so both cores stay busy.
  o.workers = 2;
  o.queue = 4;
  o.budget = budget;
  o.png.level = 1;  // frames: speed first (~13% faster than level 3 for ~5% more bytes)
  return o;
}

}  // namespace

FramePipeline::FramePipeline(const WorldSpec& spec, const FrameSettings& settings,
                             const std::string& dir, ByteBudget* budget)
    : spec_(spec), settings_(settings), writer_(writer_options(dir, spec.max_steps, budget)) {
  scene_.width = settings.width;
  scene_.height = settings.height;
  scene_.overlays = settings.overlays;
}

FramePipeline::~FramePipeline() = default;

void FramePipeline::draw(render::SceneFrame& f) {
  if (settings_.overlays.sensors) {
    if (!physics_) physics_ = std::make_unique<physics::Box2dWorld>(spec_);
    const int n = std::min<int>(physics_->agent_count(), static_cast<int>(f.agents.size()));
    for (int i = 0; i < n; ++i) physics_->teleport(i, f.agents[i].pose.p);
    for (int i = 0; i < n; ++i) f.agents[i].scan = physics_->scan(i, f.agents[i].pose.heading);
  }
  writer_.write(render::draw_scene(spec_, f, scene_, &trails_), f.step);  // frame_<step>.png
}

void FramePipeline::push(render::SceneFrame frame) {
  if (pending_) {
    trails_.add(*pending_);
    if (pending_->step % settings_.every == 0) draw(*pending_);
  }
  pending_ = std::move(frame);
}

void FramePipeline::finish(std::optional<Outcome> outcome) {
  if (finished_) return;
  finished_ = true;
  if (pending_) {
    trails_.add(*pending_);
    pending_->outcome = outcome;
    draw(*pending_);
    pending_.reset();
  }
  writer_.finish();
}

FramesRecorder::FramesRecorder(const WorldSpec& spec, const FrameSettings& settings,
                               const std::string& dir, Recorder* next, ByteBudget* budget)
    : next_(next), pipeline_(spec, settings, dir, budget) {}

void FramesRecorder::record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) {
  if (next_) next_->record(spec, state, tick);
  pipeline_.push(scene_frame_from_state(spec, state, tick));
}

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  size_t i = 0;
  while (i <= p.size()) {
    size_t j = p.find(':', i);
    if (j == std::string::npos) j = p.size();
    const std::string dir = j > i ? p.substr(i, j - i) : ".";
    const std::string exe = dir + "/ffmpeg";
    if (::access(exe.c_str(), X_OK) == 0 && !fs::is_directory(exe)) return true;
    i = j + 1;
  }
  return false;
}

void encode_video(const std::string& frames_dir, AtomicFile& mp4, ByteBudget* budget, int fps) {
  // ffmpeg writes the temporary AtomicFile created (O_EXCL, so no planted symlink is followed);
  // the caller renames it into place with the outputs it belongs with.
  mp4.finish();
  // Frames are named by step (frame_000400.png is step 400), so with --every K the numbers
  // have gaps: a glob takes them in name order, which is step order.
  const std::string pattern = (fs::path(frames_dir) / "frame_*.png").string();
  const std::string rate = std::to_string(fps);
  const std::string name = fs::path(mp4.path()).filename().string();
  // ffmpeg's -fs stops writing once the file has passed it, by up to a chunk: it is given what is
  // left less a margin, and a video that reaches that much did not fit.
  uint64_t limit = UINT64_MAX;
  if (budget) {
    const uint64_t left = budget->left();
    if (left < 2) budget->refuse(2, name);  // nothing left: refused before ffmpeg starts
    limit = left - std::min<uint64_t>(left / 2, uint64_t{1} << 20);
  }
  std::vector<std::string> args = {
      "ffmpeg",     "-y",      "-loglevel",     "error",
      "-framerate", rate,      "-pattern_type", "glob",
      "-i",         pattern,   "-c:v",          "libx264",
      "-pix_fmt",   "yuv420p", "-vf",           "pad=ceil(iw/2)*2:ceil(ih/2)*2",
      "-f",         "mp4"};
  if (budget) args.insert(args.end(), {"-fs", std::to_string(limit)});
  args.push_back(mp4.temp_path());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start ffmpeg");
  int status = 0;
  const bool waited = ::waitpid(pid, &status, 0) >= 0;
  if (budget) {
    std::error_code ec;
    const uintmax_t size = fs::file_size(mp4.temp_path(), ec);
    // At the limit ffmpeg cut the video short (or failed for it): it did not fit.
    if (!ec && size >= limit)
      budget->refuse(size, name + " (ffmpeg stopped at the limit: -fs " + std::to_string(limit) +
                               ", what was left less a margin for ffmpeg's overshoot)");
    if (!ec) budget->take(size, name);
  }
  if (!waited || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("ffmpeg failed to encode " + mp4.path());
}

void encode_video(const std::string& frames_dir, const std::string& mp4, int fps) {
  AtomicFile f(mp4);
  encode_video(frames_dir, f, nullptr, fps);
  f.commit();
}

}  // namespace hunt
