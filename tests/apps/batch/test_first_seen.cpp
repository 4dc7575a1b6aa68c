// first_seen: the first tick a working robot had the evader in view, a fact of every run
// (summary.json, results.csv), and what aggregate.csv and `hunt stats` make of it: the runs
// whose evader was never found, and their share. A new fact: no trajectory moves.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "experiments/batch.h"
#include "experiments/survival_stats.h"
#include "hunt/errors.h"
#include "hunt/results_table.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

// The value of column `name` in row `row` (0: the first below the header).
std::string cell(const std::string& csv, size_t row, const std::string& name) {
  std::istringstream in(csv);
  std::string head, line;
  std::getline(in, head);
  for (size_t r = 0; r <= row; ++r) std::getline(in, line);
  const auto h = hunt::csv_split(head), f = hunt::csv_split(line);
  for (size_t i = 0; i < h.size(); ++i)
    if (h[i] == name) return f.at(i);
  ADD_FAILURE() << "no column " << name << " in " << head;
  return "";
}

nlohmann::json summary_of(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

// A static evader across the arena that robots with a 0.3 m range do not find in 100 steps,
// and one 2 m from them that a 12 m range sees at once.
std::string sweep() {
  return "name: fs\nworld: " + world("greedy_arena.yaml") +
         "\nset: [max_steps=100, evader.strategy=static]\nzip:\n"
         "  robot_defaults.sensing_range: [0.3, 12]\n"
         "  evader.pose: [[4, 4, 180], [-4, -4, 0]]\nseeds: [1, 2]\n";
}

}  // namespace

TEST(FirstSeen, ANeverFoundRunHasItEmptyAndCountsInTheShare) {
  TempDir d;
  spit(d / "s.yaml", sweep());
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible --out " +
                          (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string results = slurp(d / "o/results.csv");
  EXPECT_NE(results.find(",capture_step,first_seen,collisions,"), std::string::npos) << results;
  // Point 0 (0.3 m): never found, so the column is empty; point 1 (12 m): a tick, as summary.json
  // of the same episode run alone says.
  for (size_t row : {0u, 1u}) EXPECT_EQ(cell(results, row, "first_seen"), "") << row;
  for (size_t row : {2u, 3u}) {
    const std::string seen = cell(results, row, "first_seen");
    ASSERT_FALSE(seen.empty()) << row;
    const std::string seed = cell(results, row, "seed");
    const fs::path run = d / ("run" + seed);
    ASSERT_EQ(
        run_hunt("run " + world("greedy_arena.yaml") +
                 " --set max_steps=100 --set evader.strategy=static"
                 " --set robot_defaults.sensing_range=12 --set 'evader.pose=[-4,-4,0]' --seed " +
                 seed + " --reproducible --out " + run.string())
            .status,
        0);
    EXPECT_EQ(summary_of(run)["first_seen"].get<int>(), std::stoi(seen)) << seed;
    EXPECT_EQ(std::stoi(seen), 1);  // in view from the start: the first tick decides on it
  }
  const std::string agg = slurp(d / "o/aggregate.csv");
  EXPECT_EQ(cell(agg, 0, "never_found"), "2");
  EXPECT_EQ(cell(agg, 0, "never_found_share"), "1");
  EXPECT_EQ(cell(agg, 1, "never_found"), "0");
  EXPECT_EQ(cell(agg, 1, "never_found_share"), "0");
  // The Markdown table: the never-found count with its share, per point.
  const Proc t = run_hunt("stats " + (d / "o").string() + " --table md -q");
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_NE(t.out.find("| never found |"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("| 2 (1) |"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("| 0 (0) |"), std::string::npos) << t.out;
  // hunt run's summary of a never-found run says null.
  ASSERT_EQ(run_hunt("run " + world("greedy_arena.yaml") +
                     " --set max_steps=100 --set evader.strategy=static"
                     " --set robot_defaults.sensing_range=0.3 --reproducible --out " +
                     (d / "never").string())
                .status,
            0);
  const nlohmann::json never = summary_of(d / "never");
  ASSERT_TRUE(never.contains("first_seen"));
  EXPECT_TRUE(never["first_seen"].is_null());
}

// The engine's first_seen and a BCSLA team's own first sighting (bcsla.first_seen_at, the tick
// its view first held the evader) are the same tick: both are the decision the sighting made.
TEST(FirstSeen, IsTheBcslaTeamsOwnFirstSighting) {
  TempDir d;
  ASSERT_EQ(
      run_hunt("run " + world("bcsla_sim1.yaml") + " --reproducible --out " + (d / "o").string())
          .status,
      0);
  const nlohmann::json s = summary_of(d / "o");
  ASSERT_TRUE(s["first_seen"].is_number_integer());
  EXPECT_EQ(s["first_seen"].get<int>(), s["bcsla"]["first_seen_at"].get<int>());
}

// The reader takes first_seen as a count (empty: never found) and refuses anything else where
// it is; a file without the column (an older hunt's) reads, with no never-found count.
TEST(FirstSeen, ReaderTakesCountsOnly) {
  const std::string head =
      "point,seed,outcome,steps,capture_step,first_seen,collisions,min_clearance,wall_seconds\n";
  const hunt::ResultsTable t =
      hunt::read_results_table(head + "0,1,timeout,10,,,0,,\n0,2,captured,5,5,3,0,,\n", "r.csv");
  ASSERT_TRUE(t.has_first_seen);
  EXPECT_FALSE(t.episodes[0].first_seen);
  EXPECT_EQ(t.episodes[1].first_seen, 3.0);
  EXPECT_TRUE(t.fact_names.empty());  // not a recorded fact
  for (const char* bad : {"x", "-1", "2.5", "07"}) {
    try {
      hunt::read_results_table(head + "0,1,captured,5,5," + std::string(bad) + ",0,,\n", "r.csv");
      ADD_FAILURE() << bad << " was read";
    } catch (const hunt::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("r.csv:2:18: first_seen: '" + std::string(bad) + "'"),
                std::string::npos)
          << e.what();
    }
  }
  const hunt::ResultsTable old = hunt::read_results_table(
      "point,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n"
      "0,1,timeout,10,,0,,\n",
      "old.csv");
  EXPECT_FALSE(old.has_first_seen);
  const std::string agg = hunt::aggregate_csv(
      "point,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n"
      "0,1,timeout,10,,0,,\n");
  EXPECT_EQ(agg.substr(agg.size() - 3), ",,\n");  // never_found, never_found_share: unknown
}

// The restricted mean's interval: mean ± 1.96 s/√n, clipped to the runs' range; none for one run.
TEST(FirstSeen, RestrictedMeanInterval) {
  using hunt::TimedRun;
  // 0, 100, 200, 300, 400: mean 200, s = 158.11, half width 1.959964 · 158.11/√5 = 138.59.
  const auto ci = hunt::restricted_mean_interval(
      {{0, true}, {100, true}, {200, true}, {300, true}, {400, true}});
  ASSERT_TRUE(ci.lo && ci.hi);
  EXPECT_NEAR(*ci.lo, 200 - 138.590, 1e-3);
  EXPECT_NEAR(*ci.hi, 200 + 138.590, 1e-3);
  // 100, 200, 300: 200 ± 113.16 passes both ends of the runs; clipped to 100 and 300.
  const auto both = hunt::restricted_mean_interval({{100, true}, {200, true}, {300, true}});
  EXPECT_EQ(*both.lo, 100.0);
  EXPECT_EQ(*both.hi, 300.0);
  // Three timeouts at 4000 and one capture at 100: mean 3025, the upper bound clipped to 4000.
  const auto cut =
      hunt::restricted_mean_interval({{4000, false}, {4000, false}, {4000, false}, {100, true}});
  EXPECT_EQ(*cut.hi, 4000.0);
  EXPECT_FALSE(hunt::restricted_mean_interval({{5, true}}).lo);
}
