// A FIFO or a device (/dev/zero) where hunt expects a file it reads back (results.csv and
// sweep.json under --resume, results.csv for stats, summary.json and shapes.csv for view, the
// font in $HUNT_FONT_DIR) is refused as "not a regular file" (exit 2) without blocking on the FIFO
// or reading the device until memory runs out; the device, reached through a link, is refused
// as a link inside an output folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "hostile_files_helpers.h"

using namespace hunt_test;
using ::testing::HasSubstr;

namespace {

enum class Kind { Fifo, DevZero };

void plant(const fs::path& where, Kind kind) {
  fs::remove(where);
  if (kind == Kind::Fifo)
    ASSERT_EQ(::mkfifo(where.c_str(), 0600), 0);
  else
    fs::create_symlink("/dev/zero", where);
}

class SpecialFiles : public ::testing::TestWithParam<Kind> {
 protected:
  // Inside an output folder the link to /dev/zero is refused as a link (docs/output-safety.md):
  // it is never followed to the device.
  static std::string refusal() {
    return GetParam() == Kind::Fifo ? ": is not a regular file"
                                    : ": is a symbolic link; hunt follows no link";
  }
};

}  // namespace

TEST_P(SpecialFiles, ResultsCsvUnderResume) {
  TempDir d;
  const fs::path sweep = finished_batch(d.path());
  plant(d / "o/results.csv", GetParam());
  const Proc p =
      guarded("batch " + sweep.string() + " --quiet --resume --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/results.csv").string() + refusal()));
}

TEST_P(SpecialFiles, SweepJsonUnderResume) {
  TempDir d;
  const fs::path sweep = finished_batch(d.path());
  plant(d / "o/sweep.json", GetParam());
  const Proc p =
      guarded("batch " + sweep.string() + " --quiet --resume --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/sweep.json").string() + refusal()));
}

TEST_P(SpecialFiles, ResultsCsvForStats) {
  TempDir d;
  finished_batch(d.path());
  plant(d / "o/results.csv", GetParam());
  const Proc p = guarded("stats " + (d / "o").string() + " --quiet");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/results.csv").string() + refusal()));
}

TEST_P(SpecialFiles, SummaryJsonForView) {
  TempDir d;
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=5 --quiet --out " +
                     (d / "r").string())
                .status,
            0);
  plant(d / "r/summary.json", GetParam());
  const Proc p = guarded("view " + (d / "r").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "r/summary.json").string() + refusal()));
  EXPECT_FALSE(fs::exists(d / "r/view.html"));
}

// shapes.csv (the circles and lines a strategy drew) is read by hunt view as summary.json is.
TEST_P(SpecialFiles, ShapesCsvForView) {
  TempDir d;
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=5 --quiet --out " +
                     (d / "r").string())
                .status,
            0);
  plant(d / "r/shapes.csv", GetParam());
  const Proc p = guarded("view " + (d / "r").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "r/shapes.csv").string() + refusal()));
  EXPECT_FALSE(fs::exists(d / "r/view.html"));
}

// fan.csv (the evader's candidate directions) likewise, for hunt view and hunt render.
TEST_P(SpecialFiles, FanCsvForViewAndRender) {
  TempDir d;
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") + " --set max_steps=5 --quiet --out " +
                     (d / "r").string())
                .status,
            0);
  plant(d / "r/fan.csv", GetParam());
  for (const char* command : {"view ", "render "}) {
    const Proc p = guarded(command + (d / "r").string());
    EXPECT_EQ(p.status, 2) << command << p.out;
    EXPECT_THAT(p.out, HasSubstr((d / "r/fan.csv").string() + refusal()));
  }
  EXPECT_FALSE(fs::exists(d / "r/view.html"));
  EXPECT_FALSE(fs::exists(d / "r/frames"));
}

TEST_P(SpecialFiles, FontInHuntFontDir) {
  TempDir d;
  fs::create_directories(d / "fonts");
  plant(d / "fonts/DejaVuSans.ttf", GetParam());
  const Proc p =
      run_command("HUNT_FONT_DIR=" + (d / "fonts").string() + " timeout 120 " +
                  std::string(HUNT_EXE) + " run " + world("greedy_arena.yaml") +
                  " --set max_steps=3 --frames --quiet --out " + (d / "o").string() + " 2>&1");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr("not a regular file"));
  EXPECT_FALSE(fs::exists(d / "o/summary.json"));
}

INSTANTIATE_TEST_SUITE_P(Hostile, SpecialFiles, ::testing::Values(Kind::Fifo, Kind::DevZero),
                         [](const auto& info) {
                           return info.param == Kind::Fifo ? "Fifo" : "DevZero";
                         });
