// hunt batch with randomize and trajectory fingerprints: the random:KEY columns hold the
// values of the world each episode ran, paired across strategies at one seed; fingerprints
// tell identical episodes from different ones; resume, shards and dry runs go on working;
// `hunt run` records the draws and writes the drawn world.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "experiments/batch.h"
#include "test_helpers.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

size_t column(const std::vector<std::string>& head, const std::string& name) {
  for (size_t i = 0; i < head.size(); ++i)
    if (head[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// Two strategies × three seeds in lilcs_sim1, with the evader's heading and the robots'
// x and heading drawn. Lines: the randomize entries are at 6 and 7.
std::string sweep_text(int steps = 150) {
  return "name: r\nworld: " + world("lilcs_sim1.yaml") +
         "\nset: [max_steps=" + std::to_string(steps) +
         "]\ngrid:\n  team.strategy: [lilcs, bcsla]\nrandomize:\n"
         "  evader.pose[2]: {uniform: [0, 360]}\n"
         "  robots[*].pose: {jitter: [0.05, 0, 10]}\n"
         "seeds: [1, 2, 3]\n";
}

// Writes s.yaml into d and runs it; returns results.csv.
std::string run_sweep(const TempDir& d, const std::string& text, const std::string& out,
                      const std::string& extra = "") {
  spit(d / "s.yaml", text);
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " +
                          (d / out).string() + " " + extra);
  EXPECT_EQ(p.status, 0) << p.out;
  return slurp(d / out / "results.csv");
}

}  // namespace

TEST(RandomizeBatch, DrawnColumnsSitBetweenTheKeysAndSeed) {
  TempDir d;
  const auto lines = lines_of(run_sweep(d, sweep_text(), "o"));
  std::string want = "point,team.strategy,random:evader.pose[2]";
  for (int i = 0; i < 4; ++i)
    want += ",random:robots[" + std::to_string(i) + "].pose[0],random:robots[" + std::to_string(i) +
            "].pose[2]";
  want +=
      ",seed,outcome,steps,capture_step,first_seen,collisions,min_clearance,fingerprint,"
      "sweep_fingerprint,wall_seconds";
  ASSERT_EQ(lines.size(), 1u + 6);
  EXPECT_EQ(lines[0], want);
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = hunt::csv_split(lines[i]);
    ASSERT_EQ(f.size(), 21u) << lines[i];
    EXPECT_EQ(f[19], hunt::csv_split(lines[1])[19]) << lines[i];  // every row: the one sweep
    EXPECT_EQ(f[19].size(), 16u) << lines[i];
    EXPECT_EQ(f[18].size(), 16u) << lines[i];  // the fingerprint: 16 hex digits
    EXPECT_EQ(f[18].find_first_not_of("0123456789abcdef"), std::string::npos) << lines[i];
  }
}

// Every approach at one seed starts from the same draws; other seeds draw other values.
TEST(RandomizeBatch, DrawsArePairedAcrossStrategiesAndDifferAcrossSeeds) {
  TempDir d;
  const auto lines = lines_of(run_sweep(d, sweep_text(), "o"));
  std::map<std::string, std::set<std::string>> by_seed;  // seed -> the distinct draw tuples
  std::set<std::string> tuples;
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = hunt::csv_split(lines[i]);
    std::string draws;
    for (size_t c = 2; c < 11; ++c) draws += f[c] + ";";
    by_seed[f[11]].insert(draws);
    tuples.insert(draws);
  }
  ASSERT_EQ(by_seed.size(), 3u);
  for (const auto& [seed, t] : by_seed) EXPECT_EQ(t.size(), 1u) << "seed " << seed;
  EXPECT_EQ(tuples.size(), 3u);
}

// The recorded values are those of the world that ran: what the episode's summary.json says
// it drew, what the trace starts from, and what drawing the sweep's world for that seed gives.
TEST(RandomizeBatch, RecordedValuesAreTheWorldThatRan) {
  TempDir d;
  const auto lines = lines_of(run_sweep(d, sweep_text(), "o", "--traces"));
  const auto head = hunt::csv_split(lines[0]);
  const hunt::SweepSpec sweep = hunt::load_sweep_file((d / "s.yaml").string());
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = hunt::csv_split(lines[i]);
    const std::string dir = "p" + f[0] + "_s" + f[11];
    const auto j = nlohmann::json::parse(slurp(d / "o/traces" / dir / "summary.json"));
    ASSERT_TRUE(j.contains("random")) << dir;
    EXPECT_EQ(j["random"].size(), 9u);
    EXPECT_EQ(j["fingerprint"], f[column(head, "fingerprint")]) << dir;
    const hunt::WorldTemplate t =
        hunt::WorldTemplate::from_file(sweep.world, {"max_steps=150", "team.strategy=" + f[1]},
                                       hunt::strategy_catalog(), sweep.randomize);
    const hunt::WorldSpec w = t.draw(std::stoull(f[11]));
    for (size_t c = 2; c < 11; ++c) {
      const std::string key = head[c].substr(std::string("random:").size());
      EXPECT_EQ(std::stod(f[c]), j["random"][key].get<double>()) << dir << " " << key;
    }
    EXPECT_EQ(hunt::deg2rad(std::stod(f[2])), w.evader.pose.heading) << dir;
    for (int r = 0; r < 4; ++r) {
      EXPECT_EQ(std::stod(f[3 + 2 * r]), w.robots[r].pose.p.x()) << dir;
      EXPECT_EQ(hunt::deg2rad(std::stod(f[4 + 2 * r])), w.robots[r].pose.heading) << dir;
    }
    // trace.csv step 0: the robots' x (floats) and the evader's heading (12 digits).
    const auto trace = lines_of(slurp(d / "o/traces" / dir / "trace.csv"));
    const auto r0 = hunt::csv_split(trace[1]), ev = hunt::csv_split(trace[5]);
    EXPECT_FLOAT_EQ(std::stof(r0[4]), static_cast<float>(w.robots[0].pose.p.x())) << dir;
    EXPECT_NEAR(std::stod(ev[6]), std::stod(f[2]), 1e-9) << dir;
    // The episode's world.yaml (set:, grid values and draws applied) re-runs it exactly.
    const fs::path again = d / ("again_" + dir);
    const Proc run = run_hunt("run " + (d / "o/traces" / dir / "world.yaml").string() + " --seed " +
                              f[11] + " --quiet --reproducible --out " + again.string());
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_EQ(nlohmann::json::parse(slurp(again / "summary.json"))["fingerprint"], j["fingerprint"])
        << dir;
    EXPECT_EQ(slurp(again / "trace.csv"), slurp(d / "o/traces" / dir / "trace.csv")) << dir;
  }
}

// Identical episodes share a fingerprint; different ones do not. tau_deg 5 and 5.0 are one
// world; tau_deg 20 searches differently; the greedy team's search turns differ by seed.
TEST(RandomizeBatch, FingerprintsTellEpisodesApart) {
  TempDir d;
  const std::string text =
      "name: f\nworld: " + world("greedy_arena.yaml") +
      "\nset: [max_steps=200]\ngrid:\n  team.params.tau_deg: [5, 5.0, 20]\nseeds: [1, 2, 3]\n";
  const auto lines = lines_of(run_sweep(d, text, "o"));
  ASSERT_EQ(lines.size(), 1u + 9);
  const size_t fp = column(hunt::csv_split(lines[0]), "fingerprint");
  std::map<std::string, std::string> by;  // "point/seed" -> fingerprint
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = hunt::csv_split(lines[i]);
    by[f[0] + "/" + f[2]] = f[fp];
  }
  std::set<std::string> distinct;
  for (const std::string seed : {"1", "2", "3"}) {
    EXPECT_EQ(by["0/" + seed], by["1/" + seed]) << seed;
    EXPECT_NE(by["0/" + seed], by["2/" + seed]) << seed;
    distinct.insert(by["0/" + seed]);
  }
  EXPECT_EQ(distinct.size(), 3u);
  // Recording the trace does not change the fingerprint.
  EXPECT_EQ(run_sweep(d, text, "t", "--traces"), slurp(d / "o/results.csv"));
}

// Without randomize a seed changes nothing when the evader is seen at once (one episode
// repeated); drawing the evader's heading makes the seeds different episodes.
TEST(RandomizeBatch, DrawingTheHeadingMakesSeedsIndependentEpisodes) {
  TempDir d;
  const std::string base = "name: f\nworld: " + world("bcsla_sim2_env2.yaml") +
                           "\nset: [max_steps=400]\ngrid:\n  evader.pose[0]: [3]\n";
  for (const bool drawn : {false, true}) {
    const std::string text = base +
                             (drawn ? "randomize:\n  evader.pose[2]: {uniform: [0, 360]}\n" : "") +
                             "seeds: [1, 2, 3]\n";
    const auto lines = lines_of(run_sweep(d, text, drawn ? "b" : "a"));
    const size_t fp = column(hunt::csv_split(lines[0]), "fingerprint");
    std::set<std::string> fps;
    for (size_t i = 1; i < lines.size(); ++i) fps.insert(hunt::csv_split(lines[i])[fp]);
    EXPECT_EQ(fps.size(), drawn ? 3u : 1u) << slurp(d / (drawn ? "b" : "a") / "results.csv");
  }
}

TEST(RandomizeBatch, ResumeAndShardsKeepTheDrawnColumns) {
  TempDir d;
  const std::string full = run_sweep(d, sweep_text(), "full");
  const std::string s = (d / "s.yaml").string();
  // A sweep stopped after two episodes, with a torn third row (and the sweep.json it wrote).
  const auto lines = lines_of(full);
  fs::create_directories(d / "k");
  fs::copy_file(d / "full/sweep.json", d / "k/sweep.json");
  spit(d / "k/results.csv",
       lines[0] + "\n" + lines[1] + "\n" + lines[4] + "\n" + lines[2].substr(0, 40));
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --resume --out " + (d / "k").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "k/results.csv"), full);
  EXPECT_EQ(slurp(d / "k/aggregate.csv"), slurp(d / "full/aggregate.csv"));
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --shard " + std::to_string(i) +
                       "/2 --out " + (d / ("s" + std::to_string(i))).string())
                  .status,
              0);
  ASSERT_EQ(run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                     " --quiet --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "m/results.csv"), full);
}

// A results.csv from before the fingerprint column cannot be resumed into (its rows would
// lack it); the message says why.
TEST(RandomizeBatch, ResumeRefusesResultsWithoutFingerprints) {
  TempDir d;
  spit(d / "s.yaml",
       "name: t\nworld: " + world("greedy_arena.yaml") + "\ngrid: {dt: [1]}\nseeds: [1]\n");
  fs::create_directories(d / "o");
  spit(d / "o/results.csv",
       "point,dt,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n"
       "0,1,1,timeout,10,,0,0.5,\n");
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --quiet --resume --out " +
                          (d / "o").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("different sweep"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("no fingerprint column"), std::string::npos) << p.out;
}

// --dry-run draws every (point, seed) world: one made invalid by its draw is reported at the
// randomize entry with the seed and grid point, and nothing is written.
TEST(RandomizeBatch, DryRunRejectsAnInvalidDrawnWorld) {
  TempDir d;
  // lilcs_sim1's bounds are [-8, 8]: robot 4 at x = 4.1 jittered by up to 4 leaves them for
  // some seeds.
  spit(d / "s.yaml", "name: t\nworld: " + world("lilcs_sim1.yaml") +
                         "\ngrid:\n  team.strategy: [lilcs, bcsla]\nrandomize:\n  robots[3].pose: "
                         "{jitter: [4, 0, 0]}\n"
                         "seeds: {from: 1, count: 30}\n");
  const Proc p =
      run_hunt("batch " + (d / "s.yaml").string() + " --dry-run --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("s.yaml:6:3: randomize.robots[3].pose: with seed "), std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("the drawn world is invalid: robots[3].pose: robot 4 is outside the bounds"),
            std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("(grid point 0)"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "o"));
}

// Errors that need the world (here an unknown key path) are still reported in the sweep file.
TEST(RandomizeBatch, EntryErrorsAreAtTheSweepFilesEntry) {
  TempDir d;
  spit(d / "s.yaml", "name: t\nworld: " + world("greedy_arena.yaml") +
                         "\nrandomize:\n  evader.pse[2]: {uniform: [0, 360]}\nseeds: [1]\n");
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --dry-run");
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.out.find("s.yaml:4:3: randomize.evader.pse[2]: unknown key path: the world has no "
                       "'evader.pse', did you "
                       "mean 'evader.pose'?"),
            std::string::npos)
      << p.out;
}

// `hunt run` draws a world's randomize block for its seed: summary.json records the draws
// (the same as the batch row of that seed), world.yaml is the drawn world without the block,
// and running world.yaml again is the same episode.
TEST(RandomizeRun, RecordsTheDrawsAndWritesTheDrawnWorld) {
  TempDir d;
  const std::string batch = run_sweep(d, sweep_text(), "o");
  spit(d / "w.yaml", slurp(world("lilcs_sim1.yaml")) +
                         "randomize:\n  evader.pose[2]: {uniform: [0, 360]}\n  robots[*].pose: "
                         "{jitter: [0.05, 0, 10]}\n");
  ASSERT_EQ(run_hunt("run " + (d / "w.yaml").string() +
                     " --seed 2 --strategy bcsla --set max_steps=150 --quiet "
                     "--reproducible --out " +
                     (d / "r").string())
                .status,
            0);
  const auto j = nlohmann::json::parse(slurp(d / "r/summary.json"));
  ASSERT_TRUE(j.contains("random"));
  const auto lines = lines_of(batch);
  const auto head = hunt::csv_split(lines[0]);
  bool found = false;
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = hunt::csv_split(lines[i]);
    if (f[1] != "bcsla" || f[11] != "2") continue;
    found = true;
    for (size_t c = 2; c < 11; ++c)
      EXPECT_EQ(j["random"][head[c].substr(7)].get<double>(), std::stod(f[c])) << head[c];
    EXPECT_EQ(j["fingerprint"], f[column(head, "fingerprint")]);
  }
  EXPECT_TRUE(found);
  const std::string drawn = slurp(d / "r/world.yaml");
  EXPECT_EQ(drawn.find("\nrandomize:"), std::string::npos);
  ASSERT_EQ(run_hunt("run " + (d / "r/world.yaml").string() + " --quiet --reproducible --out " +
                     (d / "r2").string())
                .status,
            0);
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "r2/summary.json"))["fingerprint"], j["fingerprint"]);
  EXPECT_EQ(slurp(d / "r2/trace.csv"), slurp(d / "r/trace.csv"));
  // `hunt check` lists the entries of the undrawn world.
  const Proc c = run_hunt("check " + (d / "w.yaml").string());
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("robots[*].pose: {jitter: [0.05, 0, 10]}"), std::string::npos) << c.out;
}

// The shipped sweeps draw what their papers leave free: the Fig. 7 sweeps the evader's
// heading; the LILCS robustness sweeps that and the robots' headings, never their positions.
TEST(RandomizeBatch, ShippedSweepsDrawTheFreeConditions) {
  for (const char* name : {"bcsla_fig7_env1", "bcsla_fig7_env2"}) {
    const hunt::SweepSpec s = hunt::load_sweep_file(source_dir() + "/sweeps/" + name + ".yaml");
    ASSERT_EQ(s.randomize.size(), 1u) << name;
    EXPECT_EQ(s.randomize[0].key, "evader.pose[2]");
    EXPECT_EQ(s.randomize[0].dist, hunt::Distribution::Uniform);
    EXPECT_EQ(s.randomize[0].args, (std::vector<double>{0, 360}));
  }
  for (int k = 1; k <= 3; ++k) {
    const std::string path =
        source_dir() + "/sweeps/lilcs_robustness_sim" + std::to_string(k) + ".yaml";
    const hunt::SweepSpec s = hunt::load_sweep_file(path);
    ASSERT_EQ(s.randomize.size(), 2u) << path;
    EXPECT_EQ(s.randomize[0].key, "evader.pose[2]");
    EXPECT_EQ(s.randomize[1].key, "robots[*].pose");
    ASSERT_EQ(s.randomize[1].dist, hunt::Distribution::Jitter);
    EXPECT_EQ(s.randomize[1].args[0], 0.0);  // x and y stay the paper's
    EXPECT_EQ(s.randomize[1].args[1], 0.0);
    EXPECT_GT(s.randomize[1].args[2], 0.0);
    TempDir d;
    const Proc p = run_hunt("batch " + path + " --dry-run");
    EXPECT_EQ(p.status, 0) << p.out;
    EXPECT_NE(p.out.find("drawn per seed: robots[*].pose {jitter: [0, 0, 10]}"), std::string::npos)
        << p.out;
  }
}
