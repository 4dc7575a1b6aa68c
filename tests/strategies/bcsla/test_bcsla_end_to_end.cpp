// End to end through hunt::run_episode (the code path of `hunt run`): Simulation 1 captures
// with robot 4 failed, across seeds; the four variants differ the way their switches say.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "test_helpers.h"
#include "engine/simulation.h"

namespace hunt {
namespace {

// What the team decided each tick, read from the loop's records.
class StateLog final : public Recorder {
 public:
  struct Tick {
    int step = 0;
    std::string team_state;
    int leader = 0;
    std::set<int> failed;
    int normal = 0;
  };
  void record(const WorldSpec&, const SimState& s, const TickRecord& t) override {
    if (!t.team) return;  // step 0: no decision yet
    Tick k;
    k.step = s.tick;
    k.team_state = t.team->team_state;
    k.leader = t.team->leader;
    for (const AgentState& a : s.agents)
      if (a.role == Role::Robot) {
        if (a.failed)
          k.failed.insert(a.id);
        else
          ++k.normal;
      }
    ticks.push_back(k);
  }
  // Consecutive duplicates collapsed.
  std::vector<std::string> sequence() const {
    std::vector<std::string> out;
    for (const Tick& k : ticks)
      if (out.empty() || out.back() != k.team_state) out.push_back(k.team_state);
    return out;
  }
  bool entered(const std::string& state) const {
    return std::any_of(ticks.begin(), ticks.end(),
                       [&](const Tick& k) { return k.team_state == state; });
  }
  // Leader changes where the previous leader had not failed (ticks without a leader skipped).
  int healthy_leader_changes() const {
    int changes = 0, last = 0;
    for (const Tick& k : ticks) {
      if (k.leader == 0) continue;
      if (last != 0 && k.leader != last && !k.failed.count(last)) ++changes;
      last = k.leader;
    }
    return changes;
  }
  std::vector<Tick> ticks;
};

WorldSpec world(const std::string& name, std::optional<uint64_t> seed,
                const std::string& strategy = "", std::vector<std::string> sets = {}) {
  return load_world_for_run(hunt_test::world(name), sets, strategy, seed);
}

// The shipped seed with the exact sensor: robot 4 fails at tick 420 while the team is still
// searching (the paper narrates the failure during the pursuit; with the 5-ray sensor this
// seed found T at 375 and so told that story, with the exact one it finds T at 1149). The
// three others find T and surround it, lose it (predict, then search again), find it again,
// shrink to catch at 1835 and capture it at 2049: N 4 → 3.
TEST(BcslaEndToEnd, Sim1ShippedSeedCapturesWithThreeAfterRobotFourFailsInTheSearch) {
  const WorldSpec spec = world("bcsla_sim1.yaml", std::nullopt);
  ASSERT_EQ(spec.team.name, "bcsla");
  ASSERT_EQ(spec.sensor_model, SensorModel::Exact);
  StateLog log;
  const EpisodeResult r = run_episode(spec, &log);
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_EQ(r.failed_robots, (std::vector<int>{4}));
  const auto seq = log.sequence();
  ASSERT_GE(seq.size(), 3u);
  EXPECT_EQ(seq.front(), "search");
  EXPECT_EQ(seq.back(), "catch");
  const auto first_surround = std::find(seq.begin(), seq.end(), "surround");
  ASSERT_NE(first_surround, seq.end());
  EXPECT_LT(first_surround - seq.begin(), std::find(seq.begin(), seq.end(), "catch") - seq.begin());
  const auto fail = std::find_if(log.ticks.begin(), log.ticks.end(),
                                 [](const StateLog::Tick& k) { return k.failed.count(4) > 0; });
  ASSERT_NE(fail, log.ticks.end());
  ASSERT_NE(fail, log.ticks.begin());
  EXPECT_EQ(fail->step, 420);
  EXPECT_EQ((fail - 1)->team_state, "search");
  EXPECT_EQ((fail - 1)->normal, 4);
  EXPECT_EQ(fail->normal, 3);
  EXPECT_EQ(r.fact("min_normal_robots"), 3.0);
  EXPECT_EQ(r.fact("first_seen_at"), 1149.0);
  EXPECT_EQ(r.fact("first_catch_at"), 1835.0);
  EXPECT_EQ(r.fact("predict_entries"), 1.0);
  EXPECT_EQ(r.fact("search_returns"), 1.0);
  EXPECT_EQ(*r.capture_step, 2049);
  EXPECT_EQ(log.ticks.back().team_state, "catch");
  EXPECT_EQ(log.ticks.back().normal, 3);
}

// Below three normal robots (robot 3 fails too, 10 steps after robot 4) the paper's
// besieging circle is undefined; the two left seize directly (catch points at r_c, no
// shrink test), never surround again, and still capture T.
TEST(BcslaEndToEnd, Sim1WithTwoFailuresSeizesDirectlyWithTheLastTwo) {
  const WorldSpec spec = world("bcsla_sim1.yaml", std::nullopt, "", {"robots[2].fail_at=430"});
  StateLog log;
  const EpisodeResult r = run_episode(spec, &log);
  EXPECT_EQ(r.failed_robots, (std::vector<int>{3, 4}));
  EXPECT_EQ(r.fact("min_normal_robots"), 2.0);
  EXPECT_EQ(r.fact("below_three_at"), 430.0);
  bool after = false;
  for (const StateLog::Tick& k : log.ticks) {
    if (k.step < 430) continue;
    EXPECT_EQ(k.normal, 2) << k.step;
    EXPECT_NE(k.team_state, "surround") << k.step;
    after = after || k.team_state == "catch";
  }
  EXPECT_TRUE(after);
  ASSERT_EQ(r.outcome, Outcome::Captured);
  EXPECT_GT(*r.capture_step, 430);
  EXPECT_EQ(log.ticks.back().team_state, "catch");
}

TEST(BcslaEndToEnd, Sim1CapturesForAtLeastEightOfTenOtherSeeds) {
  int captured = 0;
  std::ostringstream why;
  for (uint64_t seed = 101; seed <= 110; ++seed) {
    const EpisodeResult r = run_episode(world("bcsla_sim1.yaml", seed), nullptr);
    if (r.outcome == Outcome::Captured)
      ++captured;
    else
      why << " seed " << seed << ": " << to_string(r.outcome);
  }
  EXPECT_GE(captured, 8) << why.str();
}

struct VariantRun {
  std::string file;
  uint64_t seed;
  std::vector<std::string> sets;
};

std::vector<VariantRun> variant_runs() {
  std::vector<VariantRun> runs;
  for (uint64_t s = 1; s <= 4; ++s) runs.push_back({"bcsla_sim1.yaml", s, {}});
  for (uint64_t s = 1; s <= 2; ++s)
    runs.push_back({"bcsla_sim2_env2.yaml", s, {"evader.pose=[6,0,180]"}});
  return runs;
}

TEST(BcslaEndToEnd, FixedLeaderNeverChangesAHealthyLeader) {
  int adjusting_changes = 0;
  for (const VariantRun& run : variant_runs()) {
    for (const char* s : {"bcslf", "dslf"}) {
      StateLog log;
      run_episode(world(run.file, run.seed, s, run.sets), &log);
      EXPECT_EQ(log.healthy_leader_changes(), 0) << s << " " << run.file << " seed " << run.seed;
      EXPECT_TRUE(std::any_of(log.ticks.begin(), log.ticks.end(),
                              [](const StateLog::Tick& k) { return k.leader != 0; }));
    }
    StateLog log;
    run_episode(world(run.file, run.seed, "bcsla", run.sets), &log);
    adjusting_changes += log.healthy_leader_changes();
  }
  // The check can fail: on the same runs the adjusting leader does change.
  EXPECT_GT(adjusting_changes, 0);
}

TEST(BcslaEndToEnd, DirectSeizingNeverSurrounds) {
  int bcs_surround = 0;
  for (const VariantRun& run : variant_runs()) {
    for (const char* s : {"dsla", "dslf"}) {
      StateLog log;
      run_episode(world(run.file, run.seed, s, run.sets), &log);
      EXPECT_FALSE(log.entered("surround")) << s << " " << run.file << " seed " << run.seed;
      EXPECT_TRUE(log.entered("catch")) << s << " " << run.file << " seed " << run.seed;
    }
    for (const char* s : {"bcsla", "bcslf"}) {
      StateLog log;
      run_episode(world(run.file, run.seed, s, run.sets), &log);
      bcs_surround += log.entered("surround");
    }
  }
  EXPECT_GT(bcs_surround, 0);
}

TEST(BcslaEndToEnd, TraceAndSummaryFromTheCommandLine) {
  hunt_test::TempDir tmp;
  const auto p = hunt_test::run_hunt("run " + hunt_test::world("bcsla_sim1.yaml") +
                                     " --quiet --out " + (tmp / "o").string());
  ASSERT_EQ(p.status, 0) << p.out;
  const std::string summary = hunt_test::slurp(tmp / "o" / "summary.json");
  EXPECT_NE(summary.find("\"bcsla\""), std::string::npos);
  EXPECT_NE(summary.find("\"min_normal_robots\": 3"), std::string::npos) << summary;
  std::istringstream trace(hunt_test::slurp(tmp / "o" / "trace.csv"));
  std::string line;
  std::getline(trace, line);
  EXPECT_EQ(line,
            "step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed,n_normal,slot");
  std::set<std::string> states;
  bool robot4_failed = false;
  while (std::getline(trace, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f[3] != "robot") continue;
    states.insert(f[7]);
    if (f[2] == "4" && f[7] == "failed") robot4_failed = true;
  }
  EXPECT_TRUE(robot4_failed);
  EXPECT_EQ(states,
            (std::set<std::string>{"start", "search", "surround", "predict", "catch", "failed"}));
}

}  // namespace
}  // namespace hunt
