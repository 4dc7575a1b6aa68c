// The output budget (output/byte_budget.h, docs/output-safety.md): what one command writes
// together — trace, frames, video, world and summary; every trace of a `hunt batch --traces` —
// stays within the output directory's free space or --max-bytes. A write past it stops the
// command with exit 2 before it happens, and the earlier outputs are left whole; a run of more
// frames than kMaxFrames is refused before anything is drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "render/frames_recorder.h"
#include "test_helpers.h"
#include "apps/output_safety/output_safety_helpers.h"

namespace fs = std::filesystem;
using namespace hunt_test;

namespace {

uint64_t bytes_under(const fs::path& dir) {
  uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += e.file_size();
  return n;
}

}  // namespace

TEST(OutputBudget, FramesPastMaxBytesStopTheRunAndLeaveTheEarlierSetWhole) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out, "--frames --every 100");
  const auto before = snapshot(out);
  // The trace fits in 3 MiB, 61 frames of 800x800 do not.
  const Proc p = run_hunt("run " + kArena + " --out " + q(out) +
                          " --seed 2 --set max_steps=300 -q --frames --every 5 --max-bytes 3M");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("--max-bytes 3145728"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("earlier outputs are kept"), std::string::npos) << p.out;
  EXPECT_TRUE(snapshot(out) == before);  // (not printed: megabytes of PNG)
  EXPECT_TRUE(temporaries(out).empty());
  // The same run with room for it is written whole, within the budget.
  const Proc ok = run_hunt("run " + kArena + " --out " + q(out) +
                           " --seed 2 --set max_steps=300 -q --frames --every 5 --max-bytes 64M");
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_000005.png"));
  EXPECT_LE(bytes_under(out), uint64_t{64} << 20);
}

TEST(OutputBudget, ATraceThatCannotFitMaxBytesIsRefusedBeforeAnythingIsMade) {
  TempDir d;
  const Proc p = run_hunt("run " + kArena + " --out " + q(d / "run") + " -q --max-bytes 100K");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("--max-bytes allows"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "run"));
}

TEST(OutputBudget, RenderPastMaxBytesLeavesTheEarlierFrames) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_rendered_run(out);
  const auto before = snapshot(out);
  const Proc p = run_hunt("render " + q(out) + " --every 1 --max-bytes 1M -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("frame_"), std::string::npos) << p.out;
  EXPECT_TRUE(snapshot(out) == before);  // (not printed: megabytes of PNG)
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(OutputBudget, AVideoThatReachesTheBudgetIsRefusedAndFfmpegIsToldTheLimit) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out, "--frames --every 100");
  const auto before = snapshot(out);
  // An ffmpeg that records its arguments and writes 3.2 MB, as a video longer than the budget would
  // (3 MiB less the trace and four frames) — ignoring -fs, which the check after it catches.
  const fs::path args = d / "ffmpeg-args";
  const fs::path bin =
      fake_ffmpeg(d, "echo \"$@\" > " + q(args) +
                         "\nfor a; do last=$a; done\nhead -c 3200000 /dev/zero > \"$last\"\n");
  const Proc p = run_command(
      "PATH=" + q(bin) + ":\"$PATH\" " + HUNT_EXE + " run " + kArena + " --out " + q(out) +
      " --seed 2 --set max_steps=300 -q --frames --every 100 --video --max-bytes 3M 2>&1");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("frames.mp4 (ffmpeg stopped at the limit: -fs "), std::string::npos)
      << p.out;
  EXPECT_NE(slurp(args).find(" -fs "), std::string::npos) << slurp(args);
  EXPECT_TRUE(snapshot(out) == before);  // (not printed: megabytes of PNG)
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(OutputBudget, MoreFramesThanADirectoryShouldHoldAreRefusedNamingTheEveryThatFits) {
  TempDir d;
  const Proc p =
      run_hunt("run " + kArena + " --out " + q(d / "run") + " --set max_steps=200000 --frames -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("200001 frames"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("use --every 3 or more"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "run"));
  // The count and the suggestion agree with the rule: 0, K, 2K, ... and the last step.
  EXPECT_EQ(hunt::frame_count(200000, 3), 66668u);
  EXPECT_GT(hunt::frame_count(200000, 2), static_cast<uint64_t>(hunt::kMaxFrames));
  EXPECT_EQ(hunt::frame_count(10, 5), 3u);  // 0, 5, 10
  EXPECT_EQ(hunt::frame_count(11, 5), 4u);  // 0, 5, 10, 11
  EXPECT_EQ(hunt::frame_count(0, 7), 1u);
}

TEST(OutputBudget, BatchTracesPastMaxBytesStopWithTheRowsDoneAndResumeFinishes) {
  TempDir d;
  const fs::path out = d / "b";
  const std::string sweep = source_dir() + "/sweeps/ddr_sim1.yaml";
  // --max-bytes bounds traces only.
  const Proc no_traces = run_hunt("batch " + q(sweep) + " --out " + q(out) + " --max-bytes 1G -q");
  EXPECT_EQ(no_traces.status, 2) << no_traces.out;
  EXPECT_NE(no_traces.out.find("--max-bytes needs --traces"), std::string::npos) << no_traces.out;
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  // ddr_sim1's first episode's trace fits in 100 MiB; the next one's bound does not.
  const Proc p = run_hunt("batch " + q(sweep) + " --out " + q(out) +
                          " --traces --max-bytes 100M -j 1 -q --reproducible");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("--resume"), std::string::npos) << p.out;
  const std::string rows = slurp(out / "results.csv");
  const auto lines = std::count(rows.begin(), rows.end(), '\n');
  EXPECT_GE(lines, 2) << rows;  // the header and the episode done
  EXPECT_LE(bytes_under(out / "traces"), uint64_t{100} << 20);
  const Proc resumed =
      run_hunt("batch " + q(sweep) + " --out " + q(out) + " --traces --resume -q --reproducible");
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  const Proc whole =
      run_hunt("batch " + q(sweep) + " --out " + q(d / "whole") + " -q --reproducible");
  ASSERT_EQ(whole.status, 0) << whole.out;
  EXPECT_EQ(slurp(out / "results.csv"), slurp(d / "whole" / "results.csv"));
}

TEST(OutputBudget, MaxBytesTakesBytesOrPowersOf1024AndRefusesTheRest) {
  TempDir d;
  for (const char* good : {"64M", "67108864", "1g"}) {
    const Proc p = run_hunt("run " + kArena + " --out " + q(d / "ok") +
                            " -q --set max_steps=10 --max-bytes " + good);
    EXPECT_EQ(p.status, 0) << good << ": " << p.out;
  }
  for (const char* bad : {"0", "-1", "1.5", "10MB", "x", "", "99999999999999999999", "16777216T"}) {
    const Proc p =
        run_hunt("run " + kArena + " --out " + q(d / "run") + " -q --max-bytes '" + bad + "'");
    EXPECT_EQ(p.status, 2) << bad << ": " << p.out;
    EXPECT_FALSE(fs::exists(d / "run")) << bad;
  }
}
