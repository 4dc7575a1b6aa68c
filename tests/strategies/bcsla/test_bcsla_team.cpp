// The team strategy through hand-made views: the per-step order of bcsla §3, the two
// switches, prediction, failures and N < 3.
// Labels such as (A1) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/bcsla_team.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "bcsla_test_helpers.h"
#include "strategies/bcsla/leader_selection.h"

namespace hunt::bcsla {
namespace {

using test::at;
using test::robot_obs;

Params params(double n_prediction = 20, double catch_exit = 0) {
  return {{"tau_deg", 10},
          {"r_s", 2.0},
          {"r_c", 0.5},
          {"k_d", 0.75},
          {"k_as", 0.9},
          {"n_prediction", n_prediction},
          {"catch_exit", catch_exit},
          {"d_safe", 0.3},
          {"zeta_rmax_deg", 90}};
}

constexpr Variant kBcsla{true, true}, kBcslf{true, false}, kDsla{false, true}, kDslf{false, false};

struct At {
  int id;
  Vec2 p;
};

// A view at `tick`; the evader (at `evader`) is seen by `seen_by` (none: unseen).
TeamView view(int tick, const std::vector<At>& robots, const Vec2& evader, std::vector<int> seen_by,
              std::vector<int> failed = {}) {
  TeamView v;
  v.tick = tick;
  for (const At& a : robots) v.robots.push_back(robot_obs(a.id, a.p));
  v.failed = std::move(failed);
  if (!seen_by.empty()) {
    v.evader = evader;
    v.evader_seen_by = std::move(seen_by);
    for (RobotObs& r : v.robots)
      r.sees_evader = std::count(v.evader_seen_by.begin(), v.evader_seen_by.end(), r.id) > 0;
  }
  return v;
}

// Fig. 2: five robots approaching from one side, counter-clockwise 1, 3, 2, 5, 4.
std::vector<At> fig2(const std::vector<int>& ids = {1, 3, 2, 5, 4}) {
  std::vector<At> out;
  for (std::size_t k = 0; k < ids.size(); ++k) out.push_back({ids[k], at(30.0 * k, 3.0)});
  return out;
}

// n robots on their r_s points around the origin.
std::vector<At> on_circle(int n, double rho = 2.0, double first = 0.0) {
  std::vector<At> out;
  for (int k = 0; k < n; ++k) out.push_back({k + 1, at(first + 360.0 * k / n, rho)});
  return out;
}

const AgentDecision& of(const TeamDecision& d, int id) {
  for (const AgentDecision& a : d.robots)
    if (a.id == id) return a;
  throw std::out_of_range("no decision for robot " + std::to_string(id));
}

const SummaryValue& value(const BcslaTeam& t, const std::string& key) {
  static SummaryBlock b;
  b = *t.summary_block();
  for (const SummaryValue& v : b.values)
    if (v.key == key) return v;
  throw std::out_of_range(key);
}

TEST(BcslaTeam, SearchUntilSeenThenSurroundWithTheBestCandidate) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  TeamDecision d = team.decide(view(1, fig2(), Vec2::Zero(), {}), rng);
  EXPECT_EQ(d.team_state, "search");
  EXPECT_EQ(d.leader, 0);
  EXPECT_TRUE(d.circles.empty());
  for (const AgentDecision& a : d.robots) {
    EXPECT_EQ(a.state, "search");
    EXPECT_EQ(a.command.kind, Command::Kind::Direction);
    ASSERT_TRUE(a.ideal);
  }
  d = team.decide(view(2, fig2(), Vec2::Zero(), {3}), rng);
  EXPECT_EQ(d.team_state, "surround");  // one-sided: the angle constraint fails (esc4)
  EXPECT_EQ(d.leader, 2);               // the only candidate (paper's Fig. 2)
  ASSERT_EQ(d.circles.size(), 2u);
  EXPECT_EQ(d.circles[0].radius, 2.0);
  for (const AgentDecision& a : d.robots) {
    EXPECT_EQ(a.state, "surround");
    EXPECT_EQ(a.command.kind, Command::Kind::Position);
    EXPECT_NEAR(a.command.target.norm(), 2.0, 1e-12);  // on r_s
    EXPECT_EQ(a.command.target, *a.ideal);
  }
  EXPECT_NEAR((of(d, 2).command.target - at(60, 2.0)).norm(), 0.0, 1e-12);   // point a
  EXPECT_NEAR((of(d, 4).command.target - at(204, 2.0)).norm(), 0.0, 1e-12);  // point c
  EXPECT_EQ(of(d, 2).extra, (std::vector<double>{5, 0}));                    // n_normal, slot
  EXPECT_EQ(value(team, "first_seen_at").value, 2);
}

TEST(BcslaTeam, AlreadyBesiegedGoesStraightToCatch) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  const TeamDecision d = team.decide(view(1, on_circle(4), Vec2::Zero(), {1}), rng);
  EXPECT_EQ(d.team_state, "catch");  // σ(q1, {esc2, esc3}) = q3
  for (const AgentDecision& a : d.robots) EXPECT_NEAR(a.command.target.norm(), 0.5, 1e-12);
}

TEST(BcslaTeam, SurroundThenShrinkOnceTheConditionHolds) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  EXPECT_EQ(team.decide(view(1, fig2(), Vec2::Zero(), {3}), rng).team_state, "surround");
  EXPECT_EQ(team.decide(view(2, on_circle(5, 2.0), Vec2::Zero(), {3}), rng).team_state, "catch");
  EXPECT_EQ(value(team, "first_catch_at").value, 2);
}

TEST(BcslaTeam, PredictMovesVmaxPerStepAwayFromTheReferenceThenSearches) {
  const int np = 20;
  BcslaTeam team(params(np), kBcsla);
  test::Streams rng;
  // Robots on the left of the evader at (1, 1); robot 4, the nearest that sees it, is at
  // (−1, 1): the evader is supposed to flee along +x.
  const std::vector<At> robots = {{1, {-2, 1.6}}, {2, {-2, 0.4}}, {3, {-3, 1}}, {4, {-1, 1}}};
  const Vec2 p_T(1, 1);
  TeamDecision d = team.decide(view(1, robots, p_T, {3, 4}), rng);
  ASSERT_EQ(d.team_state, "surround");
  for (int k = 0; k < np; ++k) {
    d = team.decide(view(2 + k, robots, Vec2::Zero(), {}), rng);
    ASSERT_EQ(d.team_state, "predict") << "unseen step " << k;
    EXPECT_EQ(team.prediction_count(), k);
    ASSERT_FALSE(d.circles.empty());
    const Vec2 want = p_T + Vec2(0.1 * k, 0.0);  // P̂(k) = P_rec + k·v_max·u
    EXPECT_NEAR((d.circles[0].center - want).norm(), 0.0, 1e-12);
    for (const AgentDecision& a : d.robots) {
      EXPECT_EQ(a.state, "predict");
      EXPECT_NEAR((a.command.target - want).norm(), 2.0, 1e-12);  // outflank around P̂
    }
    EXPECT_NE(d.leader, 0);
  }
  d = team.decide(view(2 + np, robots, Vec2::Zero(), {}), rng);
  EXPECT_EQ(d.team_state, "search");  // esc6 after N_prediction unseen steps
  EXPECT_EQ(d.leader, 0);
  EXPECT_EQ(value(team, "predict_entries").value, 1);
  EXPECT_EQ(value(team, "search_returns").value, 1);
}

TEST(BcslaTeam, SeenAgainDuringPredictionResumes) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  ASSERT_EQ(team.decide(view(1, fig2(), Vec2::Zero(), {3}), rng).team_state, "surround");
  ASSERT_EQ(team.decide(view(2, fig2(), Vec2::Zero(), {}), rng).team_state, "predict");
  ASSERT_EQ(team.decide(view(3, fig2(), Vec2::Zero(), {}), rng).team_state, "predict");
  EXPECT_EQ(team.decide(view(4, fig2(), Vec2::Zero(), {3}), rng).team_state,
            "surround");  // esc5, esc4
  ASSERT_EQ(team.decide(view(5, on_circle(5, 2.0), Vec2(5, 5), {}), rng).team_state, "predict");
  EXPECT_EQ(team.decide(view(6, on_circle(5, 2.0), Vec2::Zero(), {1}), rng).team_state,
            "catch");  // esc5, esc3
}

TEST(BcslaTeam, CatchHasNoExitButFollowsTheSupposedPosition) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  const auto robots = on_circle(4);
  ASSERT_EQ(team.decide(view(1, robots, Vec2::Zero(), {1}), rng).team_state, "catch");
  for (int k = 0; k < 30; ++k) {
    const TeamDecision d = team.decide(view(2 + k, robots, Vec2::Zero(), {}), rng);
    ASSERT_EQ(d.team_state, "catch");
    // Robot 1 at (2, 0) was the reference: the supposed position moves along −x, and is
    // held after N_prediction steps.
    EXPECT_NEAR((d.circles[0].center - Vec2(-0.1 * std::min(k, 20), 0)).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(value(team, "catch_unseen_steps").value, 30);
  // With the A1 extension the team predicts instead.
  BcslaTeam ext(params(20, 1), kBcsla);
  ASSERT_EQ(ext.decide(view(1, robots, Vec2::Zero(), {1}), rng).team_state, "catch");
  EXPECT_EQ(ext.decide(view(2, robots, Vec2::Zero(), {}), rng).team_state, "predict");
}

TEST(BcslaTeam, AdjustingLeaderSwitchesAFixedLeaderDoesNot) {
  test::Streams rng;
  BcslaTeam la(params(), kBcsla), lf(params(), kBcslf);
  for (BcslaTeam* t : {&la, &lf})
    ASSERT_EQ(t->decide(view(1, fig2(), Vec2::Zero(), {3}), rng).leader, 2);
  // Robots 2 and 5 swap places: now only robot 5 splits the others.
  const auto swapped = fig2({1, 3, 5, 2, 4});
  EXPECT_EQ(la.decide(view(2, swapped, Vec2::Zero(), {3}), rng).leader, 5);
  EXPECT_EQ(lf.decide(view(2, swapped, Vec2::Zero(), {3}), rng).leader, 2);
  EXPECT_EQ(value(la, "leader_changes").value, 1);
  EXPECT_EQ(value(lf, "leader_changes").value, 0);
}

TEST(BcslaTeam, FailedLeaderIsReplacedAndDropsOutOfEverySet) {
  for (Variant v : {kBcsla, kBcslf, kDsla, kDslf}) {
    BcslaTeam team(params(), v);
    test::Streams rng;
    TeamDecision d = team.decide(view(1, fig2(), Vec2::Zero(), {3}), rng);
    ASSERT_EQ(d.leader, 2);
    // Robot 2 fails: it is absent from the view's robots and listed as failed.
    auto rest = fig2();
    rest.erase(rest.begin() + 2);
    d = team.decide(view(2, rest, Vec2::Zero(), {3}, {2}), rng);
    EXPECT_NE(d.leader, 0);
    EXPECT_NE(d.leader, 2);
    EXPECT_EQ(d.robots.size(), 4u);
    for (const AgentDecision& a : d.robots) {
      EXPECT_NE(a.id, 2);
      EXPECT_EQ(a.extra[0], 4);  // N = 4: the points are 90° apart
    }
    EXPECT_EQ(value(team, "leader_replacements").value, 1);
    EXPECT_EQ(value(team, "min_normal_robots").value, 4);
  }
}

TEST(BcslaTeam, LeaderIsFixedInCatchButReplacedWhenItFails) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  TeamDecision d = team.decide(view(1, on_circle(5), Vec2::Zero(), {1}), rng);
  ASSERT_EQ(d.team_state, "catch");
  const int leader = d.leader;
  // Another configuration where a different robot is the only candidate: no change in q3.
  d = team.decide(view(2, fig2(), Vec2::Zero(), {1}), rng);
  EXPECT_EQ(d.team_state, "catch");
  EXPECT_EQ(d.leader, leader);
  // The leader fails: it is replaced, even in q3.
  std::vector<At> rest;
  for (const At& a : on_circle(5))
    if (a.id != leader) rest.push_back(a);
  d = team.decide(view(3, rest, Vec2::Zero(), {rest[0].id}, {leader}), rng);
  EXPECT_EQ(d.team_state, "catch");
  EXPECT_NE(d.leader, leader);
  EXPECT_NE(d.leader, 0);
}

TEST(BcslaTeam, DirectSeizingTargetsCatchPointsFromDetectionOn) {
  for (Variant v : {kDsla, kDslf}) {
    BcslaTeam team(params(), v);
    test::Streams rng;
    const TeamDecision d = team.decide(view(1, fig2(), Vec2::Zero(), {3}), rng);
    EXPECT_EQ(d.team_state, "catch");
    for (const AgentDecision& a : d.robots) EXPECT_NEAR(a.command.target.norm(), 0.5, 1e-12);
  }
  // DSLA adjusts its leader in catch (it has no other pursuit state); DSLF does not.
  test::Streams rng;
  BcslaTeam la(params(), kDsla), lf(params(), kDslf);
  for (BcslaTeam* t : {&la, &lf})
    ASSERT_EQ(t->decide(view(1, fig2(), Vec2::Zero(), {3}), rng).leader, 2);
  EXPECT_EQ(la.decide(view(2, fig2({1, 3, 5, 2, 4}), Vec2::Zero(), {3}), rng).leader, 5);
  EXPECT_EQ(lf.decide(view(2, fig2({1, 3, 5, 2, 4}), Vec2::Zero(), {3}), rng).leader, 2);
}

TEST(BcslaTeam, FewerThanThreeRobotsIsReportedAndTheRestSeizeDirectly) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  ASSERT_EQ(team.decide(view(1, fig2(), Vec2::Zero(), {3}), rng).team_state, "surround");
  EXPECT_TRUE(value(team, "below_three_at").null);
  // Three robots fail at once: N = 2.
  TeamDecision d =
      team.decide(view(2, {{1, at(0, 3)}, {4, at(120, 3)}}, Vec2::Zero(), {1}, {2, 3, 5}), rng);
  EXPECT_EQ(d.team_state, "catch");
  ASSERT_EQ(d.robots.size(), 2u);
  for (const AgentDecision& a : d.robots) EXPECT_NEAR(a.command.target.norm(), 0.5, 1e-12);
  EXPECT_EQ(value(team, "below_three_at").value, 2);
  EXPECT_EQ(value(team, "min_normal_robots").value, 2);
  // One robot, then none: still no crash.
  d = team.decide(view(3, {{4, at(120, 3)}}, Vec2::Zero(), {4}, {1, 2, 3, 5}), rng);
  ASSERT_EQ(d.robots.size(), 1u);
  EXPECT_NEAR(d.robots[0].command.target.norm(), 0.5, 1e-12);
  d = team.decide(view(4, {}, Vec2::Zero(), {}, {1, 2, 3, 4, 5}), rng);
  EXPECT_TRUE(d.robots.empty());
  EXPECT_EQ(value(team, "min_normal_robots").value, 0);
}

TEST(BcslaTeam, SearchDispersesFromTheNearestSeenRobot) {
  BcslaTeam team(params(), kBcsla);
  test::Streams rng;
  TeamView v = view(1, {{1, {0, 0}}, {2, {1, 0}}, {3, {10, 10}}}, Vec2::Zero(), {});
  v.robots[0].sees_robots = {2};
  v.robots[1].sees_robots = {1};
  const TeamDecision d = team.decide(v, rng);
  EXPECT_EQ(of(d, 1).command.target, Vec2(-1, 0));
  EXPECT_EQ(of(d, 2).command.target, Vec2(1, 0));
  EXPECT_EQ(of(d, 1).extra, (std::vector<double>{3, -1}));
  // Robot 3 sees nobody: a ±τ turn of its heading (0).
  EXPECT_NEAR(std::abs(angle_of(of(d, 3).command.target)), kPi / 18, 1e-12);
  EXPECT_TRUE(team.needs_robot_visibility());
}

}  // namespace
}  // namespace hunt::bcsla
