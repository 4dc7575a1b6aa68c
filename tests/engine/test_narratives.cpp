// Narrative predicates (engine/narratives.h) over run logs (engine/run_log.h): the shipped
// worlds and seeds give the verdicts the results docs state, hand-built logs make every
// condition of every narrative fail on its own, and the capture geometry is checked on a
// case with a known answer.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/chain_recorder.h"
#include "apps/commands.h"
#include "engine/narrated_episode.h"
#include "engine/narratives.h"
#include "engine/run_log.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

WorldSpec shipped(const std::string& file) {
  return load_world_for_run(hunt_test::world(file), {}, "", std::nullopt);
}

// A hand-built log: per robot id its spans as "state:from-to ..." ("start:0" for one step).
RunLog make_log(const std::vector<std::pair<int, std::string>>& robots, Outcome outcome,
                std::optional<int> capture = std::nullopt) {
  RunLog log;
  for (const auto& [id, text] : robots) {
    RobotRun r;
    r.id = id;
    std::istringstream in(text);
    for (std::string tok; in >> tok;) {
      const size_t colon = tok.find(':'), dash = tok.find('-', colon);
      LogSpan sp;
      sp.state = tok.substr(0, colon);
      sp.from = std::stoi(tok.substr(colon + 1, dash - colon - 1));
      sp.to = dash == std::string::npos ? sp.from : std::stoi(tok.substr(dash + 1));
      if (sp.state == "failed" && !r.failed_at) r.failed_at = sp.from;
      r.spans.push_back(sp);
    }
    log.last_step = std::max(log.last_step, r.spans.back().to);
    log.robots.push_back(r);
  }
  log.outcome = outcome;
  log.capture_step = capture;
  return log;
}

NarrativeResult judge(const std::string& name, const RunLog& log, const WorldSpec& spec = {},
                      const SummaryBlock* block = nullptr) {
  return judge_narrative(name, log, spec, block);
}

// Fails with the why text when `r` did not fail with a why containing `part`.
::testing::AssertionResult failed_with(const NarrativeResult& r, const std::string& part) {
  if (r.happened) return ::testing::AssertionFailure() << "happened: " << r.why;
  if (r.why.find(part) == std::string::npos)
    return ::testing::AssertionFailure() << "why '" << r.why << "' lacks '" << part << "'";
  return ::testing::AssertionSuccess();
}

const SummaryValue& fact(const SummaryBlock& b, const std::string& key) {
  const SummaryValue* v = b.find(key);
  if (!v) throw std::runtime_error("no fact " + key);
  return *v;
}

}  // namespace

// ---- the registry ----------------------------------------------------------------------

TEST(Narratives, RegistryNamesEveryNarratedSimulation) {
  EXPECT_EQ(narrative_names(), (std::vector<std::string>{"bcsla-sim1", "lilcs-sim1", "lilcs-sim2",
                                                         "lilcs-sim3", "ddr-sim1", "ddr-sim2"}));
  EXPECT_EQ(find_narrative("nope"), nullptr);
  EXPECT_THROW(judge("nope", RunLog{}), std::invalid_argument);
  EXPECT_THROW(run_narrated_episode(shipped("lilcs_sim1.yaml"), "nope", nullptr),
               std::invalid_argument);
}

TEST(Narratives, FitsNamesWhatAWorldLacks) {
  EXPECT_EQ(find_narrative("bcsla-sim1")->fits(shipped("bcsla_sim1.yaml")), "");
  EXPECT_EQ(find_narrative("lilcs-sim3")->fits(shipped("lilcs_sim3.yaml")), "");
  EXPECT_NE(find_narrative("lilcs-sim3")->fits(shipped("lilcs_sim1.yaml")).find("teleport"),
            std::string::npos);
  EXPECT_EQ(find_narrative("lilcs-sim1")->fits(shipped("lilcs_sim2.yaml")),
            "the world has no robot 4");
  EXPECT_EQ(find_narrative("ddr-sim1")->fits(WorldSpec{}), "the world has no robot");
}

// ---- the shipped worlds and seeds (docs/results-*.md) -----------------------------------

// docs/results-bcsla.md, Simulation 1: robot 4 fails at 420 while the team still searches;
// captured at 2049 in the north-east corner, robots 3, 1, 2 at 0.52, 0.85, 1.10, the
// evader's centre 0.46 from the east wall.
TEST(NarrativesShipped, BcslaSim1FailsBecauseRobotFourFailsInTheSearch) {
  const WorldSpec spec = shipped("bcsla_sim1.yaml");
  const NarratedEpisode e = run_narrated_episode(spec, "bcsla-sim1", nullptr);
  EXPECT_TRUE(
      failed_with(e.narrative, "robot 4 fails at step 420 while robots 1, 2 and 3 in search"));
  EXPECT_EQ(e.log.robots[3].failed_at, 420);
  EXPECT_EQ(e.log.outcome, Outcome::Captured);
  EXPECT_EQ(e.log.capture_step, 2049);
  EXPECT_EQ(e.log.last_step, 2049);
  EXPECT_EQ(fact(e.block, "happened").value, 0.0);
  EXPECT_TRUE(fact(e.block, "happened").integer);
  EXPECT_NEAR(fact(e.block, "capture_robot_min_distance").value, 0.52, 0.01);
  EXPECT_NEAR(fact(e.block, "capture_robot_max_distance").value, 1.10,
              0.01);  // robot 4 (failed) left out
  EXPECT_NEAR(fact(e.block, "evader_wall_clearance").value, 0.46 - spec.evader.radius, 0.01);
  EXPECT_FALSE(fact(e.block, "evader_obstacle_clearance").null);
}

// docs/results-lilcs.md, Simulation 1: the paper's story with seed 1.
TEST(NarrativesShipped, LilcsSim1Happens) {
  const NarratedEpisode e = run_narrated_episode(shipped("lilcs_sim1.yaml"), "lilcs-sim1", nullptr);
  EXPECT_TRUE(e.narrative.happened) << e.narrative.why;
  EXPECT_NE(e.narrative.why.find(
                "robot 3 loses the evader at step 8 (predict) and pursues again at step 18"),
            std::string::npos)
      << e.narrative.why;
  EXPECT_NE(e.narrative.why.find("captured at step 86"), std::string::npos) << e.narrative.why;
  EXPECT_EQ(fact(e.block, "happened").value, 1.0);
}

// Simulation 2: robot 2 fails at 38, robot 1 chases alone, robot 3 joins at 523, capture 555.
TEST(NarrativesShipped, LilcsSim2Happens) {
  const NarratedEpisode e = run_narrated_episode(shipped("lilcs_sim2.yaml"), "lilcs-sim2", nullptr);
  EXPECT_TRUE(e.narrative.happened) << e.narrative.why;
  EXPECT_NE(e.narrative.why.find("robot 2 fails at step 38"), std::string::npos) << e.narrative.why;
  EXPECT_NE(e.narrative.why.find("robot 3 joins at step 523"), std::string::npos)
      << e.narrative.why;
}

// Simulation 3: robot 3 never sees the evader again after the teleport at 51.
TEST(NarrativesShipped, LilcsSim3FailsBecauseRobotThreeNeverRefindsTheEvader) {
  const NarratedEpisode e = run_narrated_episode(shipped("lilcs_sim3.yaml"), "lilcs-sim3", nullptr);
  EXPECT_TRUE(failed_with(e.narrative,
                          "robot 3 never finds the evader again after the teleport at step 51"));
  EXPECT_EQ(e.log.capture_step, 522);
  EXPECT_TRUE(fact(e.block, "evader_obstacle_clearance").null);  // no obstacles
  EXPECT_FALSE(fact(e.block, "evader_wall_clearance").null);
}

// docs/results-ddr.md: both simulations align once, then only move, and reach the goal.
TEST(NarrativesShipped, DdrSimulationsHappen) {
  const NarratedEpisode d1 =
      run_narrated_episode(shipped("ddr_decrease.yaml"), "ddr-sim1", nullptr);
  EXPECT_TRUE(d1.narrative.happened) << d1.narrative.why;
  EXPECT_NE(d1.narrative.why.find("(30 sub-motions)"), std::string::npos) << d1.narrative.why;
  const NarratedEpisode d2 =
      run_narrated_episode(shipped("ddr_increase.yaml"), "ddr-sim2", nullptr);
  EXPECT_TRUE(d2.narrative.happened) << d2.narrative.why;
  // Not captured: no geometry facts; no walls or obstacles either.
  for (const char* k : {"capture_robot_min_distance", "capture_robot_max_distance",
                        "evader_wall_clearance", "evader_obstacle_clearance"})
    EXPECT_TRUE(fact(d1.block, k).null) << k;
  // The directions are the simulations' own: Simulation 2 retreats.
  EXPECT_TRUE(
      failed_with(narrate(shipped("ddr_increase.yaml"), "ddr-sim1", d2.log, d2.result).narrative,
                  "robot 1 is in retreat at step 25792, not approach"));
}

// ---- hand-built logs: every condition fails on its own -----------------------------------

namespace {

const std::string kBcslaOther = "start:0 search:1-99 surround:100-199 catch:200-300";
RunLog bcsla(const std::string& r4 = "start:0 search:1-99 surround:100-149 failed:150-300",
             const std::string& others = kBcslaOther, Outcome o = Outcome::Captured,
             std::optional<int> capture = 300) {
  return make_log({{1, others}, {2, others}, {3, others}, {4, r4}}, o, capture);
}

}  // namespace

TEST(NarrativeBcslaSim1, PassesThePapersSequence) {
  const NarrativeResult r = judge("bcsla-sim1", bcsla());
  EXPECT_TRUE(r.happened) << r.why;
  EXPECT_EQ(r.why,
            "search from step 1 → surround at step 100 (first sighting) → robot 4 fails at step "
            "150 (robots 1, 2 "
            "and 3 in surround) → robots 1, 2 and 3 in surround at step 151 → catch at step 200 → "
            "captured at "
            "step 300");
}

TEST(NarrativeBcslaSim1, EachConditionFails) {
  // 1. Not searching at step 1.
  EXPECT_TRUE(failed_with(judge("bcsla-sim1", make_log({{1, kBcslaOther},
                                                        {2, "start:0 surround:1-300"},
                                                        {3, kBcslaOther},
                                                        {4, "start:0 search:1-149 failed:150-300"}},
                                                       Outcome::Captured, 300)),
                          "at step 1 robot 2 is in surround, not search"));
  // 2. Never seen; first sighting straight to catch (seize directly).
  EXPECT_TRUE(failed_with(
      judge("bcsla-sim1", bcsla("start:0 search:1-149 failed:150-300", "start:0 search:1-300",
                                Outcome::Timeout, std::nullopt)),
      "the evader is never seen"));
  EXPECT_TRUE(
      failed_with(judge("bcsla-sim1", bcsla("start:0 search:1-99 catch:100-149 failed:150-300",
                                            "start:0 search:1-99 catch:100-300")),
                  "at the first sighting (step 100) robot 1 is in catch, not surround"));
  // 3. Robot 4 never fails (captured first); fails while the team searches.
  EXPECT_TRUE(failed_with(judge("bcsla-sim1", bcsla(kBcslaOther)),
                          "captured at step 300, before robot 4 fails"));
  EXPECT_TRUE(failed_with(judge("bcsla-sim1", bcsla("start:0 search:1-49 failed:50-300")),
                          "robot 4 fails at step 50 while robots 1, 2 and 3 in search"));
  // Fails once the others have shrunk to catch (docs: seed 18): not during the besieging the
  // paper has them re-adjust, but with the capture under way.
  EXPECT_TRUE(failed_with(
      judge("bcsla-sim1",
            bcsla("start:0 search:1-99 surround:100-199 catch:200-249 failed:250-300")),
      "robot 4 fails at step 250 while robots 1, 2 and 3 in catch (already shrinking to the "
      "capture)"));
  // Predicting (the evader just out of sight) is still the pursuit.
  EXPECT_TRUE(judge("bcsla-sim1",
                    bcsla("start:0 search:1-99 surround:100-139 predict:140-149 failed:150-300",
                          "start:0 search:1-99 surround:100-139 predict:140-150 "
                          "surround:151-199 catch:200-300"))
                  .happened);
  // 4. After the failure the others lose the evader for good.
  EXPECT_TRUE(
      failed_with(judge("bcsla-sim1",
                        bcsla("start:0 search:1-99 surround:100-149 failed:150-300",
                              "start:0 search:1-99 surround:100-149 predict:150-169 search:170-300",
                              Outcome::Timeout, std::nullopt)),
                  "never surround or catch"));
  // 5. They never shrink to catch.
  EXPECT_TRUE(failed_with(
      judge("bcsla-sim1",
            bcsla("start:0 search:1-99 surround:100-149 failed:150-300",
                  "start:0 search:1-99 surround:100-300", Outcome::Timeout, std::nullopt)),
      "never all reach catch"));
  // 6. Not captured.
  EXPECT_TRUE(
      failed_with(judge("bcsla-sim1", bcsla("start:0 search:1-99 surround:100-149 failed:150-300",
                                            kBcslaOther, Outcome::Timeout, std::nullopt)),
                  "outcome timeout, not captured"));
}

namespace {

RunLog lilcs1(const std::string& r3 = "start:0 pursue:1-7 predict:8-17 pursue:18-86",
              const std::string& r4 = "start:0 search:1-10 pursue:11-86",
              const std::string& r1 = "start:0 pursue:1-86",
              const std::string& r2 = "start:0 pursue:1-86", Outcome o = Outcome::Captured,
              std::optional<int> capture = 86) {
  return make_log({{1, r1}, {2, r2}, {3, r3}, {4, r4}}, o, capture);
}

}  // namespace

TEST(NarrativeLilcsSim1, PassesThePapersSequence) {
  const NarrativeResult r = judge("lilcs-sim1", lilcs1());
  EXPECT_TRUE(r.happened) << r.why;
  EXPECT_NE(r.why.find("all four pursue or catch at step 18"), std::string::npos) << r.why;
}

TEST(NarrativeLilcsSim1, EachConditionFails) {
  const std::string r3 = "start:0 pursue:1-7 predict:8-17 pursue:18-86";
  EXPECT_TRUE(failed_with(judge("lilcs-sim1", lilcs1(r3, "start:0 pursue:1-86")),
                          "at step 1 robot 4 is in pursue, not search"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim1", lilcs1(r3, "start:0 search:1-10 pursue:11-86", "start:0 pursue:1-86",
                                 "start:0 search:1-5 pursue:6-86")),
      "at step 1 robot 2 is in search, not pursue"));
  EXPECT_TRUE(failed_with(judge("lilcs-sim1", lilcs1("start:0 pursue:1-86")),
                          "robot 3 never loses the evader"));
  EXPECT_TRUE(
      failed_with(judge("lilcs-sim1", lilcs1("start:0 pursue:1-7 predict:8-17 search:18-86")),
                  "robot 3 loses the evader at step 8 and never pursues it again"));
  // Robot 4 searches to the end (docs: seeds 5, 6, 7, 10).
  EXPECT_TRUE(failed_with(judge("lilcs-sim1", lilcs1(r3, "start:0 search:1-86")),
                          "robot 4 never pursues or catches from step 18 on"));
  // Each on the evader at some time, never all four together.
  EXPECT_TRUE(
      failed_with(judge("lilcs-sim1", lilcs1(r3, "start:0 search:1-45 pursue:46-86",
                                             "start:0 pursue:1-40 predict:41-50 search:51-86")),
                  "never pursue or catch together"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim1", lilcs1(r3, "start:0 search:1-10 pursue:11-86", "start:0 pursue:1-86",
                                 "start:0 pursue:1-86", Outcome::Timeout, std::nullopt)),
      "not captured"));
}

namespace {

RunLog lilcs2(
    const std::string& r1 = "start:0 pursue:1-64 predict:65-74 pursue:75-414 catch:415-555",
    const std::string& r3 = "start:0 search:1-522 pursue:523-545 catch:546-555",
    const std::string& r2 = "start:0 pursue:1-37 failed:38-555", Outcome o = Outcome::Captured,
    std::optional<int> capture = 555) {
  return make_log({{1, r1}, {2, r2}, {3, r3}}, o, capture);
}

}  // namespace

TEST(NarrativeLilcsSim2, PassesThePapersSequence) {
  const NarrativeResult r = judge("lilcs-sim2", lilcs2());
  EXPECT_TRUE(r.happened) << r.why;
  EXPECT_EQ(r.why,
            "robot 2 fails at step 38 → robot 1 chases alone from step 38 (robot 3 in search) → "
            "robot 3 joins at "
            "step 523 (pursue) → captured at step 555 (robots 1 and 3 in catch)");
}

TEST(NarrativeLilcsSim2, EachConditionFails) {
  const std::string r1 = "start:0 pursue:1-64 predict:65-74 pursue:75-414 catch:415-555";
  const std::string r3 = "start:0 search:1-522 pursue:523-545 catch:546-555";
  EXPECT_TRUE(failed_with(judge("lilcs-sim2", lilcs2(r1, r3, "start:0 pursue:1-555")),
                          "captured at step 555, before robot 2 fails"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim2", lilcs2(r1, r3, "start:0 pursue:1-555", Outcome::Timeout, std::nullopt)),
      "robot 2 never fails"));
  // Robot 1 has lost the evader when robot 2 fails and robot 3 takes over: no lone chase.
  EXPECT_TRUE(failed_with(judge("lilcs-sim2", lilcs2("start:0 pursue:1-30 search:31-555",
                                                     "start:0 search:1-35 pursue:36-555")),
                          "robot 1 never chases the evader without robot 3"));
  // Robot 1 captures alone (docs: seed 8).
  EXPECT_TRUE(
      failed_with(judge("lilcs-sim2", lilcs2(r1, "start:0 search:1-555")),
                  "robot 3 never finds the evader after robot 1's lone chase from step 38"));
  EXPECT_TRUE(failed_with(judge("lilcs-sim2", lilcs2(r1, r3, "start:0 pursue:1-37 failed:38-555",
                                                     Outcome::Timeout, std::nullopt)),
                          "not captured"));
  EXPECT_TRUE(failed_with(judge("lilcs-sim2", lilcs2("start:0 pursue:1-549 predict:550-555", r3)),
                          "at the capture (step 555) robot 1 is in predict, not pursue or catch"));
}

namespace {

WorldSpec teleport_world() {
  WorldSpec spec;
  Event e;
  e.kind = Event::Kind::TeleportEvader;
  e.at = 51;
  spec.events.push_back(e);
  return spec;
}

const std::string& lilcs3_r3() {
  static const std::string s = "start:0 pursue:1-50 predict:51-70 search:71-80 pursue:81-522";
  return s;
}
const std::string& lilcs3_r2() {
  static const std::string s =
      "start:0 search:1-10 pursue:11-50 predict:51-70 search:71-507 pursue:508-522";
  return s;
}

RunLog lilcs3(const std::string& r3 = lilcs3_r3(), const std::string& r2 = lilcs3_r2(),
              const std::string& r1 = "start:0 search:1-86 pursue:87-232 catch:233-522",
              Outcome o = Outcome::Captured, std::optional<int> capture = 522) {
  return make_log({{1, r1}, {2, r2}, {3, r3}}, o, capture);
}

}  // namespace

TEST(NarrativeLilcsSim3, PassesThePapersSequence) {
  const NarrativeResult r = judge("lilcs-sim3", lilcs3(), teleport_world());
  EXPECT_TRUE(r.happened) << r.why;
  EXPECT_EQ(r.why,
            "teleport at step 51: robots 2 and 3 in predict → found again by robots 1 at 87, 2 at "
            "508, 3 at 81 → "
            "captured at step 522 (robot 1 in catch, robots 2 and 3 in pursue)");
}

TEST(NarrativeLilcsSim3, EachConditionFails) {
  const WorldSpec spec = teleport_world();
  EXPECT_TRUE(failed_with(judge("lilcs-sim3", lilcs3(), WorldSpec{}), "no teleport_evader event"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", make_log({{1, "start:0 search:1-40"}}, Outcome::Timeout), spec),
      "does not record both sides of the teleport"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3",
            lilcs3("start:0 search:1-100 pursue:101-522", "start:0 search:1-507 pursue:508-522"),
            spec),
      "no robot has the evader at step 50, before the teleport"));
  EXPECT_TRUE(failed_with(judge("lilcs-sim3", lilcs3("start:0 pursue:1-522"), spec),
                          "robot 3 is still in pursue at step 51, after the teleport"));
  // The shipped seed: robot 3 searches to the end.
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", lilcs3("start:0 pursue:1-50 predict:51-70 search:71-522"), spec),
      "robot 3 never finds the evader again after the teleport at step 51"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3",
            lilcs3("start:0 pursue:1-50 predict:51-70 search:71-522",
                   "start:0 search:1-10 pursue:11-50 predict:51-70 search:71-507 pursue:508-522",
                   "start:0 search:1-522"),
            spec),
      "robot 1 never finds the evader after the teleport"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3",
            lilcs3(lilcs3_r3(), lilcs3_r2(), "start:0 search:1-86 pursue:87-232 catch:233-522",
                   Outcome::Timeout, std::nullopt),
            spec),
      "not captured"));
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3",
            lilcs3("start:0 pursue:1-50 predict:51-70 search:71-80 pursue:81-510 predict:511-522"),
            spec),
      "at the capture (step 522) robot 3 is in predict"));
}

// The paper's order (lilcs §IV, Simulation 3): robot 3 re-sights T first, then robots 1 and
// 2 find it in turn. The orders the docs' seeds 33 and 39 showed — another robot first, or
// at the same step — and a robot 3 that never had the evader are not that story.
TEST(NarrativeLilcsSim3, RobotThreeMustReFindTheEvaderFirst) {
  const WorldSpec spec = teleport_world();
  // Robot 1 finds it at 87, robot 3 only at 101.
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", lilcs3("start:0 pursue:1-50 predict:51-70 search:71-100 pursue:101-522"),
            spec),
      "robot 1 finds the evader at step 87, before robot 3 (step 101): robot 3 does not "
      "re-find it first"));
  // Robot 2 re-finds it before robot 3 (by prediction, straight back to pursue).
  EXPECT_TRUE(failed_with(judge("lilcs-sim3",
                                lilcs3(lilcs3_r3(),
                                       "start:0 search:1-10 pursue:11-50 predict:51-60 "
                                       "pursue:61-522"),
                                spec),
                          "robot 2 finds the evader at step 61, before robot 3 (step 81)"));
  // A tie is not "first".
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", lilcs3(lilcs3_r3(), lilcs3_r2(), "start:0 search:1-80 pursue:81-522"),
            spec),
      "robot 1 finds the evader at step 81, with robot 3 (step 81)"));
  // Robot 3 never had the evader: it finds it, but does not re-find it.
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", lilcs3("start:0 search:1-80 pursue:81-522"), spec),
      "robot 3 is in search at step 50, before the teleport: it has no evader to re-find"));
  // A run without robot 3 cannot tell it, and a world without one does not fit.
  EXPECT_TRUE(failed_with(
      judge("lilcs-sim3", make_log({{1, lilcs3_r2()}, {2, lilcs3_r2()}}, Outcome::Captured, 522),
            spec),
      "the run has no robot 3"));
  WorldSpec two = teleport_world();
  two.robots.resize(2);
  two.robots[0].id = 1;
  two.robots[1].id = 2;
  EXPECT_EQ(find_narrative("lilcs-sim3")->fits(two), "the world has no robot 3");
}

namespace {

SummaryBlock ddr_block(double submotions = 30, double align_time = 2.5791, double total = 2.5791) {
  SummaryBlock b;
  b.name = "ddr";
  b.values.push_back({"submotions", submotions, true, false});
  b.values.push_back({"align_time", align_time, false, false});
  b.values.push_back({"align_time_total", total, false, false});
  return b;
}

WorldSpec ddr_world() {
  WorldSpec spec;
  spec.dt = 1e-4;
  return spec;
}

RunLog ddr_log(const std::string& spans = "start:0 align:1-25791 approach:25792-40774",
               Outcome o = Outcome::GoalReached) {
  return make_log({{1, spans}}, o);
}

}  // namespace

TEST(NarrativeDdr, PassesThePapersSequence) {
  const SummaryBlock b = ddr_block();
  const NarrativeResult r = judge("ddr-sim1", ddr_log(), ddr_world(), &b);
  EXPECT_TRUE(r.happened) << r.why;
  EXPECT_EQ(r.why,
            "robot 1 aligns at steps 1-25791 → approach at steps 25792-40774 (30 sub-motions) → "
            "goal_reached at step "
            "40774");
  EXPECT_TRUE(
      judge("ddr-sim2", ddr_log("start:0 align:1-25791 retreat:25792-45775"), ddr_world(), &b)
          .happened);
}

TEST(NarrativeDdr, EachConditionFails) {
  const WorldSpec w = ddr_world();
  const SummaryBlock b = ddr_block();
  EXPECT_TRUE(
      failed_with(judge("ddr-sim1", make_log({{1, "start:0"}}, Outcome::GoalReached), w, &b),
                  "robot 1 never decides"));
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log("start:0 approach:1-40774"), w, &b),
                          "robot 1 starts in approach at step 1, not align"));
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log("start:0 align:1-40774"), w, &b),
                          "never starts a sub-motion after the alignment"));
  EXPECT_TRUE(failed_with(
      judge("ddr-sim1", ddr_log("start:0 align:1-100 approach:101-200 align:201 approach:202-300"),
            w, &b),
      "robot 1 aligns again at step 201"));
  EXPECT_TRUE(failed_with(
      judge("ddr-sim1", ddr_log("start:0 align:1-100 approach:101-200 hold:201-300"), w, &b),
      "robot 1 is in hold at step 201, not approach"));
  EXPECT_TRUE(failed_with(judge("ddr-sim2", ddr_log(), w, &b),
                          "robot 1 is in approach at step 25792, not retreat"));
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log(), w, nullptr), "no ddr summary block"));
  const SummaryBlock none = ddr_block(0);
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log(), w, &none), "counts no sub-motion"));
  SummaryBlock untimed = ddr_block();
  untimed.values[1].null = true;
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log(), w, &untimed), "no alignment time"));
  const SummaryBlock twice = ddr_block(30, 2.5791, 2.5793);
  EXPECT_TRUE(failed_with(judge("ddr-sim1", ddr_log(), w, &twice), "step (i) ran again"));
  EXPECT_TRUE(failed_with(
      judge("ddr-sim1", ddr_log("start:0 align:1-25791 approach:25792-40774", Outcome::Escaped), w,
            &b),
      "outcome escaped, not goal_reached"));
}

// ---- the recorders and the geometry ----------------------------------------------------

namespace {

class Count final : public Recorder {
 public:
  Count(std::vector<std::string>& calls, std::string name)
      : calls_(calls), name_(std::move(name)) {}
  void record(const WorldSpec&, const SimState& s, const TickRecord&) override {
    calls_.push_back(name_ + std::to_string(s.tick));
  }

 private:
  std::vector<std::string>& calls_;
  std::string name_;
};

// An arena with walls at ±10, a circle, a box given by centre and size only, and a
// clockwise square; the evader (r = 0.2) at (9.5, 0).
WorldSpec geometry_world() {
  WorldSpec spec;
  spec.bounds = Bounds{-10, -10, 10, 10};
  spec.evader.radius = 0.2;
  Obstacle c;
  c.kind = Obstacle::Kind::Circle;
  c.center = Vec2(5, 0);
  c.radius = 1.0;
  Obstacle box;
  box.kind = Obstacle::Kind::Box;
  box.center = Vec2(9.5, 3);
  box.size = Vec2(1, 2);  // y from 2 to 4: 2.0 above the evader's centre
  Obstacle sq;
  sq.kind = Obstacle::Kind::Polygon;
  sq.points = {{9, -1.5}, {10, -1.5}, {10, -2.5}, {9, -2.5}};  // clockwise; top edge 1.5 below
  spec.obstacles = {c, box, sq};
  AgentSpec r1, r2;
  r1.id = 1;
  r2.id = 2;
  spec.robots = {r1, r2};
  return spec;
}

}  // namespace

TEST(ChainRecorder, ForwardsEachRecordToBothInOrder) {
  std::vector<std::string> calls;
  Count a(calls, "a"), b(calls, "b");
  ChainRecorder chain(&a, &b);
  SimState s;
  s.tick = 3;
  chain.record(WorldSpec{}, s, TickRecord{});
  ChainRecorder only_second(nullptr, &b);
  only_second.record(WorldSpec{}, s, TickRecord{});
  EXPECT_EQ(calls, (std::vector<std::string>{"a3", "b3", "b3"}));
}

TEST(CaptureGeometry, KnownDistancesAndSurfaceGaps) {
  const WorldSpec spec = geometry_world();
  const CaptureGeometry g = capture_geometry(spec, 7, {Vec2(9.5, 1), Vec2(6.5, 0)}, Vec2(9.5, 0));
  EXPECT_EQ(g.step, 7);
  ASSERT_EQ(g.robot_distance.size(), 2u);
  EXPECT_DOUBLE_EQ(g.robot_distance[0], 1.0);
  EXPECT_DOUBLE_EQ(g.robot_distance[1], 3.0);
  EXPECT_DOUBLE_EQ(*g.wall_clearance, 0.5 - 0.2);  // the east wall
  EXPECT_DOUBLE_EQ(*g.obstacle_clearance,
                   1.5 - 0.2);  // the square, nearer than box (2) and circle (3.5)
  EXPECT_DOUBLE_EQ(obstacle_clearance(spec.obstacles[0], Vec2(9.5, 0), 0.2), 4.5 - 1.0 - 0.2);
  EXPECT_DOUBLE_EQ(obstacle_clearance(spec.obstacles[1], Vec2(9.5, 0), 0.2), 2.0 - 0.2);
  // A centre inside an obstacle counts its depth as negative distance.
  EXPECT_DOUBLE_EQ(obstacle_clearance(spec.obstacles[2], Vec2(9.5, -1.7), 0.2), -0.2 - 0.2);
  EXPECT_DOUBLE_EQ(obstacle_clearance(spec.obstacles[0], Vec2(5.5, 0), 0.2), -0.5 - 0.2);
  WorldSpec open = spec;
  open.bounds.reset();
  open.obstacles.clear();
  const CaptureGeometry h = capture_geometry(open, 7, {}, Vec2(0, 0));
  EXPECT_FALSE(h.wall_clearance);
  EXPECT_FALSE(h.obstacle_clearance);
}

// The recorder's spans, failure step and final geometry from hand-made loop records, and
// the narrative block from them (the failed robot left out of the distances).
TEST(RunLogRecorder, SpansFailureAndFinalGeometry) {
  const WorldSpec spec = geometry_world();
  SimState s;
  s.agents.resize(3);
  s.agents[0].id = 1;
  s.agents[1].id = 2;
  s.agents[2].role = Role::Evader;
  RunLogRecorder rec;
  TickRecord start;
  start.robot = {nullptr, nullptr};
  rec.record(spec, s, start);  // step 0: "start"
  TeamDecision team;
  AgentDecision d1, d2;
  d1.state = "pursue";
  d2.state = "search";
  for (int t = 1; t <= 5; ++t) {
    s.tick = t;
    if (t == 3) d1.state = "catch";
    if (t == 4) s.agents[1].failed = true;
    TickRecord tick;
    tick.team = &team;
    tick.robot = {&d1, s.agents[1].failed ? nullptr : &d2};
    s.agents[0].pose.p = Vec2(9.5, 1);
    s.agents[1].pose.p = Vec2(0, 0);
    s.agents[2].pose.p = Vec2(9.5, 0);
    rec.record(spec, s, tick);
  }
  const RunLog log = rec.finish(spec, Outcome::Captured, 5);
  EXPECT_EQ(log.last_step, 5);
  ASSERT_EQ(log.robots.size(), 2u);
  const auto& sp = log.robots[0].spans;
  ASSERT_EQ(sp.size(), 3u);
  EXPECT_EQ(sp[0].state, "start");
  EXPECT_EQ(sp[1].state, "pursue");
  EXPECT_EQ(sp[1].from, 1);
  EXPECT_EQ(sp[1].to, 2);
  EXPECT_EQ(sp[2].state, "catch");
  EXPECT_EQ(sp[2].to, 5);
  EXPECT_EQ(log.robots[1].failed_at, 4);
  EXPECT_EQ(log.state(1, 3), "search");
  EXPECT_EQ(log.state(1, 4), "failed");
  EXPECT_EQ(log.state(1, 6), "");
  ASSERT_TRUE(log.final_geometry);
  EXPECT_EQ(log.final_geometry->step, 5);
  const SummaryBlock b = narrative_block(log, NarrativeResult{true, ""});
  EXPECT_EQ(b.name, "narrative");
  EXPECT_EQ(fact(b, "happened").value, 1.0);
  EXPECT_DOUBLE_EQ(fact(b, "capture_robot_min_distance").value, 1.0);
  EXPECT_DOUBLE_EQ(fact(b, "capture_robot_max_distance").value, 1.0);  // robot 2 failed: left out
  EXPECT_DOUBLE_EQ(fact(b, "evader_wall_clearance").value, 0.3);
  EXPECT_DOUBLE_EQ(fact(b, "evader_obstacle_clearance").value, 1.3);
  // Not captured: every geometry fact null.
  const SummaryBlock t =
      narrative_block(rec.finish(spec, Outcome::Timeout, std::nullopt), NarrativeResult{});
  EXPECT_EQ(fact(t, "happened").value, 0.0);
  for (const char* k : {"capture_robot_min_distance", "capture_robot_max_distance",
                        "evader_wall_clearance", "evader_obstacle_clearance"})
    EXPECT_TRUE(fact(t, k).null) << k;
}
