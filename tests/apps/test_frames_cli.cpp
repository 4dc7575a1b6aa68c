// Frames end to end: `hunt run --frames` writes the expected frames, `hunt render DIR` redraws
// them from the saved run, bad options are exit 2 with nothing written, and a run without
// --frames never creates a GL context.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "apps/commands.h"
#include "render/frames_recorder.h"
#include "hunt/world_loader.h"
#include "render/gl_context.h"
#include "render/png_writer.h"
#include "render/render_test_helpers.h"
#include "strategies/catalog.h"

using namespace hunt_test;
using namespace render_test;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> frames_in(const fs::path& dir) {
  std::vector<fs::path> v;
  if (!fs::is_directory(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

const std::string kArena = world("greedy_arena.yaml");

}  // namespace

TEST(RenderingOff, HuntRunWithoutFramesCreatesNoGlContext) {
  TempDir d;
  hunt::RunOptions o;
  o.world = kArena;
  o.out = (d / "run").string();
  o.quiet = true;
  o.sets = {"max_steps=40"};
  // In a fresh process (threadsafe death tests re-execute this binary): the counter starts at
  // zero there whatever this process rendered before.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const int rc = hunt::run_command(o);
        std::_Exit(rc == 0 ? hunt::render::gl_contexts_created() : 100);
      },
      ::testing::ExitedWithCode(0), "");
  // And here: a run adds none.
  const int before = hunt::render::gl_contexts_created();
  EXPECT_EQ(hunt::run_command(o), 0);
  EXPECT_EQ(hunt::render::gl_contexts_created(), before);
  EXPECT_FALSE(fs::exists(d / "run/frames"));
  EXPECT_TRUE(fs::exists(d / "run/world.yaml"));
}

TEST(Frames, RunWritesEveryKthStepAndTheLast) {
  TempDir d;
  const Proc p = run_hunt("run " + kArena + " --set max_steps=30 --frames --every 7 --out " +
                          (d / "x").string());
  ASSERT_EQ(p.status, 0) << p.out;
  // The one line hunt run prints names the frames with the other files.
  EXPECT_NE(p.out.find("; " + (d / "x").string() +
                       ": summary.json, world.yaml, trace.csv, frames/ (6 PNG)\n"),
            std::string::npos)
      << p.out;
  const auto f = frames_in(d / "x/frames");
  // Steps 0, 7, 14, 21, 28 and the last one, 30, each named by its step.
  ASSERT_EQ(f.size(), 6u);
  std::vector<std::string> names;
  for (const auto& p : f) names.push_back(p.filename().string());
  EXPECT_EQ(names,
            (std::vector<std::string>{"frame_000000.png", "frame_000007.png", "frame_000014.png",
                                      "frame_000021.png", "frame_000028.png", "frame_000030.png"}));
  const hunt::render::Image img = hunt::render::read_png(f.back().string());
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 800);
  EXPECT_GT(non_background(img), 10000u);
}

TEST(Frames, SizeAndOverlayOptionsApply) {
  TempDir d;
  const Proc p = run_hunt(
      "run " + kArena + " --set max_steps=3 --frames --size 320x240 --overlay all --quiet --out " +
      (d / "x").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const auto f = frames_in(d / "x/frames");
  ASSERT_EQ(f.size(), 4u);
  const hunt::render::Image img = hunt::render::read_png(f[0].string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
}

TEST(Frames, RenderRedrawsTheSameFramesFromTheSavedRun) {
  TempDir d;
  const std::string opts = " --every 9 --size 400x400 --overlay sensors,ideal,leader,trails,rod";
  const Proc a = run_hunt("run " + kArena + " --set max_steps=60 --frames --quiet --out " +
                          (d / "x").string() + opts);
  ASSERT_EQ(a.status, 0) << a.out;
  const Proc b =
      run_hunt("render " + (d / "x").string() + " --quiet --out " + (d / "again").string() + opts);
  ASSERT_EQ(b.status, 0) << b.out;
  const auto live = frames_in(d / "x/frames"), replay = frames_in(d / "again");
  ASSERT_EQ(live.size(), 8u);  // 0, 9, ..., 54 and 60
  ASSERT_EQ(replay.size(), live.size());
  EXPECT_EQ(live.back().filename(), "frame_000060.png");
  for (size_t i = 0; i < live.size(); ++i) {
    EXPECT_EQ(replay[i].filename(), live[i].filename());  // `hunt render` names frames by step too
    const auto x = hunt::render::read_png(live[i].string()),
               y = hunt::render::read_png(replay[i].string());
    ASSERT_EQ(x.width, y.width);
    EXPECT_EQ(count_differing(x, y, 0), 0u) << live[i].filename();
  }
  // Rendering again into the run's own frames directory replaces its frames.
  const Proc c = run_hunt("render " + (d / "x").string() + " --every 30 --quiet");
  ASSERT_EQ(c.status, 0) << c.out;
  const auto again = frames_in(d / "x/frames");
  ASSERT_EQ(again.size(), 3u);  // 0, 30, 60
  EXPECT_EQ(again[1].filename(), "frame_000030.png");
}

TEST(Frames, BadOptionsAreExit2AndWriteNothing) {
  TempDir d;
  const std::string out = " --out " + (d / "x").string();
  for (const char* bad : {" --every 3", " --size 640x480", " --overlay sensors", " --video"}) {
    const Proc p = run_hunt("run " + kArena + " --set max_steps=5" + out + bad);
    EXPECT_EQ(p.status, 2) << bad << ": " << p.out;
    EXPECT_NE(p.out.find("needs --frames"), std::string::npos) << p.out;
  }
  for (const char* bad : {" --frames --every 0", " --frames --size 10x10", " --frames --size big",
                          " --frames --overlay sensor"}) {
    const Proc p = run_hunt("run " + kArena + " --set max_steps=5" + out + bad);
    EXPECT_EQ(p.status, 2) << bad << ": " << p.out;
  }
  EXPECT_NE(
      run_hunt("run " + kArena + out + " --frames --overlay sensor").out.find("valid: sensors"),
      std::string::npos);
  EXPECT_FALSE(fs::exists(d / "x"));
  EXPECT_EQ(run_hunt("render " + (d / "nothing").string()).status, 2);
}

// A trace that breaks part-way is bad input: exit 2 naming the line, and the frames of an
// earlier render are neither removed nor joined by new ones.
TEST(Frames, RenderOfABrokenTraceWritesNothing) {
  TempDir d;
  const std::string x = (d / "x").string();
  ASSERT_EQ(run_hunt("run " + kArena + " --set max_steps=60 --frames --every 20 --quiet --out " + x)
                .status,
            0);
  const auto before = frames_in(d / "x/frames");
  ASSERT_EQ(before.size(), 4u);  // 0, 20, 40, 60
  std::string trace = slurp(d / "x/trace.csv");
  size_t at = 0;
  for (int line = 1; line < 150; ++line) at = trace.find('\n', at) + 1;
  trace.insert(at, "garbage,row\n");  // line 150
  spit(d / "x/trace.csv", trace);
  const Proc p = run_hunt("render " + x + " --every 5");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("trace.csv:150:"), std::string::npos) << p.out;
  EXPECT_EQ(frames_in(d / "x/frames"), before);
  const Proc q = run_hunt("render " + x + " --every 5 --out " + (d / "y").string());
  EXPECT_EQ(q.status, 2);
  EXPECT_FALSE(fs::exists(d / "y"));
}

TEST(Frames, VideoNeedsFfmpeg) {
  TempDir d;
  if (hunt::ffmpeg_available()) {
    const Proc p =
        run_hunt("run " + kArena + " --set max_steps=10 --frames --video --quiet --out " +
                 (d / "x").string());
    ASSERT_EQ(p.status, 0) << p.out;
    EXPECT_TRUE(fs::exists(d / "x/frames.mp4"));
    return;
  }
  const Proc p = run_hunt("run " + kArena + " --set max_steps=10 --frames --video --out " +
                          (d / "x").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("ffmpeg"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "x"));
}

TEST(Frames, TraceRoundingMakesLiveAndReplayNumbersEqual) {
  // What the live path draws is what trace.csv reads back as.
  EXPECT_EQ(hunt::trace_float(0.1f), 0.1);
  EXPECT_EQ(hunt::trace_double12(45.000000000000007), 45.0);
  EXPECT_EQ(hunt::trace_time(0.005 * 3), 0.005 * 3);  // shortest round trip: exact
}
