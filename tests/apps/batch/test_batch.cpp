// hunt batch: determinism across --jobs and shards, merge, resume after a kill, SIGINT,
// sweep-file errors, and the aggregate statistics.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include "experiments/batch.h"
#include "experiments/batch_stats.h"
#include "test_helpers.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

std::string sweep_text(int steps, int seeds) {
  return "name: t\nworld: " + world("greedy_arena.yaml") +
         "\nset: [max_steps=" + std::to_string(steps) +
         "]\ngrid:\n  team.params.tau_deg: [5, 20]\n  evader.strategy: [safety-motion, static]\n"
         "seeds: {from: 1, count: " +
         std::to_string(seeds) + "}\n";
}

}  // namespace

TEST(Batch, ResultsIndependentOfJobs) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(300, 4));
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible -j 1 --out " +
                     (d / "a").string())
                .status,
            0);
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible -j 2 --out " +
                     (d / "b").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "a/results.csv"), slurp(d / "b/results.csv"));
  EXPECT_EQ(slurp(d / "a/aggregate.csv"), slurp(d / "b/aggregate.csv"));
  EXPECT_EQ(line_count(d / "a/results.csv"), 1u + 4 * 4);
  EXPECT_EQ(line_count(d / "a/aggregate.csv"), 1u + 4);
}

TEST(Batch, ShardsMergeIntoTheUnshardedRun) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(300, 5));
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --out " + (d / "full").string()).status, 0);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --shard " + std::to_string(i) +
                       "/3 --out " + (d / ("s" + std::to_string(i))).string())
                  .status,
              0);
  // Disjoint slices that cover everything.
  EXPECT_EQ(line_count(d / "s0/results.csv") + line_count(d / "s1/results.csv") +
                line_count(d / "s2/results.csv"),
            3u + 20);
  ASSERT_EQ(run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() + " " +
                     (d / "s2").string() + " --quiet --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "m/results.csv"), slurp(d / "full/results.csv"));
  EXPECT_EQ(slurp(d / "m/aggregate.csv"), slurp(d / "full/aggregate.csv"));
}

TEST(Batch, GnuParallelShards) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_FAIL() << "GNU parallel is not installed (scripts/setup.sh installs it)";
  TempDir d;
  spit(d / "s.yaml", sweep_text(200, 3));
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --out " + (d / "full").string()).status, 0);
  const std::string cmd = "parallel --will-cite -j 2 " + std::string(HUNT_EXE) + " batch " + s +
                          " --quiet --reproducible --shard {}/4 --out " +
                          (d / "shard-{}").string() + " ::: 0 1 2 3";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_EQ(run_hunt("batch --merge " + (d / "shard-0").string() + " " + (d / "shard-1").string() +
                     " " + (d / "shard-2").string() + " " + (d / "shard-3").string() +
                     " --quiet --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "m/results.csv"), slurp(d / "full/results.csv"));
}

TEST(Batch, SlurmArrayScriptRunsEachTask) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(200, 3));
  for (int i = 0; i < 2; ++i) {
    const std::string cmd =
        "HUNT=" + std::string(HUNT_EXE) + " SLURM_ARRAY_TASK_ID=" + std::to_string(i) +
        " SLURM_ARRAY_TASK_COUNT=2 bash " + source_dir() + "/examples/slurm/hunt-array.sbatch " +
        (d / "s.yaml").string() + " " + (d / "o").string() + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  ASSERT_EQ(run_hunt("batch --merge " + (d / "o/shard-0").string() + " " +
                     (d / "o/shard-1").string() + " --quiet --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(line_count(d / "m/results.csv"), 1u + 12);
}

TEST(Batch, ResumeAfterKillMatchesUninterruptedRun) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(3000, 10));
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --out " + (d / "full").string()).status, 0);
  const pid_t pid =
      spawn_hunt({"batch", s, "--quiet", "--reproducible", "-j", "1", "--out", (d / "k").string()});
  // Kill it hard once a few rows are written, mid-sweep.
  wait_for_lines(d / "k/results.csv", 4);
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  const size_t before = line_count(d / "k/results.csv");
  ASSERT_GE(before, 4u);
  ASSERT_LT(before, 41u) << "the sweep finished before it could be killed";
  // Simulate a torn last row as a crash mid-write could leave.
  {
    std::ofstream torn(d / "k/results.csv", std::ios::app);
    torn << "3,20,static,7,time";
  }
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --resume --out " + (d / "k").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "k/results.csv"), slurp(d / "full/results.csv"));
  EXPECT_EQ(slurp(d / "k/aggregate.csv"), slurp(d / "full/aggregate.csv"));
}

TEST(Batch, SigintFinishesCleanlyAndResumes) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(3000, 10));
  const std::string s = (d / "s.yaml").string();
  const pid_t pid =
      spawn_hunt({"batch", s, "--reproducible", "-j", "1", "--out", (d / "k").string()});
  wait_for_lines(d / "k/results.csv", 3);
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  EXPECT_TRUE(fs::exists(d / "k/aggregate.csv"));
  const size_t kept = line_count(d / "k/results.csv");
  EXPECT_GE(kept, 3u);
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --resume --out " + (d / "k").string())
                .status,
            0);
  EXPECT_EQ(line_count(d / "k/results.csv"), 41u);
}

TEST(Batch, ExistingResultsNeedResume) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(100, 2));
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  const std::string before = slurp(d / "o/results.csv");
  const Proc p = run_hunt(cmd);
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("--resume"), std::string::npos);
  EXPECT_EQ(slurp(d / "o/results.csv"), before);
  // Resuming a complete sweep runs nothing and changes nothing.
  ASSERT_EQ(run_hunt(cmd + " --resume").status, 0);
  EXPECT_EQ(line_count(d / "o/results.csv"), 1u + 8);
}

TEST(Batch, ResumeRefusesAnotherSweepsResults) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(100, 2));
  ASSERT_EQ(
      run_hunt("batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string()).status,
      0);
  spit(d / "t.yaml",
       "name: t\nworld: " + world("greedy_arena.yaml") + "\ngrid: {dt: [1]}\nseeds: [1]\n");
  const Proc p = run_hunt("batch " + (d / "t.yaml").string() + " --quiet --resume --out " +
                          (d / "o").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("different sweep"), std::string::npos) << p.out;
}

TEST(Batch, BadShardOptionIsExit2) {
  TempDir d;
  spit(d / "s.yaml", sweep_text(100, 2));
  for (const char* bad : {"3/3", "-1/2", "a/b", "1", "1/0"}) {
    const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --shard " + bad + " --out " +
                            (d / "o").string());
    EXPECT_EQ(p.status, 2) << bad;
    EXPECT_FALSE(fs::exists(d / "o")) << bad;
  }
}

// Sweep-file errors carry file:line:column and the key, like worlds, and write nothing.
struct BadSweep {
  const char* name;
  std::string text;
  std::string where;  // expected "file:line:col: key"
};

TEST(SweepErrors, EachRuleNamesTheLocation) {
  const std::string w = world("greedy_arena.yaml");
  const std::vector<BadSweep> cases = {
      {"unknown key", "name: t\nworld: " + w + "\ngird: {dt: [1]}\nseeds: [1]\n", ":3:1: gird"},
      {"did you mean", "name: t\nworld: " + w + "\nseed: [1]\n", ":3:1: seed"},
      {"missing seeds", "name: t\nworld: " + w + "\n", ":1:1: seeds"},
      {"missing world", "name: t\nseeds: [1]\n", ":1:1: world"},
      {"world not found", "name: t\nworld: nowhere.yaml\nseeds: [1]\n", ":2:8: world"},
      {"bad seeds", "name: t\nworld: " + w + "\nseeds: {from: 1, cont: 3}\n", ":3:18: seeds.cont"},
      {"negative seed", "name: t\nworld: " + w + "\nseeds: [-4]\n", ":3:9: seeds[0]"},
      {"empty grid list", "name: t\nworld: " + w + "\ngrid:\n  dt: []\nseeds: [1]\n",
       ":4:7: grid.dt"},
      {"zip lengths",
       "name: t\nworld: " + w + "\nzip:\n  dt: [1, 2]\n  max_steps: [5]\nseeds: [1]\n",
       ":5:3: zip.max_steps"},
      {"bad grid value",
       "name: t\nworld: " + w + "\ngrid:\n  team.strategy: [greedy, gredy]\nseeds: [1]\n",
       ":4:27: grid.team.strategy"},
      {"bad grid key", "name: t\nworld: " + w + "\ngrid:\n  team.parms.x: [1]\nseeds: [1]\n",
       ":4:"},
      {"not yaml", "name: [t\n", ":"},
      {"record not a list", "name: t\nworld: " + w + "\nseeds: [1]\nrecord: ddr.max_M\n",
       ":4:9: record"},
      {"record not BLOCK.KEY", "name: t\nworld: " + w + "\nseeds: [1]\nrecord: [max_M]\n",
       ":4:10: record[0]"},
      {"record twice", "name: t\nworld: " + w + "\nseeds: [1]\nrecord: [a.b, a.b]\n",
       ":4:15: record[1]"},
      {"greedy has no block", "name: t\nworld: " + w + "\nseeds: [1]\nrecord: [ddr.max_M]\n",
       ":4:10: record[0]"},
      {"no such fact",
       "name: t\nworld: " + world("ddr_decrease.yaml") + "\nseeds: [1]\nrecord: [ddr.max_m]\n",
       ":4:10: record[0]: 'ddr.max_m' is not in the summary of team strategy 'ddr-bounded' (grid "
       "point 0); "
       "did you mean 'ddr.max_M'?"},
  };
  for (const auto& c : cases) {
    TempDir d;
    spit(d / "s.yaml", c.text);
    const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --out " + (d / "o").string());
    EXPECT_EQ(p.status, 2) << c.name << "\n" << p.out;
    EXPECT_NE(p.out.find("s.yaml" + c.where), std::string::npos) << c.name << "\n" << p.out;
    EXPECT_FALSE(fs::exists(d / "o")) << c.name;
  }
}

// `record:` adds summary facts as results.csv columns; they survive resume and merge.
TEST(Batch, RecordedSummaryFactsAreColumns) {
  TempDir d;
  spit(d / "s.yaml",
       "name: t\nworld: " + world("ddr_decrease.yaml") +
           "\nset: [dt=0.001, max_steps=3700]\ngrid:\n  team.params.L_goal: [1.5, 9]\n"
           "seeds: [1, 2]\nrecord: [ddr.max_M, ddr.submotions, ddr.goal_time]\n");
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible -j 2 --out " + (d / "a").string()).status,
      0);
  const std::string res = slurp(d / "a/results.csv");
  std::stringstream ss(res);
  std::string head;
  std::getline(ss, head);
  EXPECT_EQ(head,
            "point,team.params.L_goal,seed,outcome,steps,capture_step,first_seen,collisions,"
            "min_clearance,fingerprint,sweep_fingerprint,wall_seconds,ddr.max_M,ddr.submotions,"
            "ddr.goal_time");
  int n = 0;
  for (std::string l; std::getline(ss, l); ++n) {
    const auto f = hunt::csv_split(l);
    ASSERT_EQ(f.size(), 15u) << l;
    EXPECT_EQ(f[9].size(), 16u) << l;                    // the trajectory fingerprint
    EXPECT_EQ(f[10].size(), 16u) << l;                   // the sweep's fingerprint
    EXPECT_LT(std::stod(f[12]), 0.0) << l;               // Theorem 1: M < 0 throughout
    EXPECT_EQ(f[13].find('.'), std::string::npos) << l;  // an integer fact
    if (f[3] == "goal_reached")
      EXPECT_FALSE(f[14].empty()) << l;
    else
      EXPECT_TRUE(f[14].empty()) << l;  // null: never reached
  }
  EXPECT_EQ(n, 4);
  EXPECT_NE(res.find(",timeout,"), std::string::npos);  // L_goal 9 is out of reach in 3.7 s
  // The aggregate ignores recorded columns; shards merge to the same bytes.
  EXPECT_EQ(line_count(d / "a/aggregate.csv"), 3u);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --shard " + std::to_string(i) +
                       "/2 --out " + (d / ("s" + std::to_string(i))).string())
                  .status,
              0);
  ASSERT_EQ(run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                     " --quiet --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "m/results.csv"), res);
  EXPECT_EQ(slurp(d / "m/aggregate.csv"), slurp(d / "a/aggregate.csv"));
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --resume --out " + (d / "a").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "a/results.csv"), res);
}

TEST(SweepSpec, GridIsTheCartesianProductAndZipPairs) {
  const std::string w = world("greedy_arena.yaml");
  const hunt::SweepSpec s =
      hunt::load_sweep_text("name: t\nworld: " + w +
                                "\nzip:\n  dt: [1, 2]\n  max_steps: [10, 20]\ngrid:\n  "
                                "team.params.tau_deg: [5, 10, 15]\nseeds: {from: 3, count: 2}\n",
                            "t.yaml", ".");
  EXPECT_EQ(s.point_count(), 6u);
  EXPECT_EQ(s.episode_count(), 12u);
  EXPECT_EQ(s.keys(), (std::vector<std::string>{"dt", "max_steps", "team.params.tau_deg"}));
  EXPECT_EQ(s.seeds, (std::vector<uint64_t>{3, 4}));
  const auto p4 = s.point(4);  // zip index 1 (dt 2, max_steps 20), tau 10
  EXPECT_EQ(p4[0]->text, "2");
  EXPECT_EQ(p4[1]->text, "20");
  EXPECT_EQ(p4[2]->text, "10");
}

TEST(Aggregate, HandMadeResults) {
  const std::string results =
      "point,evader.pose,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n"
      "0,\"[4, 0, 180]\",1,captured,100,100,0,0.1,0.5\n"
      "0,\"[4, 0, 180]\",2,captured,300,300,0,0.1,0.5\n"
      "0,\"[4, 0, 180]\",3,timeout,4000,,0,0.1,1.5\n"
      "0,\"[4, 0, 180]\",4,captured,200,200,0,0.1,0.5\n"
      "1,\"[8, 0, 180]\",1,timeout,4000,,0,0.1,1\n";
  const std::string agg = hunt::aggregate_csv(results);
  const auto lines = [&] {
    std::vector<std::string> v;
    std::stringstream ss(agg);
    for (std::string l; std::getline(ss, l);) v.push_back(l);
    return v;
  }();
  ASSERT_EQ(lines.size(), 3u);
  const auto f = hunt::csv_split(lines[1]);
  // point,key,runs,captured,goal,timeout,escaped,rate,lo,hi,success,mean,median,p90,wall,
  // distinct,km_median,km_lo,km_hi,rmst,rmst_lo,rmst_hi,never_found,never_found_share
  EXPECT_EQ(f[1], "[4, 0, 180]");
  EXPECT_EQ(f[2], "4");
  EXPECT_EQ(f[3], "3");
  EXPECT_EQ(f[5], "1");
  EXPECT_EQ(f[7], "0.75");
  const hunt::Interval95 ci = hunt::wilson_interval(3, 4);
  EXPECT_NEAR(ci.lo, 0.3006418, 1e-6);  // Wilson 95% for 3/4
  EXPECT_NEAR(ci.hi, 0.9544127, 1e-6);
  EXPECT_NEAR(std::stod(f[8]), ci.lo, 1e-12);
  EXPECT_EQ(f[11], "200");  // mean of 100, 300, 200
  EXPECT_EQ(f[12], "200");  // median
  EXPECT_EQ(f[13], "300");  // p90 by nearest rank: ceil(0.9*3) = 3rd
  EXPECT_EQ(f[14], "0.75");
  // Then distinct, km_median_steps, its CI low/high, rmst_steps. Kaplan–Meier over 100, 200,
  // 300 and 4000 censored: S 0.75, 0.5 → median 200; lower band 0.128 at 100 → 100; upper band
  // 0.845 at 200, 0.665 at 300, then only censoring → empty. RMST = 4600/4. No fingerprint
  // column: distinct empty.
  ASSERT_EQ(f.size(), 24u);
  EXPECT_EQ(f[15], "");
  EXPECT_EQ(f[16], "200");
  EXPECT_EQ(f[17], "100");
  EXPECT_EQ(f[18], "");
  EXPECT_EQ(f[19], "1150");
  // Then rmst_ci95_low/high: 1150 ± 1.959964 · s/√4, s² = 10850000/3, so ± 1863.68; the low
  // bound clipped to the smallest run (100). No first_seen column: never_found and its share
  // are empty.
  EXPECT_EQ(f[20], "100");
  EXPECT_NEAR(std::stod(f[21]), 3013.68, 0.01);
  EXPECT_EQ(f[22], "");
  EXPECT_EQ(f[23], "");
  const auto g = hunt::csv_split(lines[2]);
  EXPECT_EQ(g[7], "0");
  EXPECT_EQ(g[11], "");  // no captured runs: no step statistics
  EXPECT_EQ(g[16], "");  // nor a Kaplan–Meier median
  EXPECT_EQ(g[19], "4000");
}

TEST(Aggregate, StatisticsHelpers) {
  EXPECT_DOUBLE_EQ(hunt::median_of({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(hunt::median_of({4, 1, 2, 3}), 2.5);
  EXPECT_DOUBLE_EQ(hunt::percentile_of({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9), 9);
  const hunt::Interval95 zero = hunt::wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(zero.lo, 0.0);
  EXPECT_NEAR(zero.hi, 0.2775328, 1e-6);
  const hunt::Interval95 all = hunt::wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 0.7224672, 1e-6);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  // Exact at the ends for every n (computed, 0/3 gave 5.55e-17 and 10/10 0.9999999999999999).
  for (long n = 1; n <= 200; ++n) {
    ASSERT_EQ(hunt::wilson_interval(0, n).lo, 0.0) << n;
    ASSERT_EQ(hunt::wilson_interval(n, n).hi, 1.0) << n;
  }
}

TEST(Csv, QuotesRoundTrip) {
  for (const std::string s : {"plain", "[4, 0, 180]", "say \"hi\"", ""}) {
    const auto f = hunt::csv_split("a," + hunt::csv_field(s) + ",b");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[1], s);
  }
}

// Every shipped sweep validates (every grid point's world loads) without running.
TEST(ShippedSweeps, EverySweepValidates) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(source_dir() + "/sweeps")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    TempDir d;
    const Proc p =
        run_hunt("batch " + e.path().string() + " --dry-run --out " + (d / "o").string());
    EXPECT_EQ(p.status, 0) << e.path() << "\n" << p.out;
    EXPECT_NE(p.out.find("episodes"), std::string::npos) << p.out;
    EXPECT_FALSE(fs::exists(d / "o"));
  }
  EXPECT_GE(n, 5u);
}
