// hunt batch and the `capture` block (engine/capture_block.h): `record:` takes capture.*
// facts for a hunting world whether or not it names a narrative, the columns hold each
// episode's summary.json facts (empty without a capture), a goal-seeking DDR world or an
// unknown key is a located error, and the shipped Fig. 7 sweeps record them.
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

const std::vector<std::string> kRecorded = {
    "capture.robot_min_distance",        "capture.robot_max_distance",
    "capture.robot_mean_distance",       "capture.evader_wall_clearance",
    "capture.evader_obstacle_clearance", "capture.evader_blocked_by_walls"};

}  // namespace

// greedy_arena names no narrative; seed 7 captures at step 386 within 4000 steps and not
// within 50, so one point has the facts and the other empty columns.
TEST(CaptureBatch, RecordedCaptureFactsAreColumnsOfAWorldWithoutNarrative) {
  TempDir d;
  std::string record;
  for (const auto& k : kRecorded) record += (record.empty() ? "" : ", ") + k;
  spit(d / "s.yaml", "name: c\nworld: " + world("greedy_arena.yaml") +
                         "\ngrid:\n  max_steps: [50, 4000]\nseeds: [7]\nrecord: [" + record +
                         "]\n");
  const Proc p = run_hunt("batch " + (d / "s.yaml").string() +
                          " -q --reproducible --traces -j 1 --out " + (d / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const auto rows = rows_of(slurp(d / "o/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const auto& head = rows[0];
  ASSERT_GE(head.size(), kRecorded.size());
  EXPECT_EQ(std::vector<std::string>(head.end() - static_cast<long>(kRecorded.size()), head.end()),
            kRecorded);
  const size_t outcome = column(head, "outcome"), point = column(head, "point");
  int captured = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    ASSERT_EQ(r.size(), head.size());
    const nlohmann::json s =
        nlohmann::json::parse(slurp(d / "o/traces" / ("p" + r[point] + "_s7") / "summary.json"));
    ASSERT_TRUE(s.contains("capture")) << s.dump(2);
    EXPECT_FALSE(s.contains("narrative"));
    if (r[outcome] == "captured") ++captured;
    for (const auto& k : kRecorded) {
      const std::string& cell = r[column(head, k)];
      const nlohmann::json& v = s.at("capture").at(k.substr(std::string("capture.").size()));
      // Empty without a capture; otherwise the episode's summary.json value.
      EXPECT_EQ(cell.empty(), r[outcome] != "captured") << k << " = '" << cell << "'";
      EXPECT_EQ(cell.empty(), v.is_null()) << k;
      if (!cell.empty()) {
        EXPECT_DOUBLE_EQ(std::stod(cell), v.get<double>()) << k;
      }
    }
    if (r[outcome] == "captured") {  // an integer fact, written as one
      EXPECT_EQ(r[column(head, "capture.evader_blocked_by_walls")].find('.'), std::string::npos);
    }
  }
  EXPECT_EQ(captured, 1);
}

TEST(CaptureBatch, CaptureFactsOfADdrWorldOrAnUnknownKeyAreALocatedError) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name: c\nworld: " + world("ddr_decrease.yaml") +
           "\nseeds: [1]\nrecord: [capture.robot_max_distance]\n",
       "s.yaml:4:10: record[0]: 'capture.robot_max_distance' is a capture fact, and the team "
       "strategy 'ddr-bounded' "
       "(grid point 0) does not hunt: capture does not apply to it"},
      // Beside a narrative fact the DDR world does have.
      {"name: c\nworld: " + world("ddr_decrease.yaml") +
           "\nseeds: [1]\nrecord: [narrative.happened, capture.evader_wall_clearance]\n",
       "s.yaml:4:30: record[1]: 'capture.evader_wall_clearance' is a capture fact, and the team "
       "strategy 'ddr-bounded' "
       "(grid point 0) does not hunt"},
      // A hunting world, a misspelt key: a near name is suggested.
      {"name: c\nworld: " + world("greedy_arena.yaml") +
           "\nseeds: [1]\nrecord: [capture.robot_max_distnce]\n",
       "s.yaml:4:10: record[0]: 'capture.robot_max_distnce' is not in the capture block; did you "
       "mean "
       "'capture.robot_max_distance'?"},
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

// The four Fig. 7 sweeps (exact and 5-ray sensor) record who makes the capture, and pass
// the record check (what --dry-run runs) for all four approaches.
TEST(CaptureBatch, ShippedFig7SweepsRecordTheCaptureGeometry) {
  for (const std::string& n :
       std::vector<std::string>{"bcsla_fig7_env1", "bcsla_fig7_env2", "bcsla_fig7_env1_rays5",
                                "bcsla_fig7_env2_rays5"}) {
    const std::string path = source_dir() + "/sweeps/" + n + ".yaml";
    const hunt::SweepSpec s = hunt::load_sweep_file(path);
    std::vector<std::string> rec;
    for (const auto& r : s.record) rec.push_back(r.text);
    EXPECT_EQ(rec, (std::vector<std::string>{
                       "capture.robot_min_distance", "capture.robot_max_distance",
                       "capture.evader_wall_clearance", "capture.evader_obstacle_clearance"}))
        << n;
    EXPECT_NO_THROW(hunt::validate_sweep_file(path)) << n;
  }
}
