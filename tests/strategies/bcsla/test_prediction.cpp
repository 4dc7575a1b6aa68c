// Predict and dispersion search (eq. 1) as pure functions.
#include "strategies/bcsla/prediction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bcsla_test_helpers.h"
#include "strategies/bcsla/dispersion_search.h"

namespace hunt::bcsla {
namespace {

using test::robot_obs;

TEST(Prediction, SupposedPositionMovesAwayFromTheReferenceRobot) {
  Prediction p;
  EXPECT_FALSE(p.has_record());
  p.record(Vec2(1, 1), Vec2(-2, 5), 0.1);  // reference robot up-left: flee down-right
  ASSERT_TRUE(p.has_record());
  EXPECT_NEAR(p.direction().x(), 0.6, 1e-15);
  EXPECT_NEAR(p.direction().y(), -0.8, 1e-15);
  EXPECT_EQ(p.supposed(0), Vec2(1, 1));
  for (int k = 1; k <= 20; ++k) {
    EXPECT_NEAR((p.supposed(k) - p.supposed(k - 1)).norm(), 0.1, 1e-12);
    EXPECT_NEAR((p.supposed(k) - Vec2(-2, 5)).norm(), 5.0 + 0.1 * k, 1e-12);
  }
}

TEST(Prediction, ReferenceRobotIsTheNearestThatSeesTheEvader) {
  const std::vector<RobotObs> robots = {robot_obs(1, {1, 0}), robot_obs(2, {0, 2.5}),
                                        robot_obs(3, {-2, 0})};
  // Robot 1 is nearest but does not see it (occluded): robot 3 is the reference.
  auto ref = reference_robot(robots, {2, 3}, Vec2::Zero());
  ASSERT_TRUE(ref);
  EXPECT_EQ(robots[*ref].id, 3);
  ref = reference_robot(robots, {1, 2, 3}, Vec2::Zero());
  EXPECT_EQ(robots[*ref].id, 1);
  EXPECT_FALSE(reference_robot(robots, {}, Vec2::Zero()));
}

TEST(DispersionSearch, AwayFromTheNearestSeenRobot) {
  test::Streams rng;
  RobotObs self = robot_obs(1, {0, 0}, 0.3);
  const std::vector<RobotObs> team = {self, robot_obs(2, {1, 1}), robot_obs(3, {0, -2}),
                                      robot_obs(4, {0.5, 0})};
  // It sees 2 and 3 (not 4, the nearest, e.g. behind an obstacle): away from 2.
  self.sees_robots = {2, 3};
  const auto near = nearest_seen_robot(self, team);
  ASSERT_TRUE(near);
  EXPECT_EQ(*near, Vec2(1, 1));
  const Vec2 d = dispersion_direction(self.pose.p, self.pose.heading, near, kPi / 18, rng.robot(1));
  EXPECT_NEAR(d.x(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(d.y(), -std::sqrt(0.5), 1e-15);
  // A failed robot it sees sends nothing: it is not in the normal team, so it is ignored.
  self.sees_robots = {9};
  EXPECT_FALSE(nearest_seen_robot(self, team));
}

TEST(DispersionSearch, RandomTurnOfTauWhenNoRobotIsSeen) {
  test::Streams rng(3);
  int left = 0, right = 0;
  for (int k = 0; k < 200; ++k) {
    Rng probe = rng.robot(1);
    const bool expect_left = probe.uniform01() < 0.5;  // sig = −1 → Rot(+τ)
    const Vec2 d = dispersion_direction(Vec2::Zero(), 1.0, std::nullopt, kPi / 18, rng.robot(1));
    const double turn = wrap_pi(angle_of(d) - 1.0);
    EXPECT_NEAR(std::abs(turn), kPi / 18, 1e-12);
    EXPECT_EQ(turn > 0, expect_left);
    (turn > 0 ? left : right)++;
  }
  EXPECT_GT(left, 60);
  EXPECT_GT(right, 60);
}

}  // namespace
}  // namespace hunt::bcsla
