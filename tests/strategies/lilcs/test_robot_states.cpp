// The per-robot state machine and the Local adapter: search / pursue / catch /
// predict transitions, step_catch, commands in the robot's own frame, and the structural
// locality of the decision interface.
#include <gtest/gtest.h>

#include <type_traits>

#include "hunt/observation.h"
#include "hunt/rng.h"
#include "strategies/lilcs/lilcs_robot.h"
#include "strategies/lilcs/lilcs_team.h"

using namespace hunt;
using namespace hunt::lilcs;

namespace {

LocalView base_view(int tick) {
  LocalView v;
  v.tick = tick;
  v.self = 1;
  v.scan = empty_scan(3.0);
  return v;
}

LocalView with_evader(int tick, const Vec2& e) {
  LocalView v = base_view(tick);
  v.evader = LocalSeen{0, e, 0.0};
  return v;
}

}  // namespace

// The decision interface of a robot object admits only its own view (and its own coin).
static_assert(std::is_same_v<decltype(&LilcsRobot::decide),
                             RobotDecision (LilcsRobot::*)(const LocalView&, Rng&)>);
static_assert(!std::is_constructible_v<LilcsRobot, const TeamView&>);

TEST(RobotStates, SearchesUntilItSeesTheEvader) {
  LilcsRobot r(LilcsParams{});
  Rng rng(3, 1);
  int left = 0, right = 0;
  for (int t = 1; t <= 200; ++t) {
    const RobotDecision d = r.decide(base_view(t), rng);
    ASSERT_EQ(d.state, State::Search);
    ASSERT_EQ(d.command.kind, Command::Kind::Direction);
    EXPECT_FALSE(d.ideal.has_value());
    const double a = rad2deg(angle_of(d.command.target));
    ASSERT_NEAR(std::abs(a), 10.0, 1e-9);  // ±α_s
    (a > 0 ? left : right)++;
    EXPECT_DOUBLE_EQ(d.command.step, 0.1);
  }
  EXPECT_GT(left, 70);  // a fair coin
  EXPECT_GT(right, 70);
}

TEST(RobotStates, SightingStartsPursuitInTheFarZone) {
  LilcsRobot r(LilcsParams{});
  Rng rng(3, 1);
  r.decide(base_view(1), rng);
  const RobotDecision d = r.decide(with_evader(2, Vec2(0.0, 2.6)), rng);
  EXPECT_EQ(d.state, State::Pursue);
  ASSERT_TRUE(d.ideal.has_value());
  // On its own ray at x_far from the evader, in its own frame; the command is that position.
  EXPECT_NEAR(d.ideal->x(), 0.0, 1e-12);
  EXPECT_NEAR(d.ideal->y(), 2.6 - 1.75, 1e-12);
  EXPECT_EQ(d.command.kind, Command::Kind::Position);
  EXPECT_EQ(d.command.target, *d.ideal);
  EXPECT_NEAR(d.d_ce, 2.6, 1e-12);
  EXPECT_EQ(d.n_gamma, 0);
}

TEST(RobotStates, AloneWithinXNearCatchesAndHoldsForStepCatch) {
  LilcsParams p;
  p.step_catch = 5;
  LilcsRobot r(p);
  Rng rng(3, 1);
  RobotDecision d = r.decide(with_evader(1, Vec2(1.0, 0.0)), rng);
  EXPECT_EQ(d.state, State::Catch);
  EXPECT_EQ(d.command.target, Vec2(1.0, 0.0));  // N_Γ = 0: straight at the evader
  // Two neighbours appear on the same side: the judgement would now say "pursue", but the
  // catch decision holds for step_catch ticks without re-judging.
  LocalView crowded = with_evader(2, Vec2(1.0, 0.0));
  crowded.robots = {{2, Vec2(1.2, 0.9), 0.0}, {3, Vec2(1.8, 0.7), 0.0}};
  for (int t = 2; t <= 5; ++t) {
    crowded.tick = t;
    d = r.decide(crowded, rng);
    EXPECT_EQ(d.state, State::Catch) << t;
    EXPECT_EQ(d.n_gamma, 2);
    // N_Γ ≥ 2: its own ray at r_c.
    EXPECT_NEAR((d.command.target - Vec2(1.0, 0.0)).norm(), 0.5, 1e-12);
  }
  crowded.tick = 6;
  EXPECT_EQ(r.decide(crowded, rng).state, State::Pursue);  // re-judged after step_catch
}

TEST(RobotStates, LossDuringCatchPredicts) {
  LilcsRobot r(LilcsParams{});
  Rng rng(3, 1);
  ASSERT_EQ(r.decide(with_evader(1, Vec2(0.9, 0.2)), rng).state, State::Catch);
  EXPECT_EQ(r.decide(base_view(2), rng).state, State::Predict);
  EXPECT_EQ(r.stats().predict_entries, 1);
}

TEST(RobotStates, EnclosedGroupCatches) {
  // Three robots around the evader within x_near: odd form holds → catch on its own ray.
  LilcsRobot r(LilcsParams{});
  Rng rng(3, 1);
  const Vec2 e(1.0, 0.0);
  LocalView v = with_evader(1, e);
  v.robots = {{2, e + 1.0 * unit(deg2rad(180.0 + 120.0)), 0.0},
              {3, e + 1.0 * unit(deg2rad(180.0 + 240.0)), 0.0}};
  const RobotDecision d = r.decide(v, rng);
  EXPECT_EQ(d.state, State::Catch);
  EXPECT_EQ(d.n_pi, 3);
  EXPECT_NEAR(d.command.target.x(), 0.5, 1e-12);
  EXPECT_NEAR(d.command.target.y(), 0.0, 1e-12);
}

TEST(RobotStates, RobotsAreIndependentInTheTeam) {
  // One controller per id: robot 2's history does not change robot 1's answer.
  LilcsTeam team({});
  LilcsTeam alone({});
  Rng a(5, 1), b(5, 1), c(5, 2);
  LocalView v1 = with_evader(1, Vec2(2.0, 0.5));
  LocalView v2 = with_evader(1, Vec2(1.0, 0.0));
  v2.self = 2;
  const AgentDecision d1 = team.controller(1).decide(v1, a);
  team.controller(2).decide(v2, c);
  const AgentDecision e1 = alone.controller(1).decide(v1, b);
  EXPECT_EQ(d1.state, e1.state);
  EXPECT_EQ(d1.command.target, e1.command.target);
  ASSERT_NE(team.robot(2), nullptr);
  EXPECT_EQ(team.robot(2)->state(), State::Catch);
  EXPECT_EQ(team.robot(1)->state(), State::Pursue);
  EXPECT_EQ(d1.id, 1);
  EXPECT_EQ(d1.state, "pursue");
  ASSERT_EQ(d1.extra.size(), team.extra_columns().size());
  EXPECT_EQ(d1.extra[0], 2.0);  // m_state
}

TEST(RobotStates, TeamIsLocalAndHasOneControllerPerRobot) {
  LilcsTeam team({});
  const Team& base = team;
  EXPECT_EQ(dynamic_cast<const TeamStrategy*>(&base), nullptr);  // no global decide() at all
  EXPECT_EQ(team.robot(3), nullptr);
  RobotController& a = team.controller(3);
  EXPECT_EQ(&team.controller(3), &a);
  EXPECT_NE(&team.controller(1), &a);
  ASSERT_NE(team.robot(3), nullptr);
  EXPECT_NE(team.robot(1), team.robot(3));
  const auto all = team.controllers();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].first, 1);
  EXPECT_EQ(all[1].first, 3);
}
