// The numbers a person reads in what `hunt run` and `hunt stats` write: world.yaml's 0.2 as
// 0.2, booleans as true/false, and the proportion bounds exact at the ends (1 for 10/10, 0 for
// 0/10, where computed they come out 0.9999999999999999 and 5.6e-17).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiments/batch.h"
#include "experiments/point_aggregate.h"
#include "hunt/results_table.h"
#include "test_helpers.h"

using namespace hunt_test;

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Point 0: ten captures; point 1: ten timeouts; point 2: seven of ten.
std::string results_csv() {
  std::string csv = "point,team.r_s,seed,outcome,steps,wall_seconds\n";
  for (int p = 0; p < 3; ++p)
    for (int s = 1; s <= 10; ++s) {
      const bool captured = p == 0 || (p == 2 && s <= 7);
      csv += std::to_string(p) + "," +
             (p == 0   ? "0.2"
              : p == 1 ? "2"
                       : "1e-05") +
             "," + std::to_string(s) + "," +
             (captured ? "captured," + std::to_string(100 + s) : std::string("timeout,4000")) +
             ",\n";
    }
  return csv;
}

std::vector<std::string> row(const std::string& csv, size_t line) {
  size_t start = 0;
  for (size_t i = 0; i < line; ++i) start = csv.find('\n', start) + 1;
  return hunt::csv_split(csv.substr(start, csv.find('\n', start) - start));
}

TEST(NumberText, ProportionBoundsAreExactlyOneAndZeroAtTheEnds) {
  const hunt::ResultsTable t = hunt::read_results_table(results_csv(), "results.csv");
  const std::string agg = hunt::aggregate_table_csv(t, hunt::aggregate_points(t));
  const std::vector<std::string> head = row(agg, 0);
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    ADD_FAILURE() << name;
    return size_t(0);
  };
  const std::vector<std::string> all = row(agg, 1), none = row(agg, 2), some = row(agg, 3);
  EXPECT_EQ(all[col("capture_rate")], "1");
  EXPECT_EQ(all[col("capture_ci95_high")], "1");
  EXPECT_EQ(all[col("capture_ci95_low")], "0.7224672001371107");
  EXPECT_EQ(none[col("capture_rate")], "0");
  EXPECT_EQ(none[col("capture_ci95_low")], "0");
  EXPECT_EQ(none[col("capture_ci95_high")], "0.2775327998628892");
  EXPECT_EQ(some[col("capture_rate")], "0.7");
  EXPECT_EQ(all[col("mean_steps")], "105.5");
  // The swept values as the sweep wrote them.
  EXPECT_EQ(all[col("team.r_s")], "0.2");
  EXPECT_EQ(some[col("team.r_s")], "1e-05");
  EXPECT_FALSE(has(agg, "9999999")) << agg;
}

// `hunt stats --table md` rounds for display: the 10/10 interval reads [0.722, 1].
TEST(NumberText, StatsTableShowsTheExactEnds) {
  TempDir d;
  spit(d / "results.csv", results_csv());
  const Proc p = run_hunt("stats " + d.path().string() + " --table md --quiet");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_TRUE(has(p.out, "| 1 [0.722, 1] |")) << p.out;
  EXPECT_TRUE(has(p.out, "| 0 [0, 0.278] |")) << p.out;
  EXPECT_FALSE(has(p.out, "9999999")) << p.out;
}

// A run's world.yaml and summary.json: the values of the world file as written (0.2, 30°),
// booleans as true/false, integers whole; the run from world.yaml is the same run.
TEST(NumberText, RunOutputsReadAsTheWorldWasWritten) {
  TempDir d;
  const Proc p = run_hunt("run " + hunt_test::world("bcsla_sim1.yaml") +
                          " --set max_steps=30 --set dt=0.2 --set team.params.catch_exit=true"
                          " --set 'robots[0].pose=[-8, -8, 30]' --reproducible --quiet --out " +
                          (d / "a").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string yaml = slurp(d / "a/world.yaml"), summary = slurp(d / "a/summary.json");
  EXPECT_TRUE(has(yaml, "\ndt: 0.2\n")) << yaml;
  EXPECT_TRUE(has(yaml, "pose: [-8, -8, 30], radius: 0.2, max_step: 0.1,")) << yaml;
  EXPECT_TRUE(has(yaml, "catch_exit: true,")) << yaml;
  EXPECT_TRUE(has(yaml, "n_prediction: 20,")) << yaml;
  EXPECT_FALSE(has(yaml, "0000000")) << yaml;
  EXPECT_FALSE(has(yaml, "9999999")) << yaml;
  EXPECT_TRUE(has(summary, "\"dt\": 0.2,")) << summary;
  EXPECT_TRUE(has(summary, "\"catch_exit\": true,")) << summary;
  EXPECT_TRUE(has(summary, "\"n_prediction\": 20,")) << summary;
  EXPECT_FALSE(has(summary, "0000000")) << summary;
  // trace.csv's time is step × dt without binary noise: 3 × 0.2 is 0.6000000000000001 as a double.
  const std::string trace = slurp(d / "a/trace.csv");
  EXPECT_TRUE(has(trace, "\n3,0.6,")) << trace.substr(0, 2000);
  EXPECT_TRUE(has(trace, "\n7,1.4,")) << trace.substr(0, 2000);
  for (size_t at = trace.find('\n'); at + 1 < trace.size(); at = trace.find('\n', at + 1)) {
    const std::vector<std::string> cells =
        hunt::csv_split(trace.substr(at + 1, trace.find('\n', at + 1) - at - 1));
    ASSERT_GE(cells.size(), 2u);
    EXPECT_FALSE(has(cells[1], "0000000") || has(cells[1], "9999999"))
        << cells[0] << "," << cells[1];
  }
  // world.yaml reproduces the run, byte for byte.
  const Proc again = run_hunt("run " + (d / "a/world.yaml").string() +
                              " --reproducible --quiet --out " + (d / "b").string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(slurp(d / "b/trace.csv"), slurp(d / "a/trace.csv"));
  EXPECT_EQ(slurp(d / "b/world.yaml"), yaml);
}

}  // namespace
