// Predict (lilcs §II-D): a remembered point follows the robot's own
// turn-and-step, and the supposed evader Ê(k) = E_rec + k·v·u is carried correctly through
// several of them. Checked against the same motion done in a world frame the robot never sees.
#include <gtest/gtest.h>

#include <vector>

#include "hunt/observation.h"
#include "hunt/rng.h"
#include "strategies/lilcs/lilcs_robot.h"
#include "strategies/lilcs/local_prediction.h"

using namespace hunt;
using namespace hunt::lilcs;

namespace {

// The robot's true pose after turning beta and stepping `step` (turn first, then move).
Pose moved(const Pose& p, double beta, double step) {
  Pose q;
  q.heading = p.heading + beta;
  q.p = p.p + step * unit(q.heading);
  return q;
}

LocalView view_at(int tick, double last_beta, double last_step) {
  LocalView v;
  v.tick = tick;
  v.self = 3;
  v.scan = empty_scan(3.0);
  v.last_beta = last_beta;
  v.last_step = last_step;
  return v;
}

}  // namespace

TEST(LocalPrediction, CarryPointMatchesTheWorldFrame) {
  Rng rng(7, 1);
  for (int k = 0; k < 200; ++k) {
    const Pose p0{Vec2(rng.uniform(-20, 20), rng.uniform(-20, 20)), rng.uniform(-kPi, kPi)};
    const double beta = rng.uniform(-kPi / 2, kPi / 2);
    const double step = rng.uniform(0.0, 0.1);
    const Vec2 w(rng.uniform(-20, 20), rng.uniform(-20, 20));
    const Pose p1 = moved(p0, beta, step);
    const Vec2 before = PolarFrame::of_pose(p0).to_local(w);
    const Vec2 after = PolarFrame::of_pose(p1).to_local(w);
    EXPECT_NEAR((carry_point(before, beta, step) - after).norm(), 0.0, 1e-12);
    const Vec2 d = unit(rng.uniform(-kPi, kPi));
    EXPECT_NEAR((carry_direction(rotate(d, -p0.heading), beta) - rotate(d, -p1.heading)).norm(),
                0.0, 1e-12);
  }
}

TEST(LocalPrediction, SpecFormula) {
  // p' = Rot(−β)(p − ρ(cos β, sin β)): after turning 90° left and stepping 0.1 the robot
  // is at (0, 0.1) of the old frame, heading along old +y; the point 2 ahead, (2, 0) old, is
  // now 2 to its right and 0.1 behind: (−0.1, −2).
  const Vec2 p(2.0, 0.0);
  const Vec2 q = carry_point(p, kPi / 2, 0.1);
  EXPECT_NEAR(q.x(), -0.1, 1e-12);
  EXPECT_NEAR(q.y(), -2.0, 1e-12);
  // The in-place fallback turn (ρ_a = 0, β = −ζ_rmax).
  const Vec2 r = carry_point(p, -kPi / 2, 0.0);
  EXPECT_NEAR(r.x(), 0.0, 1e-12);
  EXPECT_NEAR(r.y(), 2.0, 1e-12);
}

TEST(LocalPrediction, RobotCarriesTheSupposedEvaderThroughItsMotions) {
  // The robot sees the evader once, then loses it and moves; each tick its predicted point,
  // mapped to the world through its true pose, is E_rec + k·v·u with u fixed at the sighting.
  LilcsParams params;
  LilcsRobot robot(params);
  Rng rng(1, 3);
  Pose pose{Vec2(4.0, -2.0), deg2rad(35.0)};
  const Vec2 e_world(5.5, -0.5);
  LocalView v = view_at(1, 0.0, 0.0);
  v.evader = LocalSeen{0, PolarFrame::of_pose(pose).to_local(e_world), 0.0};
  RobotDecision d = robot.decide(v, rng);
  ASSERT_EQ(d.state, State::Pursue);
  const Vec2 u_world = (e_world - pose.p).normalized();

  // Motions the loop executed after each decision (as the direction optimizer might choose).
  const std::vector<std::pair<double, double>> motions{{deg2rad(30.0), 0.1},
                                                       {deg2rad(-50.0), 0.1},
                                                       {deg2rad(-90.0), 0.0},
                                                       {deg2rad(12.0), 0.07},
                                                       {deg2rad(80.0), 0.1}};
  double beta = deg2rad(10.0), step = 0.1;  // the motion after the sighting tick
  for (int k = 1; k <= static_cast<int>(motions.size()); ++k) {
    pose = moved(pose, beta, step);
    d = robot.decide(view_at(1 + k, beta, step), rng);
    ASSERT_EQ(d.state, State::Predict) << k;
    ASSERT_TRUE(d.ideal.has_value());
    const Vec2 expect = e_world + k * 0.1 * u_world;
    const Vec2 got = PolarFrame::of_pose(pose).to_world(*d.ideal);
    EXPECT_NEAR((got - expect).norm(), 0.0, 1e-12) << "k = " << k;
    // The expected direction: toward Ê(k), full step, in the robot's frame.
    EXPECT_EQ(d.command.kind, Command::Kind::Direction);
    EXPECT_NEAR((d.command.target - *d.ideal).norm(), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(d.command.step, 0.1);
    beta = motions[k - 1].first;
    step = motions[k - 1].second;
  }
}

TEST(LocalPrediction, UselessPredictionReturnsToSearchAfterStepPredict) {
  LilcsParams params;
  params.step_predict = 4;
  LilcsRobot robot(params);
  Rng rng(1, 3);
  LocalView v = view_at(1, 0.0, 0.0);
  v.evader = LocalSeen{0, Vec2(2.0, 0.0), 0.0};
  ASSERT_EQ(robot.decide(v, rng).state, State::Pursue);
  for (int k = 1; k <= 4; ++k)
    EXPECT_EQ(robot.decide(view_at(1 + k, 0.0, 0.1), rng).state, State::Predict);
  EXPECT_EQ(robot.decide(view_at(6, 0.0, 0.1), rng).state, State::Search);
  EXPECT_EQ(robot.decide(view_at(7, 0.0, 0.1), rng).state, State::Search);
  EXPECT_EQ(robot.stats().predict_entries, 1);
  EXPECT_EQ(robot.stats().predict_expiries, 1);
  EXPECT_EQ(robot.stats().predict_recoveries, 0);
}

TEST(LocalPrediction, FoundAgainByPredictionResumesPursuit) {
  LilcsRobot robot(LilcsParams{});
  Rng rng(1, 3);
  LocalView v = view_at(1, 0.0, 0.0);
  v.evader = LocalSeen{0, Vec2(2.5, 0.0), 0.0};
  ASSERT_EQ(robot.decide(v, rng).state, State::Pursue);
  EXPECT_EQ(robot.decide(view_at(2, 0.0, 0.1), rng).state, State::Predict);
  EXPECT_EQ(robot.decide(view_at(3, 0.0, 0.1), rng).state, State::Predict);
  LocalView again = view_at(4, 0.0, 0.1);
  again.evader = LocalSeen{0, Vec2(2.4, 0.3), 0.0};
  EXPECT_EQ(robot.decide(again, rng).state, State::Pursue);
  EXPECT_EQ(robot.stats().predict_recoveries, 1);
  // The memory now holds the new sighting.
  EXPECT_NEAR((robot.memory().point() - Vec2(2.4, 0.3)).norm(), 0.0, 1e-15);
}
