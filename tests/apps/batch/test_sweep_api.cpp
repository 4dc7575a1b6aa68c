// The library's sweep API (include/hunt/sweep.h): run_sweep writes what `hunt batch` writes, goes
// on with resume, runs shards that merge_sweep_shards combines into the whole, and refuses what
// the command line refuses; read_sweep_results reads the rows back.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hunt/sweep.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

void write_sweep(const fs::path& file) {
  spit(file, "name: api\nworld: " + world("greedy_arena.yaml") +
                 "\nset: [max_steps=200]\ngrid:\n  evader.strategy: [safety-motion, static]\n"
                 "seeds: {from: 1, count: 3}\n");
}

}  // namespace

TEST(SweepApi, RunsResumesShardsAndReadsLikeHuntBatch) {
  TempDir d;
  write_sweep(d / "s.yaml");
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " +
                     (d / "cli").string())
                .status,
            0);
  hunt::SweepOptions o;
  o.out = (d / "api").string();
  o.reproducible = true;
  o.jobs = 2;
  const hunt::SweepRun run = hunt::run_sweep((d / "s.yaml").string(), o);
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(run.out, d / "api");
  for (const char* f : {"results.csv", "aggregate.csv", "sweep.json"})
    EXPECT_EQ(slurp(d / "api" / f), slurp(d / "cli" / f)) << f;

  // An existing results.csv is refused without resume, and resume has nothing left to run.
  EXPECT_THROW(hunt::run_sweep((d / "s.yaml").string(), o), hunt::UsageError);
  o.resume = true;
  EXPECT_TRUE(hunt::run_sweep((d / "s.yaml").string(), o).complete);
  EXPECT_EQ(slurp(d / "api/results.csv"), slurp(d / "cli/results.csv"));

  // Two shards merged are the whole.
  for (int i = 0; i < 2; ++i) {
    hunt::SweepOptions s;
    s.out = (d / ("shard" + std::to_string(i))).string();
    s.reproducible = true;
    s.shard_index = i;
    s.shard_count = 2;
    EXPECT_TRUE(hunt::run_sweep((d / "s.yaml").string(), s).complete);
  }
  EXPECT_THROW(hunt::merge_sweep_shards({(d / "shard0").string()}, (d / "part").string()),
               hunt::UsageError);  // an incomplete set
  hunt::merge_sweep_shards({(d / "shard0").string(), (d / "shard1").string()},
                           (d / "merged").string());
  EXPECT_EQ(slurp(d / "merged/results.csv"), slurp(d / "cli/results.csv"));

  const hunt::ResultsTable t = hunt::read_sweep_results(d / "api");
  ASSERT_EQ(t.episodes.size(), 6u);
  EXPECT_EQ(t.key_names, std::vector<std::string>{"evader.strategy"});
  EXPECT_EQ(t.episodes[0].keys, std::vector<std::string>{"safety-motion"});
  EXPECT_EQ(t.episodes[5].keys, std::vector<std::string>{"static"});
  EXPECT_EQ(t.episodes[5].seed, 3u);

  // What the command line refuses.
  hunt::SweepOptions bad;
  bad.out = (d / "bad").string();
  bad.shard_index = 2;
  bad.shard_count = 2;
  EXPECT_THROW(hunt::run_sweep((d / "s.yaml").string(), bad), hunt::UsageError);
  bad.shard_index = 0;
  bad.max_bytes = 1000;
  EXPECT_THROW(hunt::run_sweep((d / "s.yaml").string(), bad), hunt::UsageError);
  EXPECT_THROW(hunt::run_sweep((d / "absent.yaml").string(), {}), hunt::InputError);
  EXPECT_THROW(hunt::read_sweep_results(d / "bad"), hunt::UsageError);
  EXPECT_FALSE(fs::exists(d / "bad"));
}
