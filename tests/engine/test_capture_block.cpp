// summary.json's `capture` block (engine/capture_block.h): who makes the capture, for every
// episode of a hunting world whether or not it names a narrative — the shipped bcsla_sim1
// run gives the numbers docs/results-bcsla.md states, every fact is null without a capture,
// the goal-seeking DDR team has no block, the narrative block's capture facts are the same
// numbers, and the reduction over robots is checked on hand-built cases.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "engine/capture_block.h"
#include "apps/commands.h"
#include "engine/run_episode.h"
#include "hunt/episode.h"
#include "engine/summary.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

WorldSpec shipped(const std::string& file, const std::vector<std::string>& sets = {}) {
  return load_world_for_run(hunt_test::world(file), sets, "", std::nullopt);
}

const SummaryValue& fact(const SummaryBlock& b, const std::string& key) {
  static const SummaryValue missing{"<missing>", 0.0, false, true};
  const SummaryValue* v = b.find(key);
  if (!v) {
    ADD_FAILURE() << "no fact " << key << " in " << b.name;
    return missing;
  }
  return *v;
}

const SummaryValue& fact(const std::optional<SummaryBlock>& b, const std::string& key) {
  static const SummaryValue missing{"<missing>", 0.0, false, true};
  if (!b) {
    ADD_FAILURE() << "no block";
    return missing;
  }
  return fact(*b, key);
}

const std::vector<std::string> kKeys = {"robot_min_distance",        "robot_max_distance",
                                        "robot_mean_distance",       "evader_wall_clearance",
                                        "evader_obstacle_clearance", "evader_blocked_by_walls"};

}  // namespace

// docs/results-bcsla.md, Simulation 1 at seed 7: captured at step 2049 in the north-east
// corner, robot 4 failed since 420, robots 3, 1, 2 at 0.52, 0.85, 1.10 from the evader,
// whose centre is 0.46 from the east wall. `hunt probe worlds/bcsla_sim1.yaml --step 2049`
// shows the evader's sectors: wall:1 wall:2 wall:2 wall:2 robot:3 robot:3 robot:1 wall:1
// wall:1 — six walls.
TEST(CaptureBlock, BcslaSim1SeedSevenIsRobotsThreeOneTwoInTheCorner) {
  const WorldSpec spec = shipped("bcsla_sim1.yaml");
  ASSERT_EQ(spec.seed, 7u);
  hunt::Episode e(spec);
  e.run();
  const SimState& s = e.state();
  ASSERT_EQ(s.outcome, Outcome::Captured);
  ASSERT_EQ(s.capture_step, 2049);
  // The run itself: who is where at the capture.
  std::map<int, double> dist;
  for (size_t i = 0; i < spec.robots.size(); ++i)
    dist[s.agents[i].id] = (s.agents[i].pose.p - s.evader().pose.p).norm();
  EXPECT_NEAR(dist[3], 0.52, 0.01);
  EXPECT_NEAR(dist[1], 0.85, 0.01);
  EXPECT_NEAR(dist[2], 1.10, 0.01);
  EXPECT_TRUE(s.agents[3].failed);
  EXPECT_NEAR(spec.bounds->xmax - s.evader().pose.p.x(), 0.46, 0.01);

  const EpisodeResult r = e.result();
  ASSERT_TRUE(r.capture);
  EXPECT_EQ(r.capture->name, "capture");
  std::vector<std::string> keys;
  for (const auto& v : r.capture->values) keys.push_back(v.key);
  EXPECT_EQ(keys, kKeys);
  EXPECT_DOUBLE_EQ(fact(r.capture, "robot_min_distance").value, dist[3]);
  EXPECT_DOUBLE_EQ(fact(r.capture, "robot_max_distance").value,
                   dist[2]);  // robot 4 (failed) left out
  EXPECT_NEAR(fact(r.capture, "robot_mean_distance").value, (dist[1] + dist[2] + dist[3]) / 3.0,
              1e-12);
  EXPECT_NEAR(fact(r.capture, "evader_wall_clearance").value, 0.46 - spec.evader.radius, 0.01);
  EXPECT_FALSE(fact(r.capture, "evader_obstacle_clearance").null);
  EXPECT_GT(fact(r.capture, "evader_obstacle_clearance").value,
            5.0);  // the obstacles are near the centre
  EXPECT_EQ(fact(r.capture, "evader_blocked_by_walls").value, 6.0);
  EXPECT_TRUE(fact(r.capture, "evader_blocked_by_walls").integer);
  for (const auto& v : r.capture->values) EXPECT_FALSE(v.null) << v.key;

  // The narrative block's capture facts are the same numbers.
  ASSERT_TRUE(r.narrative);
  EXPECT_EQ(fact(r.narrative, "capture_robot_min_distance").value,
            fact(r.capture, "robot_min_distance").value);
  EXPECT_EQ(fact(r.narrative, "capture_robot_max_distance").value,
            fact(r.capture, "robot_max_distance").value);
  EXPECT_EQ(fact(r.narrative, "evader_wall_clearance").value,
            fact(r.capture, "evader_wall_clearance").value);
  EXPECT_EQ(fact(r.narrative, "evader_obstacle_clearance").value,
            fact(r.capture, "evader_obstacle_clearance").value);
}

// The block does not need a narrative: the same world without its `narrative:` key has the
// same block (and no narrative one), through run_episode as `hunt run` and batch call it.
TEST(CaptureBlock, WrittenWhetherOrNotTheWorldNamesANarrative) {
  const WorldSpec with = shipped("bcsla_sim1.yaml");
  WorldSpec without = with;
  without.narrative.clear();
  const EpisodeResult a = run_episode(with, nullptr), b = run_episode(without, nullptr);
  ASSERT_TRUE(a.capture);
  ASSERT_TRUE(b.capture);
  EXPECT_TRUE(a.narrative);
  EXPECT_FALSE(b.narrative);
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  ASSERT_EQ(a.capture->values.size(), b.capture->values.size());
  for (size_t i = 0; i < a.capture->values.size(); ++i) {
    EXPECT_EQ(a.capture->values[i].key, b.capture->values[i].key);
    EXPECT_EQ(a.capture->values[i].value, b.capture->values[i].value) << a.capture->values[i].key;
    EXPECT_EQ(a.capture->values[i].null, b.capture->values[i].null) << a.capture->values[i].key;
  }
}

// summary.json's `capture` object: after the team block, an integer sector count, and
// nothing of it null for a capture in a walled world with obstacles.
TEST(CaptureBlock, SummaryJsonHasTheCaptureObject) {
  WorldSpec spec = shipped("bcsla_sim1.yaml");
  spec.narrative.clear();
  const EpisodeResult r = run_episode(spec, nullptr);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(summary_json(spec, r, false));
  ASSERT_TRUE(j.contains("capture")) << j.dump(2);
  const auto& c = j.at("capture");
  std::vector<std::string> keys;
  for (const auto& [k, v] : c.items()) keys.push_back(k);
  EXPECT_EQ(keys, kKeys);
  EXPECT_NEAR(c.at("robot_min_distance").get<double>(), 0.52, 0.01);
  EXPECT_NEAR(c.at("robot_max_distance").get<double>(), 1.10, 0.01);
  EXPECT_TRUE(c.at("evader_blocked_by_walls").is_number_integer());
  EXPECT_EQ(c.at("evader_blocked_by_walls").get<int>(), 6);
  EXPECT_FALSE(j.contains("narrative"));
  // Written after the team strategy's own block.
  std::vector<std::string> top;
  for (const auto& [k, v] : j.items()) top.push_back(k);
  const auto at = [&](const std::string& k) {
    return std::find(top.begin(), top.end(), k) - top.begin();
  };
  EXPECT_LT(at("bcsla"), at("capture"));
  EXPECT_LT(at("capture"), at("team_params"));
}

// Not captured (the step limit comes first): the block is there, every fact null.
TEST(CaptureBlock, EveryFactIsNullWithoutACapture) {
  const WorldSpec spec = shipped("bcsla_sim1.yaml", {"max_steps=100"});
  const EpisodeResult r = run_episode(spec, nullptr);
  ASSERT_EQ(r.outcome, Outcome::Timeout);
  ASSERT_TRUE(r.capture);
  ASSERT_EQ(r.capture->values.size(), kKeys.size());
  for (const auto& v : r.capture->values) EXPECT_TRUE(v.null) << v.key;
  const nlohmann::json j = nlohmann::json::parse(summary_json(spec, r, false));
  ASSERT_TRUE(j.contains("capture"));
  for (const auto& k : kKeys) EXPECT_TRUE(j.at("capture").at(k).is_null()) << k;
}

// A world without obstacles (lilcs_sim3): captured, its obstacle clearance null, the rest not.
TEST(CaptureBlock, ObstacleClearanceIsNullWithoutObstacles) {
  const WorldSpec spec = shipped("lilcs_sim3.yaml");
  ASSERT_TRUE(spec.obstacles.empty());
  const EpisodeResult r = run_episode(spec, nullptr);
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_TRUE(fact(r.capture, "evader_obstacle_clearance").null);
  EXPECT_FALSE(fact(r.capture, "evader_wall_clearance").null);
  EXPECT_FALSE(fact(r.capture, "robot_min_distance").null);
  EXPECT_FALSE(fact(r.capture, "evader_blocked_by_walls").null);
}

// the DDR paper's goal-seeking team: capture does not apply, so no block and no summary object.
TEST(CaptureBlock, AbsentForTheGoalSeekingDdrTeam) {
  const WorldSpec spec = shipped("ddr_decrease.yaml");
  EXPECT_FALSE(world_hunts(spec));
  EXPECT_TRUE(world_hunts(shipped("bcsla_sim1.yaml")));
  const EpisodeResult r = run_episode(spec, nullptr);
  EXPECT_EQ(r.outcome, Outcome::GoalReached);
  EXPECT_FALSE(r.capture);
  const nlohmann::json j = nlohmann::json::parse(summary_json(spec, r, false));
  EXPECT_FALSE(j.contains("capture")) << j.dump(2);
  EXPECT_TRUE(j.contains("ddr"));
}

// ---- the reduction, by hand -------------------------------------------------------------

TEST(CaptureFacts, FailedRobotsAreLeftOutOfTheDistances) {
  CaptureGeometry g;
  g.step = 5;
  g.robot_distance = {1.0, 0.25, 2.0, 4.0};
  g.wall_clearance = 0.3;
  const CaptureFacts f =
      capture_facts(g, {false, true, false}, nullptr);  // robot index 3: not failed
  ASSERT_TRUE(f.robot_min_distance && f.robot_max_distance && f.robot_mean_distance);
  EXPECT_DOUBLE_EQ(*f.robot_min_distance, 1.0);  // 0.25 is the failed one's
  EXPECT_DOUBLE_EQ(*f.robot_max_distance, 4.0);
  EXPECT_DOUBLE_EQ(*f.robot_mean_distance, 7.0 / 3.0);
  EXPECT_EQ(f.evader_wall_clearance, 0.3);
  EXPECT_FALSE(f.evader_obstacle_clearance);
  EXPECT_FALSE(f.evader_blocked_by_walls);  // no scan given

  const CaptureFacts none = capture_facts(g, {true, true, true, true}, nullptr);
  EXPECT_FALSE(none.robot_min_distance);
  EXPECT_FALSE(none.robot_max_distance);
  EXPECT_FALSE(none.robot_mean_distance);
  EXPECT_EQ(none.evader_wall_clearance, 0.3);
}

TEST(CaptureFacts, BlockedSectorsCountWallsAndObstaclesOnly) {
  SectorScan scan = empty_scan(3.0);
  const auto set = [&](int t, HitKind k) {
    scan.sectors[static_cast<size_t>(t)].hit = true;
    scan.sectors[static_cast<size_t>(t)].what = k;
    scan.sectors[static_cast<size_t>(t)].distance = 1.0;
  };
  set(0, HitKind::Wall);
  set(1, HitKind::Obstacle);
  set(2, HitKind::Robot);
  set(3, HitKind::Wall);
  set(4, HitKind::Evader);
  EXPECT_EQ(sectors_blocked_by_walls(scan), 3);
  CaptureGeometry g;
  g.robot_distance = {1.0};
  const CaptureFacts f = capture_facts(g, {}, &scan);
  EXPECT_EQ(f.evader_blocked_by_walls, 3);
  const SummaryBlock b = capture_block(f);
  EXPECT_EQ(fact(b, "evader_blocked_by_walls").value, 3.0);
  EXPECT_FALSE(fact(b, "evader_wall_clearance").integer);
  EXPECT_TRUE(fact(b, "evader_wall_clearance").null);  // none in g
}

// The keys a sweep's record: is checked against.
TEST(CaptureFacts, EmptyFactsListEveryKeyAsNull) {
  const SummaryBlock b = capture_block(CaptureFacts{});
  EXPECT_EQ(b.name, "capture");
  ASSERT_EQ(b.values.size(), kKeys.size());
  for (size_t i = 0; i < kKeys.size(); ++i) {
    EXPECT_EQ(b.values[i].key, kKeys[i]);
    EXPECT_TRUE(b.values[i].null) << kKeys[i];
  }
}
