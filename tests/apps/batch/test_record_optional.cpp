// `record:` facts written BLOCK.KEY? : a fact only some of a sweep's team strategies write is an
// empty column where it is absent, and is still checked where it is written; a seed cannot be
// swept.
#include <gtest/gtest.h>

#include <sstream>

#include "experiments/batch.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// LILCS and BCSLA on LILCS Simulation 1 (as the shipped robustness sweeps), short.
std::string sweep(const std::string& record) {
  return "name: t\nworld: " + world("lilcs_sim1.yaml") +
         "\nset: [max_steps=200]\ngrid:\n  team.strategy: [lilcs, bcsla]\nseeds: [1, 2]\nrecord: " +
         record + "\n";
}

}  // namespace

TEST(RecordOptional, EmptyWhereTheStrategyDoesNotWriteTheBlock) {
  TempDir d;
  spit(d / "s.yaml", sweep("\n  - bcsla.leader_changes?\n  - lilcs.catch_judgements?"));
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " +
                          (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  std::stringstream ss(slurp(d / "o/results.csv"));
  std::string head;
  std::getline(ss, head);
  const auto h = hunt::csv_split(head);
  ASSERT_GE(h.size(), 2u);
  EXPECT_EQ(h[h.size() - 2], "bcsla.leader_changes");  // the column is the fact, without the '?'
  EXPECT_EQ(h.back(), "lilcs.catch_judgements");
  int rows = 0;
  for (std::string l; std::getline(ss, l); ++rows) {
    const auto f = hunt::csv_split(l);
    ASSERT_EQ(f.size(), h.size()) << l;
    const bool bcsla = f[1] == "bcsla";
    // Both facts are integers, never null: empty exactly where the block is not written.
    EXPECT_EQ(f[f.size() - 2].empty(), !bcsla) << l;
    EXPECT_EQ(f.back().empty(), bcsla) << l;
  }
  EXPECT_EQ(rows, 4);
}

TEST(RecordOptional, StillCheckedWhereWrittenAndStrictWithoutTheMark) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      // A misspelt key of a block a grid point writes.
      {"[\"bcsla.leader_change?\"]",
       "s.yaml:7:10: record[0]: 'bcsla.leader_change' is not in the summary of team "
       "strategy 'bcsla' (grid point 1); did you mean 'bcsla.leader_changes'?"},
      // A block no grid point writes: an empty column everywhere is a mistake.
      {"[\"bcsl.leader_changes?\"]",
       "s.yaml:7:10: record[0]: 'bcsl.leader_changes?': no grid point writes a 'bcsl' "
       "block"},
      // Without the '?', every grid point must write it.
      {"[bcsla.leader_changes]",
       "s.yaml:7:10: record[0]: 'bcsla.leader_changes' is not in the summary of team "
       "strategy 'lilcs' (grid point 0)"},
  };
  for (const auto& [record, message] : cases) {
    TempDir d;
    spit(d / "s.yaml", sweep(record));
    const Proc p =
        run_hunt("batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string());
    EXPECT_EQ(p.status, 2) << record << "\n" << p.out;
    EXPECT_NE(p.out.find(message), std::string::npos) << record << "\n" << p.out;
    EXPECT_FALSE(fs::exists(d / "o")) << record;
  }
}

TEST(RecordOptional, DryRunSaysWhichFactsMayBeEmpty) {
  TempDir d;
  spit(d / "s.yaml", sweep("[\"bcsla.leader_changes?\"]"));
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --dry-run");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(
      p.out.find("recorded: bcsla.leader_changes (empty where the grid point does not write it)"),
      std::string::npos)
      << p.out;
}

// The command line's view of the rule io/sweep_spec.cpp enforces: exit 2, located, nothing
// written, and results.csv never gets a second seed column.
TEST(SweepSeeds, SweptSeedIsExit2AndWritesNothing) {
  TempDir d;
  spit(d / "s.yaml",
       "name: t\nworld: " + world("greedy_arena.yaml") + "\ngrid:\n  seed: [1, 2]\nseeds: [1]\n");
  const Proc p =
      run_hunt("batch " + (d / "s.yaml").string() + " --quiet --out " + (d / "o").string());
  EXPECT_EQ(p.status, 2) << p.out;
  EXPECT_NE(
      p.out.find(
          "s.yaml:4:3: grid.seed: not a key to sweep: an episode's seed comes from `seeds:` (5:8)"),
      std::string::npos)
      << p.out;
  EXPECT_FALSE(fs::exists(d / "o"));
}
