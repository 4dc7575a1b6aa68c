// One folder per sweep, named by its `name:`: `hunt batch SWEEP` writes out/<name>/ and
// `hunt figures --results DIR` reads DIR/<name>/; when the results it needs are not there
// (or not all there), figures says so before it runs them.
#include <gtest/gtest.h>

#include "experiments/batch.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// A small Fig. 7(a) sweep under the shipped file's stem, named differently from it.
fs::path small_fig7(const fs::path& d) {
  fs::create_directories(d / "sweeps");
  spit(d / "sweeps/bcsla_fig7_env1.yaml",
       "name: fig7-small\nworld: " + world("bcsla_sim2_env1.yaml") +
           "\nset: [max_steps=600]\ngrid:\n  team.strategy: [bcsla, dslf]\n  evader.pose[0]: [5, "
           "9]\nseeds: [1, 2]\n");
  return d / "sweeps/bcsla_fig7_env1.yaml";
}

Proc figures(const fs::path& d, const fs::path& results) {
  return run_hunt("figures --only bcsla-fig7a -q --worlds " + source_dir() + "/worlds --sweeps " +
                  (d / "sweeps").string() + " --results " + results.string() + " --out " +
                  (d / "fig").string());
}

}  // namespace

TEST(SweepResultsDir, BatchWritesOutSlashTheSweepsName) {
  TempDir d;
  const fs::path sweep = small_fig7(d.path());
  EXPECT_EQ(hunt::sweep_results_dir("out", sweep.string()), fs::path("out/fig7-small"));
  spit(d / "tiny.yaml", "name: tiny-sweep\nworld: " + world("greedy_arena.yaml") +
                            "\nset: [max_steps=5]\nseeds: [1]\n");
  const Proc p =
      run_command("cd " + d.path().string() + " && " + HUNT_EXE + " batch tiny.yaml --quiet 2>&1");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_TRUE(fs::exists(d / "out/tiny-sweep/results.csv"));
}

// `hunt batch SWEEP --out RES/<name>` then `hunt figures --results RES`: the figure is drawn
// from those results, nothing run again and no other folder made.
TEST(SweepResultsDir, FiguresReadWhatBatchWrote) {
  TempDir d;
  const fs::path sweep = small_fig7(d.path());
  const fs::path res = d / "res";
  ASSERT_EQ(run_hunt("batch " + sweep.string() + " --quiet --out " + (res / "fig7-small").string())
                .status,
            0);
  const std::string before = slurp(res / "fig7-small/results.csv");
  const Proc p = figures(d.path(), res);
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(p.out.find("running"), std::string::npos) << p.out;  // nothing to run, nothing said
  EXPECT_EQ(slurp(res / "fig7-small/results.csv"), before);
  EXPECT_FALSE(fs::exists(res / "bcsla_fig7_env1"));
  EXPECT_TRUE(fs::exists(d / "fig/bcsla-fig7a.png"));
}

TEST(SweepResultsDir, FiguresSayWhatTheyRunAndWhy) {
  TempDir d;
  small_fig7(d.path());
  // Nothing there, and the results under the file's stem instead: both said, then run.
  fs::create_directories(d / "res/bcsla_fig7_env1");
  spit(d / "res/bcsla_fig7_env1/results.csv", "point\n");
  Proc p = figures(d.path(), d / "res");
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string dir = (d / "res/fig7-small").string();
  EXPECT_NE(p.out.find("hunt figures: no results of sweep fig7-small in " + dir +
                       "/ (the folder named by its "
                       "`name:`): running its 8 episodes there"),
            std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find((d / "res/bcsla_fig7_env1").string() +
                       "/ holds a results.csv, but is not the folder of the "
                       "sweep's name: rename it to " +
                       dir),
            std::string::npos)
      << p.out;
  EXPECT_EQ(line_count(d / "res/fig7-small/results.csv"), 9u);
  // Part of the results: how many are there and how many are run.
  const std::string full = slurp(d / "res/fig7-small/results.csv");
  spit(d / "res/fig7-small/results.csv",
       full.substr(0, full.find('\n', full.find('\n') + 1) + 1));  // header + 1 row
  p = figures(d.path(), d / "res");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(
      p.out.find(dir + "/results.csv has 1 of the sweep's 8 episodes: running the other 7 there"),
      std::string::npos)
      << p.out;
  EXPECT_EQ(line_count(d / "res/fig7-small/results.csv"), 9u);
}
