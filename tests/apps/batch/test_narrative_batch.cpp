// hunt batch and a world's narrative: `record:` takes narrative.* facts when every grid
// point's world names a narrative (a located error otherwise), the columns hold each
// episode's verdict (as its summary.json does), the shipped narrative sweeps are one point
// × 50 seeds, and `--merge` warns about collapsed replicates as a batch does.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "experiments/batch.h"
#include "test_helpers.h"
#include "hunt/sweep_spec.h"

using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(csv);
  for (std::string l; std::getline(ss, l);) rows.push_back(hunt::csv_split(l));
  return rows;
}

size_t column(const std::vector<std::string>& head, const std::string& name) {
  for (size_t i = 0; i < head.size(); ++i)
    if (head[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

// lilcs_sim1 names lilcs-sim1; seed 1 tells the story (docs/results-lilcs.md).
TEST(NarrativeBatch, RecordedNarrativeFactsAreColumns) {
  TempDir d;
  spit(d / "s.yaml",
       "name: n\nworld: " + world("lilcs_sim1.yaml") +
           "\nseeds: [1, 2, 3]\nrecord: [lilcs.predict_entries, narrative.happened, "
           "narrative.capture_robot_max_distance, narrative.evader_obstacle_clearance]\n");
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() +
                          " -q --reproducible --traces -j 2 --out " + (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const auto rows = rows_of(slurp(d / "o/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const auto& head = rows[0];
  ASSERT_GE(head.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(head.end() - 4, head.end()),
            (std::vector<std::string>{"lilcs.predict_entries", "narrative.happened",
                                      "narrative.capture_robot_max_distance",
                                      "narrative.evader_obstacle_clearance"}));
  const size_t happened = column(head, "narrative.happened"),
               dmax = column(head, "narrative.capture_robot_max_distance"),
               seed = column(head, "seed"), outcome = column(head, "outcome");
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    ASSERT_EQ(r.size(), head.size());
    EXPECT_TRUE(r[happened] == "0" || r[happened] == "1") << r[happened];
    if (r[seed] == "1") {
      EXPECT_EQ(r[happened], "1");
    }
    EXPECT_EQ(r[dmax].empty(), r[outcome] != "captured");  // null unless captured
    // The column is the episode's summary.json verdict.
    const nlohmann::json s =
        nlohmann::json::parse(slurp(d / "o/traces" / ("p0_s" + r[seed]) / "summary.json"));
    EXPECT_EQ(std::to_string(s.at("narrative").at("happened").get<int>()), r[happened]);
    EXPECT_FALSE(s.at("narrative").at("why").get<std::string>().empty());
  }
}

TEST(NarrativeBatch, NarrativeFactsOfAWorldNamingNoneAreALocatedError) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name: n\nworld: " + world("greedy_arena.yaml") +
           "\nseeds: [1]\nrecord: [narrative.happened]\n",
       "s.yaml:4:10: record[0]: 'narrative.happened' is a narrative fact, and the world (grid "
       "point 0) names no "
       "narrative"},
      // Beside a team fact, with the narrative named: a near name is suggested.
      {"name: n\nworld: " + world("lilcs_sim1.yaml") +
           "\nseeds: [1]\nrecord: [lilcs.predict_entries, narrative.hapened]\n",
       "s.yaml:4:33: record[1]: 'narrative.hapened' is not in the narrative block; did you mean "
       "'narrative.happened'?"},
  };
  for (const auto& [text, where] : cases) {
    TempDir d;
    spit(d / "s.yaml", text);
    const Proc p = run_hunt("batch " + (d / "s.yaml").string() + " --out " + (d / "o").string());
    EXPECT_EQ(p.status, 2) << text << "\n" << p.out;
    EXPECT_NE(p.out.find(where), std::string::npos) << text << "\n" << p.out;
    EXPECT_FALSE(fs::exists(d / "o"));
  }
}

// Each shipped narrative sweep: its world (naming the narrative), 50 seeds, one point,
// narrative.happened and the capture geometry recorded.
TEST(NarrativeBatch, ShippedNarrativeSweepsRecordTheVerdict) {
  for (const std::string& n :
       std::vector<std::string>{"bcsla_sim1", "lilcs_sim1", "lilcs_sim2", "lilcs_sim3"}) {
    const hunt::SweepSpec s =
        hunt::load_sweep_file(source_dir() + "/sweeps/narrative_" + n + ".yaml");
    EXPECT_EQ(fs::path(s.world).filename(), n + ".yaml") << n;
    EXPECT_EQ(s.point_count(), 1u) << n;
    EXPECT_EQ(s.seeds.size(), 50u) << n;
    std::vector<std::string> rec;
    for (const auto& r : s.record) rec.push_back(r.text);
    EXPECT_EQ(rec, (std::vector<std::string>{
                       "narrative.happened", "narrative.capture_robot_min_distance",
                       "narrative.capture_robot_max_distance", "narrative.evader_wall_clearance",
                       "narrative.evader_obstacle_clearance"}))
        << n;
  }
}

// ddr is deterministic: every seed is one episode, and a batch says so at the end;
// merging its shards says it too (not silenced by --quiet either).
TEST(NarrativeBatch, MergePrintsTheCollapseWarningsOfABatch) {
  TempDir d;
  spit(d / "s.yaml", "name: n\nworld: " + world("ddr_decrease.yaml") +
                         "\nset: [dt=0.001, max_steps=200]\nseeds: [1, 2, 3, 4]\n");
  const std::string s = (d / "s.yaml").string();
  const std::string warning = "hunt batch: point 0: 4 seeds gave 1 distinct episode\n";
  const Proc full = run_hunt("batch " + s + " -q --reproducible --out " + (d / "full").string());
  ASSERT_EQ(full.status, 0) << full.out;
  EXPECT_NE(full.out.find(warning), std::string::npos) << full.out;
  for (int i = 0; i < 2; ++i) {
    const Proc p = run_hunt("batch " + s + " -q --reproducible --shard " + std::to_string(i) +
                            "/2 --out " + (d / ("s" + std::to_string(i))).string());
    ASSERT_EQ(p.status, 0) << p.out;
  }
  const Proc m = run_hunt("batch --merge " + (d / "s0").string() + " " + (d / "s1").string() +
                          " --quiet --out " + (d / "m").string());
  ASSERT_EQ(m.status, 0) << m.out;
  EXPECT_NE(m.out.find(warning), std::string::npos) << m.out;
  EXPECT_EQ(slurp(d / "m/results.csv"), slurp(d / "full/results.csv"));
}
