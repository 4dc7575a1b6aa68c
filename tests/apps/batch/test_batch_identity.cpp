// Which sweep a batch directory holds (DIR/sweep.json, experiments/sweep_identity.h): `--resume`
// and `hunt figures` refuse another sweep's results, `--merge` refuses shards of different
// sweeps and an incomplete shard set, and one directory has one writer at a time.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// A small sweep of 2 x 2 grid points; `tau` is the second tau_deg value, `seeds_from` the
// first seed, `world_file` the world (default: the shipped arena).
std::string sweep_text(const std::string& tau = "20", int seeds_from = 1,
                       const std::string& world_file = "") {
  return "name: t\nworld: " + (world_file.empty() ? world("greedy_arena.yaml") : world_file) +
         "\nset: [max_steps=150]\ngrid:\n  team.params.tau_deg: [5, " + tau +
         "]\n  evader.strategy: [safety-motion, static]\nseeds: {from: " +
         std::to_string(seeds_from) + ", count: 2}\n";
}

struct Snapshot {
  std::string results, aggregate, sweep;
};

Snapshot snapshot(const fs::path& dir) {
  return {slurp(dir / "results.csv"), slurp(dir / "aggregate.csv"), slurp(dir / "sweep.json")};
}

void expect_unchanged(const Snapshot& before, const fs::path& dir) {
  const Snapshot now = snapshot(dir);
  EXPECT_EQ(now.results, before.results);
  EXPECT_EQ(now.aggregate, before.aggregate);
  EXPECT_EQ(now.sweep, before.sweep);
}

// Runs the sweep, edits it (`edited` replaces the sweep file's text), resumes: exit 2,
// naming `difference`, nothing written.
void expect_resume_refused(const TempDir& d, const std::string& edited,
                           const std::string& difference) {
  spit(d / "s.yaml", sweep_text());
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  // A torn last row, which a resume would repair: it must stay as it is.
  { std::ofstream(d / "o/results.csv", std::ios::app) << "3,20,static,7,time"; }
  const Snapshot before = snapshot(d / "o");
  ASSERT_FALSE(before.sweep.empty());
  spit(d / "s.yaml", edited);
  const Proc p = run_hunt(cmd + " --resume");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("different sweep"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find(difference), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("delete " + (d / "o").string()), std::string::npos) << p.out;
  expect_unchanged(before, d / "o");
}

}  // namespace

TEST(BatchIdentity, ResumeRefusesAnEditedGridValue) {
  TempDir d;
  expect_resume_refused(d, sweep_text("25"), "grid");
}

TEST(BatchIdentity, ResumeRefusesEditedSeeds) {
  TempDir d;
  expect_resume_refused(d, sweep_text("20", 3), "seeds differ");
}

TEST(BatchIdentity, ResumeRefusesAnEditedWorldFile) {
  TempDir d;
  const std::string arena = slurp(world("greedy_arena.yaml"));
  spit(d / "w.yaml", arena);
  const std::string sweep = sweep_text("20", 1, "w.yaml");  // beside the sweep file
  spit(d / "s.yaml", sweep);
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  const Snapshot before = snapshot(d / "o");
  // The same sweep file, its world edited: the robots' sensing range.
  std::string edited = arena;
  const size_t at = edited.find("sensing_range: 3.0");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 18, "sensing_range: 2.5");
  spit(d / "w.yaml", edited);
  const Proc p = run_hunt(cmd + " --resume");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("resolved world"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("w.yaml"), std::string::npos) << p.out;
  expect_unchanged(before, d / "o");
  // Put back, it resumes (nothing to run) and changes nothing.
  spit(d / "w.yaml", arena);
  ASSERT_EQ(run_hunt(cmd + " --resume").status, 0);
  expect_unchanged(before, d / "o");
}

// Another sweep's folder (another `name:`) is named as such — its name, file and fingerprint —
// instead of the first part it differs in (here its world file, which nobody changed), whether
// its columns match this sweep's or not.
TEST(BatchIdentity, ResumeIntoAnotherSweepsFolderNamesThatSweep) {
  TempDir d;
  std::string arena = slurp(world("greedy_arena.yaml"));
  spit(d / "w.yaml", arena);
  const size_t at = arena.find("sensing_range: 3.0");
  ASSERT_NE(at, std::string::npos);
  arena.replace(at, 18, "sensing_range: 2.5");
  spit(d / "w2.yaml", arena);
  spit(d / "s.yaml", sweep_text("20", 1, "w.yaml"));
  std::string other = sweep_text("20", 1, "w2.yaml");
  other.replace(0, 8, "name: other\n");  // "name: t\n"
  spit(d / "u.yaml", other);
  const std::string columns = "name: third\nworld: w.yaml\nset: [max_steps=150]\nseeds: [1]\n";
  spit(d / "v.yaml", columns);
  const std::string out = " --quiet --reproducible --out " + (d / "o").string();
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + out).status, 0);
  const Snapshot before = snapshot(d / "o");
  EXPECT_NE(before.sweep.find("\"name\": \"t\""), std::string::npos) << before.sweep;
  const std::string fp = nlohmann::json::parse(before.sweep)["fingerprint"];
  for (const char* file : {"u.yaml", "v.yaml"}) {
    const Proc p = run_hunt("batch " + (d / file).string() + out + " --resume");
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find((d / "o").string() + " holds the results of a different sweep, 't' (" +
                         (d / "s.yaml").string() + ", fingerprint " + fp + "), not of '" +
                         (std::string(file) == "u.yaml" ? "other" : "third") + "' (" +
                         (d / file).string() + ", fingerprint "),
              std::string::npos)
        << p.out;
    EXPECT_EQ(p.out.find("resolved world"), std::string::npos) << p.out;
    EXPECT_EQ(p.out.find("columns differ"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("delete " + (d / "o").string()), std::string::npos) << p.out;
    expect_unchanged(before, d / "o");
  }
}

TEST(BatchIdentity, ResumeRefusesResultsWithoutSweepJson) {
  TempDir d;
  spit(d / "s.yaml", sweep_text());
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  fs::remove(d / "o/sweep.json");
  const std::string before = slurp(d / "o/results.csv");
  const Proc p = run_hunt(cmd + " --resume");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("no sweep.json"), std::string::npos) << p.out;
  EXPECT_EQ(slurp(d / "o/results.csv"), before);
  EXPECT_FALSE(fs::exists(d / "o/sweep.json"));
}

// Results of another hunt version are not mixed with this one's; a damaged sweep.json is
// an error, never taken as a match.
TEST(BatchIdentity, ResumeRefusesAnotherVersionOrADamagedSweepJson) {
  TempDir d;
  spit(d / "s.yaml", sweep_text());
  const std::string cmd =
      "batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string();
  ASSERT_EQ(run_hunt(cmd).status, 0);
  std::string json = slurp(d / "o/sweep.json");
  const size_t v = json.find("\"hunt_version\": \"");
  const size_t f = json.find("\"fingerprint\": \"");
  ASSERT_NE(v, std::string::npos);
  ASSERT_NE(f, std::string::npos);
  json.replace(v + 17, json.find('"', v + 17) - (v + 17), "0.0.9");
  json.replace(f + 16, 16, "0123456789abcdef");
  spit(d / "o/sweep.json", json);
  const std::string before = slurp(d / "o/results.csv");
  Proc p = run_hunt(cmd + " --resume");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("hunt's version differs (0.0.9 vs "), std::string::npos) << p.out;
  spit(d / "o/sweep.json", "{\"fingerprint\": ");
  p = run_hunt(cmd + " --resume");
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("not a sweep.json written by hunt batch"), std::string::npos) << p.out;
  EXPECT_EQ(slurp(d / "o/results.csv"), before);
}

TEST(BatchIdentity, ResumeRefusesAnotherShardsDirectory) {
  TempDir d;
  spit(d / "s.yaml", sweep_text());
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --shard 0/2 --out " + (d / "o").string()).status, 0);
  const Snapshot before = snapshot(d / "o");
  const Proc p =
      run_hunt("batch " + s + " --quiet --resume --shard 1/2 --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("holds shard 0/2"), std::string::npos) << p.out;
  expect_unchanged(before, d / "o");
}

TEST(BatchIdentity, FiguresRefuseAnotherSweepsResults) {
  TempDir d;
  fs::create_directories(d / "sweeps");
  const fs::path sweep = d / "sweeps/bcsla_fig7_env1.yaml";
  spit(sweep, sweep_text());
  const fs::path results = d / "res/t";  // the folder of the sweep's name
  ASSERT_EQ(run_hunt("batch " + sweep.string() + " --quiet --out " + results.string()).status, 0);
  const Snapshot before = snapshot(results);
  spit(sweep, sweep_text("20", 5));  // the experiment changed since its results were written
  const Proc p = run_hunt("figures --only bcsla-fig7a --quiet --worlds " + source_dir() +
                          "/worlds --sweeps " + (d / "sweeps").string() + " --results " +
                          (d / "res").string() + " --out " + (d / "fig").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find("seeds differ"), std::string::npos) << p.out;
  expect_unchanged(before, results);
  EXPECT_FALSE(fs::exists(d / "fig/bcsla-fig7a.png"));
}

TEST(BatchIdentity, MergeRefusesShardsOfDifferentSweeps) {
  TempDir d;
  spit(d / "a.yaml", sweep_text("20"));
  spit(d / "b.yaml", sweep_text("25"));  // the same columns, another grid value
  ASSERT_EQ(run_hunt("batch " + (d / "a.yaml").string() + " --quiet --shard 0/2 --out " +
                     (d / "s0").string())
                .status,
            0);
  ASSERT_EQ(run_hunt("batch " + (d / "b.yaml").string() + " --quiet --shard 1/2 --out " +
                     (d / "s1").string())
                .status,
            0);
  const Proc p = run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                          " --quiet --out " + (d / "m").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find((d / "s0").string() + " and " + (d / "s1").string()), std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("grid"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(d / "m"));
  // --allow-partial does not make different sweeps one.
  EXPECT_EQ(run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                     " --allow-partial --quiet --out " + (d / "m").string())
                .status,
            2);
  EXPECT_FALSE(fs::exists(d / "m"));
}

TEST(BatchIdentity, MergeRefusesAnIncompleteShardSetUnlessAllowed) {
  TempDir d;
  spit(d / "s.yaml", sweep_text());
  const std::string s = (d / "s.yaml").string();
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --out " + (d / "full").string()).status, 0);
  for (int i : {0, 2})
    ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --shard " + std::to_string(i) +
                       "/3 --out " + (d / ("s" + std::to_string(i))).string())
                  .status,
              0);
  const std::string merge = "batch --merge " + (d / "s0").string() + " " + (d / "s2").string() +
                            " --quiet --out " + (d / "m").string();
  {
    const Proc p = run_hunt(merge);
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find("shard 1/3"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("5 of the sweep's 8 episodes"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("--allow-partial"), std::string::npos) << p.out;
    EXPECT_FALSE(fs::exists(d / "m"));
  }
  // A shard that stopped short (its last row lost) is named with its count.
  ASSERT_EQ(
      run_hunt("batch " + s + " --quiet --reproducible --shard 1/3 --out " + (d / "s1").string())
          .status,
      0);
  {
    std::string rows = slurp(d / "s1/results.csv");
    rows.erase(rows.rfind('\n', rows.size() - 2) + 1);
    spit(d / "s1/results.csv", rows);
  }
  {
    const Proc p = run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                            " " + (d / "s2").string() + " --quiet --out " + (d / "m").string());
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find((d / "s1").string() + " (shard 1/3) has 2 of its 3 episodes"),
              std::string::npos)
        << p.out;
    EXPECT_FALSE(fs::exists(d / "m"));
  }
  // Allowed, the partial merge is a resumable directory of the whole sweep.
  const Proc p = run_hunt(merge + " --allow-partial");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("partial"), std::string::npos) << p.out;
  EXPECT_EQ(line_count(d / "m/results.csv"), 1u + 5);
  ASSERT_EQ(run_hunt("batch " + s + " --quiet --reproducible --resume --out " + (d / "m").string())
                .status,
            0);
  EXPECT_EQ(slurp(d / "m/results.csv"), slurp(d / "full/results.csv"));
  EXPECT_EQ(slurp(d / "m/aggregate.csv"), slurp(d / "full/aggregate.csv"));
  EXPECT_EQ(slurp(d / "m/sweep.json"), slurp(d / "full/sweep.json"));
}

TEST(BatchIdentity, SecondWriterIntoOneDirectoryIsRefused) {
  TempDir d;
  // A robot that never moves and a static evader: an episode of 10^6 steps that is still
  // running when the second writer comes.
  spit(d / "s.yaml", "name: long\nworld: " + world("greedy_arena.yaml") +
                         "\nset: [evader.strategy=static, robot_defaults.max_step=1e-9, "
                         "robot_defaults.sensing_range=0.5,\n"
                         "      \"robots=[{id: 1, pose: [-6, -6, 45]}]\", \"obstacles=[]\"]\n"
                         "grid: {max_steps: [1000000]}\nseeds: [1]\n");
  const std::string s = (d / "s.yaml").string();
  const pid_t pid = spawn_hunt({"batch", s, "--quiet", "-j", "1", "--out", (d / "o").string()});
  ASSERT_TRUE(wait_for_lines(d / "o/results.csv", 1));
  // The same sweep resumed into the same directory (a resubmitted job while the first still
  // runs): refused, not run twice.
  const Proc p = run_hunt("batch " + s + " --quiet --resume -j 1 --out " + (d / "o").string());
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(p.out.find((d / "o").string()), std::string::npos) << p.out;
  EXPECT_EQ(line_count(d / "o/results.csv"), 1u);  // the first one's header, no row of either
}

// Every results row names the sweep that ran it (sweep_fingerprint), so rows of another
// experiment are refused even where a sweep.json would let them through: results.csv
// files swapped between directories, or rows appended from another sweep's file.
TEST(BatchIdentity, RowsOfAnotherSweepAreRefusedWhereverTheyTurnUp) {
  TempDir d;
  spit(d / "a.yaml", sweep_text("20"));
  spit(d / "b.yaml", sweep_text("25"));  // the same columns, another grid value
  const std::string a = (d / "a.yaml").string(), b = (d / "b.yaml").string();
  ASSERT_EQ(run_hunt("batch " + a + " --quiet --reproducible --out " + (d / "A").string()).status,
            0);
  ASSERT_EQ(run_hunt("batch " + b + " --quiet --reproducible --out " + (d / "B").string()).status,
            0);
  const std::string sweep_b = slurp(d / "B/sweep.json");
  const std::string fp_b = sweep_b.substr(sweep_b.find("\"fingerprint\": \"") + 16, 16);
  const std::string rows_a = slurp(d / "A/results.csv");
  ASSERT_NE(rows_a.find(",sweep_fingerprint,"), std::string::npos);
  ASSERT_EQ(rows_a.find(fp_b), std::string::npos);  // A's rows carry A's fingerprint
  // B's directory with A's results in it: --resume of B refuses, naming both fingerprints.
  fs::create_directories(d / "X");
  spit(d / "X/sweep.json", sweep_b);
  spit(d / "X/results.csv", rows_a);
  const Snapshot before = snapshot(d / "X");
  {
    const Proc p =
        run_hunt("batch " + b + " --quiet --reproducible --resume --out " + (d / "X").string());
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find("another sweep"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find(fp_b), std::string::npos) << p.out;
    EXPECT_EQ(slurp(d / "X/results.csv"), before.results);
    EXPECT_EQ(slurp(d / "X/sweep.json"), before.sweep);
  }
  // The same directory as one shard of a merge: refused, nothing written.
  {
    const Proc p = run_hunt("batch --merge " + (d / "X").string() +
                            " --allow-partial --quiet --out " + (d / "m").string());
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find("another sweep"), std::string::npos) << p.out;
    EXPECT_FALSE(fs::exists(d / "m/results.csv"));
  }
  // Rows of two sweeps in one file: hunt stats will not summarise them as one sample.
  std::string mixed = slurp(d / "B/results.csv");
  mixed += rows_a.substr(rows_a.find('\n') + 1);
  fs::create_directories(d / "M");
  spit(d / "M/results.csv", mixed);
  {
    const Proc p = run_hunt("stats " + (d / "M").string());
    EXPECT_EQ(p.status, 2) << p.out;
    EXPECT_NE(p.out.find("more than one sweep"), std::string::npos) << p.out;
  }
  // Each file on its own is fine.
  EXPECT_EQ(run_hunt("stats " + (d / "A").string()).status, 0);
}
