// Links planted inside an output folder are never followed (issue 29): every file and folder
// hunt writes or reads back under --out is opened relative to the folder's descriptor without
// following a link, and a planted link is an error naming it (exit 2), with nothing written
// through it: the folder a link names stays exactly as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "apps/hostile_files/hostile_files_helpers.h"
#include "apps/output_safety/output_safety_helpers.h"

namespace fs = std::filesystem;
using namespace hunt_test;
using ::testing::HasSubstr;

namespace {

const std::string kRefusal = "is a symbolic link; hunt follows no link inside an output directory";

// An outside folder with one file of its own, to compare after.
fs::path outside(const TempDir& d) {
  const fs::path o = d / "outside";
  fs::create_directories(o);
  spit(o / "mine.txt", "mine");
  return o;
}

void expect_untouched(const fs::path& o) {
  EXPECT_EQ(snapshot(o), (std::map<std::string, std::string>{{"mine.txt", "mine"}}));
  for (const auto& e : fs::directory_iterator(o))
    EXPECT_EQ(e.path().filename(), "mine.txt") << e.path();
}

}  // namespace

TEST(PlantedLinks, BatchTracesFolderLinked) {
  TempDir d;
  spit(d / "s.yaml", small_sweep());
  const fs::path o = outside(d);
  fs::create_directories(d / "o");
  fs::create_directory_symlink(o, d / "o/traces");
  const Proc p =
      guarded("batch " + (d / "s.yaml").string() + " --quiet --traces --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/traces").string() + ": " + kRefusal));
  expect_untouched(o);
  EXPECT_FALSE(fs::exists(d / "o/results.csv"));  // nothing written
}

TEST(PlantedLinks, BatchEpisodeFolderLinked) {
  TempDir d;
  spit(d / "s.yaml", small_sweep());
  const fs::path o = outside(d);
  fs::create_directories(d / "o/traces");
  fs::create_directory_symlink(o, d / "o/traces/p0_s1");
  const Proc p =
      guarded("batch " + (d / "s.yaml").string() + " --quiet --traces --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/traces/p0_s1").string() + ": " + kRefusal));
  expect_untouched(o);
  EXPECT_FALSE(fs::exists(d / "o/results.csv"));
}

TEST(PlantedLinks, RunFramesFolderLinked) {
  TempDir d;
  const fs::path o = outside(d);
  fs::create_directories(d / "run");
  fs::create_directory_symlink(o, d / "run/frames");
  const Proc p = guarded("run " + kArena + " --out " + q(d / "run") +
                         " --set max_steps=20 -q --frames --every 10");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "run/frames").string() + ": " + kRefusal));
  expect_untouched(o);
  EXPECT_FALSE(fs::exists(d / "run/summary.json"));
}

TEST(PlantedLinks, RenderFramesFolderLinked) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  const fs::path o = outside(d);
  fs::create_directory_symlink(o, out / "frames");
  const auto before = snapshot(out);
  const Proc p = guarded("render " + q(out) + " --every 100 -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((out / "frames").string() + ": " + kRefusal));
  expect_untouched(o);
  EXPECT_TRUE(fs::is_symlink(out / "frames"));
  EXPECT_TRUE(temporaries(out).empty());
}

TEST(PlantedLinks, ResumeThroughALinkedResultsCsvNeitherAppendsNorTruncates) {
  TempDir d;
  const fs::path sweep = finished_batch(d.path());
  // The outside file: the batch's own rows but one, and a torn last row the repair would cut.
  std::string text = slurp(d / "o/results.csv");
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  text += "1,30,2,Capt";
  spit(d / "elsewhere.csv", text);
  fs::remove(d / "o/results.csv");
  fs::create_symlink(d / "elsewhere.csv", d / "o/results.csv");
  const Proc p =
      guarded("batch " + sweep.string() + " --quiet --resume --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/results.csv").string() + ": " + kRefusal));
  EXPECT_EQ(slurp(d / "elsewhere.csv"), text);
  EXPECT_TRUE(fs::is_symlink(d / "o/results.csv"));
}

TEST(PlantedLinks, ViewOfABatchWithALinkedEpisodeFolder) {
  TempDir d;
  finished_batch(d.path(), "--traces");
  // The episode's folder moved outside, a link left in its place.
  const fs::path o = d / "outside";
  fs::rename(d / "o/traces/p0_s1", o);
  fs::create_directory_symlink(o, d / "o/traces/p0_s1");
  const auto before = snapshot(o);
  const Proc p = guarded("view " + (d / "o").string() + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "o/traces/p0_s1").string() + ": " + kRefusal));
  EXPECT_FALSE(fs::exists(o / "view.html"));
  EXPECT_EQ(snapshot(o), before);
  EXPECT_FALSE(fs::exists(d / "o/view.html"));  // nothing written
}

TEST(PlantedLinks, RunOutputFilesLinked) {
  for (const char* name : {"trace.csv", "world.yaml", "summary.json", "shapes.csv"}) {
    TempDir d;
    const fs::path out = d / "run";
    fs::create_directories(out);
    spit(d / "victim", "precious");
    fs::create_symlink(d / "victim", out / name);
    const Proc p = guarded("run " + kArena + " --out " + q(out) + " --set max_steps=20 -q");
    EXPECT_EQ(p.status, 2) << name << ": " << p.out;
    EXPECT_THAT(p.out, HasSubstr((out / name).string() + ": " + kRefusal)) << name;
    EXPECT_EQ(slurp(d / "victim"), "precious") << name;
    EXPECT_FALSE(fs::exists(out / "summary.json") && !fs::is_symlink(out / "summary.json")) << name;
  }
}

TEST(PlantedLinks, StatsFilesLinked) {
  for (const char* name : {"results.csv", "aggregate.csv"}) {
    TempDir d;
    finished_batch(d.path());
    fs::rename(d / "o" / name, d / "victim");
    const std::string was = slurp(d / "victim");
    fs::create_symlink(d / "victim", d / "o" / name);
    const Proc p = guarded("stats " + (d / "o").string() + " --quiet");
    EXPECT_EQ(p.status, 2) << name << ": " << p.out;
    EXPECT_THAT(p.out, HasSubstr((d / "o" / name).string() + ": " + kRefusal)) << name;
    EXPECT_EQ(slurp(d / "victim"), was) << name;
  }
}

TEST(PlantedLinks, ViewOfARunWithALinkedSummary) {
  TempDir d;
  const fs::path out = d / "run";
  earlier_run(out);
  fs::rename(out / "summary.json", d / "summary.json");
  fs::create_symlink(d / "summary.json", out / "summary.json");
  const Proc p = guarded("view " + q(out) + " -q");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((out / "summary.json").string() + ": " + kRefusal));
  EXPECT_FALSE(fs::exists(out / "view.html"));
}

TEST(PlantedLinks, MergeIntoAFolderWithALinkedResultsCsv) {
  TempDir d;
  finished_batch(d.path());
  fs::create_directories(d / "m");
  spit(d / "victim", "precious");
  fs::create_symlink(d / "victim", d / "m/results.csv");
  const Proc p =
      guarded("batch --merge " + (d / "o").string() + " --quiet --out " + (d / "m").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_THAT(p.out, HasSubstr((d / "m/results.csv").string() + ": " + kRefusal));
  EXPECT_EQ(slurp(d / "victim"), "precious");
}
