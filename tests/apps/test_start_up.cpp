// What a run does not pay for: `hunt run --no-trace` writes no trace (and the rest as with
// one), a run that draws nothing never loads the GL module (OSMesa, LLVM), one that draws
// loads it; and the loader binds Box2D's step timers to the engine's free ones.
#include <gtest/gtest.h>

#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// The shared objects the dynamic loader opened while running `hunt ARGS` (LD_DEBUG=files).
std::string loaded_by(const std::string& args) {
  // Appended piece by piece: GCC 12 warns falsely on a long inlined + chain (bug 105651).
  std::string cmd = "LD_DEBUG=files ";
  cmd += HUNT_EXE;
  cmd += " " + args;
  cmd += " 2>&1";
  return run_command(cmd).out;
}

}  // namespace

TEST(NoTrace, WritesTheSummaryAndWorldOfARunWithATraceAndNoTrace) {
  TempDir d;
  const std::string w = world("greedy_arena.yaml") + " --set max_steps=60 --reproducible -q";
  ASSERT_EQ(run_hunt("run " + w + " --out " + (d / "with").string()).status, 0);
  const Proc p = run_hunt("run " + w + " --no-trace --out " + (d / "without").string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_FALSE(fs::exists(d / "without/trace.csv"));
  EXPECT_EQ(slurp(d / "without/summary.json"), slurp(d / "with/summary.json"));
  EXPECT_EQ(slurp(d / "without/world.yaml"), slurp(d / "with/world.yaml"));
}

TEST(NoTrace, RemovesAnEarlierTraceSoTheDirectoryHoldsOneRun) {
  TempDir d;
  const std::string w =
      world("greedy_arena.yaml") + " --set max_steps=30 -q --out " + (d / "run").string();
  ASSERT_EQ(run_hunt("run " + w).status, 0);
  ASSERT_TRUE(fs::exists(d / "run/trace.csv"));
  ASSERT_EQ(run_hunt("run " + w + " --no-trace").status, 0);
  EXPECT_FALSE(fs::exists(d / "run/trace.csv"));
  EXPECT_TRUE(fs::exists(d / "run/summary.json"));
  // Nothing to draw from: hunt render says so (exit 2) rather than drawing an older run.
  EXPECT_EQ(run_hunt("render " + (d / "run").string() + " -q").status, 2);
}

TEST(NoTrace, WithTraceSensorsIsAUsageErrorAndWritesNothing) {
  TempDir d;
  const Proc p = run_hunt("run " + world("greedy_arena.yaml") +
                          " --no-trace --trace-sensors --out " + (d / "run").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("--no-trace"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "run"));
}

TEST(StartUp, ARunThatDrawsNothingNeverLoadsTheGlModule) {
  TempDir d;
  const std::string out = loaded_by("run " + world("greedy_arena.yaml") +
                                    " --set max_steps=20 -q --out " + (d / "run").string());
  EXPECT_NE(out.find("libhunt_engine"), std::string::npos) << "LD_DEBUG printed nothing?";
  EXPECT_EQ(out.find("libhunt_gl"), std::string::npos);
  EXPECT_EQ(out.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(out.find("libLLVM"), std::string::npos);
  const std::string batch = loaded_by("--help");
  EXPECT_EQ(batch.find("libOSMesa"), std::string::npos);
}

TEST(StartUp, DrawingLoadsTheGlModuleOnce) {
  TempDir d;
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=20 -q --out " +
                     (d / "run").string())
                .status,
            0);
  const std::string out = loaded_by("render " + (d / "run").string() + " --every 10 -q");
  EXPECT_NE(out.find("libhunt_gl.so"), std::string::npos) << out.substr(0, 2000);
  EXPECT_NE(out.find("libOSMesa"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "run/frames/frame_000010.png"));
}

TEST(StartUp, BoxTwoDsStepTimersBindToTheEnginesFreeOnes) {
  TempDir d;
  // Appended piece by piece: GCC 12 warns falsely on a long inlined + chain (bug 105651).
  std::string cmd = "LD_DEBUG=bindings ";
  cmd += HUNT_EXE;
  cmd += " run " + world("greedy_arena.yaml");
  cmd += " --set max_steps=5 -q --no-trace --out " + (d / "run").string();
  cmd += " 2>&1 | grep b2Timer";
  const Proc p = run_command(cmd);
  // libbox2d's own calls (b2World::Step's timers) go to the engine's definitions.
  for (const char* sym : {"_ZNK7b2Timer15GetMillisecondsEv", "_ZN7b2TimerC1Ev"}) {
    bool bound = false;
    size_t from = 0;
    while (from < p.out.size()) {
      size_t to = p.out.find('\n', from);
      if (to == std::string::npos) to = p.out.size();
      const std::string line = p.out.substr(from, to - from);
      const size_t by = line.find("libbox2d"), onto = line.find(" to ");
      if (line.find(sym) != std::string::npos && by != std::string::npos &&
          onto != std::string::npos && by < onto)
        bound = bound || line.find("libhunt_engine", onto) != std::string::npos;
      from = to + 1;
    }
    EXPECT_TRUE(bound) << sym << "\n" << p.out;
  }
}
