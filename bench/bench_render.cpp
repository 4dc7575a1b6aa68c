// Frames written to disk per second, and bytes per frame, for a Simulation-1-like scene
// (walled 24 × 24 arena, obstacles, four robots and the evader, with every overlay: sensor
// sectors with readings, ideal points, circles, leader, evader fan, 600-step trails) through
// the frame writer (draw + read back on this thread, PNG encode + write on a worker), at
// 800×800 and 1920×1080; beside the same sizes through a bare loop (clear, draw a few hundred
// solid triangles, read back, encode, write — one thread, no scene, no text, no anti-aliasing).
// BM_RenderOverhead runs both back to back and reports their frame rates and ratio.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <sys/resource.h>

#include "engine/run_episode.h"
#include "render/frames_recorder.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "render/frame_writer.h"
#include "render/gl_backend.h"
#include "render/png_writer.h"
#include "render/scene.h"

namespace {

namespace fs = std::filesystem;
using namespace hunt;

WorldSpec sim1_world() {
  WorldSpec w;
  w.name = "bcsla-sim1-like";
  w.bounds = Bounds{-12, -12, 12, 12};
  auto circle = [&](Vec2 c, double r) {
    Obstacle o;
    o.kind = Obstacle::Kind::Circle;
    o.center = c;
    o.radius = r;
    w.obstacles.push_back(o);
  };
  auto box = [&](Vec2 c, Vec2 size, double angle) {
    Obstacle o;
    o.kind = Obstacle::Kind::Box;
    o.center = c;
    o.size = size;
    o.angle = angle;
    for (Vec2 k : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)})
      o.points.push_back(c + rotate(Vec2(k.x() * size.x() / 2, k.y() * size.y() / 2), angle));
    w.obstacles.push_back(o);
  };
  circle({-4, 5}, 0.8);
  circle({6, -6}, 1.2);
  box({3, 2}, {1.0, 4.0}, deg2rad(30));
  box({-6, -3}, {3.0, 0.8}, deg2rad(-15));
  Obstacle tri;
  tri.kind = Obstacle::Kind::Polygon;
  tri.points = {{0, -8}, {2, -8}, {1, -6.5}};
  w.obstacles.push_back(tri);
  for (int i = 0; i < 4; ++i) {
    AgentSpec a;
    a.id = i + 1;
    a.pose.p = Vec2(-8 + (i % 2), -8 + (i / 2));
    a.pose.heading = deg2rad(45);
    w.robots.push_back(a);
  }
  w.evader.id = 0;
  w.evader.role = Role::Evader;
  w.evader.pose.p = Vec2(4, 4);
  return w;
}

// A mid-hunt frame: robots around the evader, real sector readings from Box2D, every
// overlay's facts filled, trails of 600 steps.
struct Sim1Scene {
  WorldSpec spec = sim1_world();
  render::SceneFrame frame;
  render::Trails trails;
  render::SceneOptions opt;

  Sim1Scene(int w, int h) {
    opt.width = w;
    opt.height = h;
    opt.overlays = render::parse_overlays("all");
    frame = render::initial_frame(spec);
    const Vec2 e(1.5, 0.5);
    const char* states[] = {"surround", "surround", "catch", "failed"};
    for (int i = 0; i < 4; ++i) {
      auto& a = frame.agents[i];
      a.pose.p = e + 1.4 * unit(i * kPi / 2 + 0.3);
      a.pose.heading = i * kPi / 2 + 0.3 + kPi;
      a.state = states[i];
      a.failed = i == 3;
      a.ideal = e + 2.0 * unit(i * 2 * kPi / 3);
    }
    frame.agents[4].pose.p = e;
    frame.agents[4].state = "flee";
    frame.leader = 2;
    frame.circles = {{e, 2.0, "r_s"}, {e, 0.5, "r_c"}};
    for (int q = 0; q < 24; q += 3) frame.evader_directions.push_back(-kPi + q * kTwoPi / 24);
    frame.step = 812;
    frame.time = 812;
    physics::Box2dWorld world(spec);
    for (int i = 0; i < 5; ++i) world.teleport(i, frame.agents[i].pose.p);
    for (int i = 0; i < 5; ++i) frame.agents[i].scan = world.scan(i, frame.agents[i].pose.heading);
    for (int s = 0; s < 600; ++s) {
      render::SceneFrame g = frame;
      for (size_t i = 0; i < g.agents.size(); ++i)
        g.agents[i].pose.p +=
            Vec2(std::cos(0.02 * s + i), std::sin(0.017 * s * (i + 1))) * (600 - s) / 60.0;
      trails.add(g);
    }
  }
  render::DrawList draw() const { return render::draw_scene(spec, frame, opt, &trails); }
};

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

// The Simulation-1-like world as a runnable episode: greedy team, safety-motion evader.
WorldSpec sim1_episode() {
  WorldSpec w = sim1_world();
  w.max_steps = 4000;
  w.seed = 7;
  w.team.name = "greedy";
  w.evader_strategy.name = "safety-motion";
  for (auto* s : {&w.team, &w.evader_strategy}) {
    const auto kind = s == &w.team ? StrategyInfo::Kind::Team : StrategyInfo::Kind::Evader;
    for (const auto& p : strategy_catalog().find(kind, s->name)->params)
      s->params.emplace(p.name, p.default_value);
  }
  return w;
}

std::string temp_dir(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("hunt-bench-" + tag + "-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

constexpr int kBatch = 40;  // frames per benchmark iteration (the writer is drained each time)

void BM_SceneFrames(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Sim1Scene scene(w, h);
  const std::string dir = temp_dir("scene");
  render::FrameWriterOptions o;
  o.dir = dir;
  o.workers = static_cast<int>(state.range(2));
  uint64_t bytes = 0;
  int64_t frames = 0;
  {  // warm up: context, shader compilation, glyph atlas
    render::FrameWriter wr(o);
    wr.write(scene.draw());
    wr.finish();
  }
  for (auto _ : state) {
    render::FrameWriter wr(o);
    for (int i = 0; i < kBatch; ++i) wr.write(scene.draw());
    wr.finish();
    bytes += wr.bytes();
    frames += wr.frames();
  }
  state.SetItemsProcessed(frames);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["bytes_per_frame"] = static_cast<double>(bytes) / std::max<int64_t>(1, frames);
  state.counters["items_in_list"] = static_cast<double>(scene.draw().size());
  fs::remove_all(dir);
}
BENCHMARK(BM_SceneFrames)
    ->ArgNames({"w", "h", "workers"})
    ->Args({800, 800, 1})
    ->Args({800, 800, 2})
    ->Args({1920, 1080, 1})
    ->Args({1920, 1080, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A whole `hunt run --frames --every 1 --overlay all` of the Simulation-1-like world (greedy
// team; every step a frame): simulation + scene + draw + read back + encode + write, as the
// command does it. cpu_ms_per_frame counts every thread of the process (llvmpipe's too).
void BM_RunFrames(benchmark::State& state) {
  const WorldSpec spec = sim1_episode();
  FrameSettings fs_;
  fs_.width = static_cast<int>(state.range(0));
  fs_.height = static_cast<int>(state.range(1));
  fs_.overlays = render::parse_overlays(state.range(2) ? "all" : "trails,leader");
  const std::string dir = temp_dir("run");
  {  // warm up: context, shaders, glyphs
    render::FrameWriterOptions o;
    o.dir = dir;
    render::FrameWriter w(o);
    w.write(render::draw_scene(spec, render::initial_frame(spec), render::SceneOptions{}));
  }
  int64_t frames = 0;
  uint64_t bytes = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = process_cpu_seconds();
    FramesRecorder rec(spec, fs_, dir, nullptr);
    const EpisodeResult r = run_episode(spec, &rec);
    rec.finish(r.outcome);
    cpu += process_cpu_seconds() - c0;
    frames += rec.frames();
    bytes += rec.bytes();
  }
  state.SetItemsProcessed(frames);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["bytes_per_frame"] = static_cast<double>(bytes) / std::max<int64_t>(1, frames);
  state.counters["cpu_ms_per_frame"] = 1000 * cpu / std::max<int64_t>(1, frames);
  fs::remove_all(dir);
}
BENCHMARK(BM_RunFrames)
    ->ArgNames({"w", "h", "all"})
    ->Args({800, 800, 1})
    ->Args({1920, 1080, 1})
    ->Args({800, 800, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Draw + read back only (no encoding): what the drawing thread costs per frame.
void BM_SceneDrawReadback(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Sim1Scene scene(w, h);
  render::Image img;
  render::GlRenderer::instance().render(scene.draw(), img);
  const double c0 = process_cpu_seconds();
  for (auto _ : state) render::GlRenderer::instance().render(scene.draw(), img);
  state.SetItemsProcessed(state.iterations());
  state.counters["cpu_ms_per_frame"] = 1000 * (process_cpu_seconds() - c0) / state.iterations();
}
BENCHMARK(BM_SceneDrawReadback)
    ->Args({800, 800})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// PNG encoding alone of the scene's image (zlib level, strategy 0 default / 3 RLE).
void BM_EncodePng(benchmark::State& state) {
  Sim1Scene scene(800, 800);
  render::Image img;
  render::GlRenderer::instance().render(scene.draw(), img);
  render::PngOptions o;
  o.level = static_cast<int>(state.range(0));
  o.strategy = static_cast<int>(state.range(1));
  size_t bytes = 0;
  for (auto _ : state) bytes = render::encode_png(img, o).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodePng)
    ->Args({1, 0})
    ->Args({3, 0})
    ->Args({1, 3})
    ->Args({3, 3})
    ->Args({6, 0})
    ->Unit(benchmark::kMillisecond);

void BM_BareGlLoop(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const std::string dir = temp_dir("bare");
  render::Image img;
  render::GlRenderer::instance().bare_frame(w, h, 300, img);
  uint64_t bytes = 0;
  int64_t frames = 0;
  for (auto _ : state) {
    auto& r = render::GlRenderer::instance();
    r.bare_frame(w, h, 300, img);
    const auto png = render::encode_png(img);
    render::write_file_replace(dir + "/bare_" + std::to_string(frames % 8) + ".png", png.data(),
                               png.size());
    bytes += png.size();
    ++frames;
  }
  state.SetItemsProcessed(frames);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["bytes_per_frame"] = static_cast<double>(bytes) / std::max<int64_t>(1, frames);
  fs::remove_all(dir);
}
BENCHMARK(BM_BareGlLoop)
    ->Args({800, 800})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Both loops back to back in one process (the machines drift: compare side by side).
void BM_RenderOverhead(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Sim1Scene scene(w, h);
  const std::string dir = temp_dir("ratio");
  render::FrameWriterOptions o;
  o.dir = dir;
  render::Image img;
  render::GlRenderer::instance().render(scene.draw(), img);
  render::GlRenderer::instance().bare_frame(w, h, 300, img);
  double scene_s = 0, bare_s = 0;
  int64_t n = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    auto t0 = clock::now();
    {
      render::FrameWriter wr(o);
      for (int i = 0; i < kBatch; ++i) wr.write(scene.draw());
      wr.finish();
    }
    auto t1 = clock::now();
    for (int i = 0; i < kBatch; ++i) {
      render::GlRenderer::instance().bare_frame(w, h, 300, img);
      const auto png = render::encode_png(img);
      render::write_file_replace(dir + "/bare.png", png.data(), png.size());
    }
    auto t2 = clock::now();
    scene_s += std::chrono::duration<double>(t1 - t0).count();
    bare_s += std::chrono::duration<double>(t2 - t1).count();
    n += kBatch;
  }
  state.counters["scene_fps"] = n / scene_s;
  state.counters["bare_fps"] = n / bare_s;
  state.counters["bare_over_scene_time"] = scene_s / bare_s;
  fs::remove_all(dir);
}
BENCHMARK(BM_RenderOverhead)
    ->Args({800, 800})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
