// End to end through the real loop: each shipped LILCS world tells the paper's story at its
// own seed (the per-robot state sequences and the ticks its description and
// docs/results-lilcs.md state), captures, and captures in at least 80% of 20 other seeds.
// If a deliberate change moves these ticks, update the world descriptions and the doc too.
#include <gtest/gtest.h>

#include <string>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "lilcs_test_support.h"
#include "test_helpers.h"

using namespace hunt;
using lilcs_test::describe;
using lilcs_test::Rig;
using lilcs_test::Sequences;
using lilcs_test::Span;

namespace {

WorldSpec shipped(const std::string& file, std::optional<uint64_t> seed = std::nullopt) {
  return load_world_for_run(hunt_test::world(file), {}, "", seed);
}

struct RunRecord {
  Sequences seq;
  Outcome outcome = Outcome::Running;
  int steps = 0;
  SimState final_state;
};

RunRecord run(const WorldSpec& spec) {
  Rig r(spec);
  r.sim->run(nullptr);
  return {lilcs_test::sequences(r.team.log), r.sim->state().outcome, r.sim->state().tick,
          r.sim->state()};
}

// The state names of one robot's spans, e.g. "pursue predict pursue".
std::string names(const std::vector<Span>& spans) {
  std::string s;
  for (const Span& p : spans) s += (s.empty() ? "" : " ") + p.state;
  return s;
}

const Span& span(const std::vector<Span>& spans, size_t k) { return spans.at(k); }

double distance(const SimState& s, int robot_index) {
  return (s.agents[robot_index].pose.p - s.evader().pose.p).norm();
}

void expect_robust(const std::string& file) {
  const WorldSpec base = shipped(file);
  int captured = 0;
  std::string misses;
  for (uint64_t k = 1; k <= 20; ++k) {
    const EpisodeResult r = run_episode(shipped(file, base.seed + k), nullptr);
    if (r.outcome == Outcome::Captured)
      ++captured;
    else
      misses += " " + std::to_string(base.seed + k);
  }
  EXPECT_GE(captured, 16) << file << ": missed seeds" << misses;
}

}  // namespace

TEST(EndToEnd, Sim1RobotThreeLosesTheEvaderAndFindsItByPrediction) {
  const RunRecord r = run(shipped("lilcs_sim1.yaml"));
  SCOPED_TRACE(describe(r.seq));
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_EQ(r.steps, 86);
  // Initially only robot 4 does not see the evader.
  EXPECT_EQ(names(r.seq.at(1)), "pursue");
  EXPECT_EQ(names(r.seq.at(2)), "pursue");
  EXPECT_EQ(names(r.seq.at(3)), "pursue predict pursue");
  EXPECT_EQ(names(r.seq.at(4)), "search pursue");
  // ts1 = 8: robot 3 loses the evader behind the pillar and predicts; it finds it again at
  // tick 18 (within step_predict), and robot 4 pursues since tick 11: all four pursue then.
  EXPECT_EQ(span(r.seq.at(3), 1).from, 8);
  EXPECT_EQ(span(r.seq.at(3), 2).from, 18);
  EXPECT_EQ(span(r.seq.at(4), 1).from, 11);
  EXPECT_LT(span(r.seq.at(4), 1).from, span(r.seq.at(3), 2).from);
}

TEST(EndToEnd, Sim2RobotOneChasesAloneAfterRobotTwoFails) {
  const RunRecord r = run(shipped("lilcs_sim2.yaml"));
  SCOPED_TRACE(describe(r.seq));
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_EQ(r.steps, 555);
  // Robot 1 loses T once (predicts 65–74 and finds it again) and chases it alone for most
  // of the run; with the 5-ray sensor it caught T with robot 3 at 299.
  EXPECT_EQ(names(r.seq.at(1)), "pursue predict pursue catch");
  EXPECT_EQ(span(r.seq.at(1), 1).from, 65);
  EXPECT_EQ(span(r.seq.at(1), 2).from, 75);
  EXPECT_EQ(names(r.seq.at(2)), "pursue");
  EXPECT_EQ(span(r.seq.at(2), 0).to, 37);  // dysfunctional from tick 38: no more decisions
  EXPECT_TRUE(r.final_state.agents[1].failed);
  EXPECT_EQ(names(r.seq.at(3)), "search pursue catch");
  EXPECT_EQ(span(r.seq.at(3), 1).from, 523);  // robot 1 alone from 38 to 522
  // The two working robots capture it, far from the failed one.
  EXPECT_LT(distance(r.final_state, 0), 1.0);
  EXPECT_LT(distance(r.final_state, 2), 1.0);
  EXPECT_GT(distance(r.final_state, 1), 5.0);
}

// The shipped seed with the exact sensor tells a different story after the teleport than
// the paper (and than the 5-ray sensor, where robot 3 re-sighted T first at 75 and all
// three caught it at 126): robots 2 and 3 predict in vain and search; robot 1, searching
// since the start, finds T at 87 and holds it alone; robot 2 comes back at 508 and the two
// capture it at 522. Robot 3 never sees T again.
TEST(EndToEnd, Sim3TeleportedEvaderIsLostPredictedInVainAndFoundAgain) {
  const RunRecord r = run(shipped("lilcs_sim3.yaml"));
  SCOPED_TRACE(describe(r.seq));
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_EQ(r.steps, 522);
  // Only robot 3 sees the evader at first; robot 2 finds it at tick 11.
  EXPECT_EQ(names(r.seq.at(3)), "pursue predict search");
  EXPECT_EQ(names(r.seq.at(2)), "search pursue predict search pursue catch");
  EXPECT_EQ(names(r.seq.at(1)), "search pursue catch");
  EXPECT_EQ(span(r.seq.at(2), 1).from, 11);
  // Teleport at tick 51: both predict for step_predict = 20 ticks, then search again.
  for (int id : {2, 3}) {
    const auto& s = r.seq.at(id);
    const size_t p = id == 2 ? 2 : 1;
    EXPECT_EQ(span(s, p).from, 51) << id;
    EXPECT_EQ(span(s, p).to, 70) << id;
    EXPECT_EQ(span(s, p + 1).state, "search") << id;
  }
  EXPECT_EQ(span(r.seq.at(1), 1).from, 87);   // robot 1 finds it
  EXPECT_EQ(span(r.seq.at(2), 4).from, 508);  // robot 2 again
  // Robots 1 and 2 make the capture.
  for (int i : {0, 1}) EXPECT_LT(distance(r.final_state, i), 1.3) << i;
}

TEST(EndToEnd, Sim1CapturesInMostOtherSeeds) { expect_robust("lilcs_sim1.yaml"); }
TEST(EndToEnd, Sim2CapturesInMostOtherSeeds) { expect_robust("lilcs_sim2.yaml"); }
TEST(EndToEnd, Sim3CapturesInMostOtherSeeds) { expect_robust("lilcs_sim3.yaml"); }
