// AM(R_i, r_sc) on hand-made configurations with known answers.
#include "strategies/bcsla/angular_matching.h"

#include <gtest/gtest.h>

#include "bcsla_test_helpers.h"

namespace hunt::bcsla {
namespace {

using test::at;
using test::ring;

void expect_point(const Vec2& got, const Vec2& want) {
  EXPECT_NEAR(got.x(), want.x(), 1e-12);
  EXPECT_NEAR(got.y(), want.y(), 1e-12);
}

TEST(AngularMatching, PolarAngleIsCcwFromTheAxisInZeroTwoPi) {
  const Vec2 c(1.0, -2.0);
  EXPECT_NEAR(polar_angle(c, 0.0, c + Vec2(0, 1)), kPi / 2, 1e-15);
  EXPECT_NEAR(polar_angle(c, 0.0, c + Vec2(0, -1)), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(polar_angle(c, kPi / 2, c + Vec2(1, 0)), 1.5 * kPi, 1e-15);
  EXPECT_EQ(polar_angle(c, 0.0, c + Vec2(1, 0)), 0.0);
}

TEST(AngularMatching, FourRobotsLeaderOneTakesItsOwnRay) {
  // Evader at (1, 1); robots 1..4 at bearings 10°, 100°, 200°, 290°, distance 3.
  const Vec2 c(1.0, 1.0);
  const auto team = ring({1, 2, 3, 4}, {10, 100, 200, 290}, 3.0, c);
  const Matching m = angular_matching(team, 0, c, 2.0);
  EXPECT_EQ(m.slot, (std::vector<int>{0, 1, 2, 3}));
  expect_point(m.ideal[0], at(10, 2.0, c));  // on the leader's own ray at r_sc
  expect_point(m.ideal[1], at(100, 2.0, c));
  expect_point(m.ideal[2], at(190, 2.0, c));
  expect_point(m.ideal[3], at(280, 2.0, c));
}

TEST(AngularMatching, AnotherLeaderRotatesTheRanking) {
  // Same robots, leader 3 (200°): φ(4) = 90°, φ(1) = 170°, φ(2) = 260°.
  const Vec2 c(1.0, 1.0);
  const auto team = ring({1, 2, 3, 4}, {10, 100, 200, 290}, 3.0, c);
  const Matching m = angular_matching(team, 2, c, 0.5);
  EXPECT_EQ(m.slot, (std::vector<int>{2, 3, 0, 1}));
  expect_point(m.ideal[2], at(200, 0.5, c));
  expect_point(m.ideal[3], at(290, 0.5, c));
  expect_point(m.ideal[0], at(20, 0.5, c));
  expect_point(m.ideal[1], at(110, 0.5, c));
}

TEST(AngularMatching, PaperFigureTwoTheLeaderChangesWhichPointEachRobotTakes) {
  // Fig. 2: five robots approach from one side; counter-clockwise they are 1, 3, 2, 5, 4.
  const auto team = ring({1, 3, 2, 5, 4}, {0, 30, 60, 90, 120}, 3.0);
  // Leader 1: robots 1, 3, 2, 5, 4 take points 0..4 (the paper's ×: 5, 1, 2, 3, 4) — robot 4
  // must cross to the far side (288°), robot 5 to 216°: the paths cross the group's.
  const Matching by1 = angular_matching(team, 0, Vec2::Zero(), 2.0);
  EXPECT_EQ(by1.slot, (std::vector<int>{0, 1, 2, 3, 4}));
  expect_point(by1.ideal[4], at(288, 2.0));
  // Leader 2 (the middle robot): 2 → a (n = 0), 5 → b, 4 → c, 1 → d, 3 → e (the paper's +).
  const Matching by2 = angular_matching(team, 2, Vec2::Zero(), 2.0);
  EXPECT_EQ(by2.slot, (std::vector<int>{3, 4, 0, 1, 2}));
  expect_point(by2.ideal[2], at(60, 2.0));   // a
  expect_point(by2.ideal[3], at(132, 2.0));  // b
  expect_point(by2.ideal[4], at(204, 2.0));  // c
  expect_point(by2.ideal[0], at(276, 2.0));  // d
  expect_point(by2.ideal[1], at(348, 2.0));  // e
  // The orderly assignment moves every robot less.
  EXPECT_LT(max_displacement(team, by2), max_displacement(team, by1));
}

TEST(AngularMatching, EqualAnglesAreRankedById) {
  // Robots 5 and 2 on the same ray (90°) at different distances, leader 9 at 0°.
  auto team = ring({9, 5, 2}, {0, 90, 90}, {2.0, 2.0, 3.0});
  Matching m = angular_matching(team, 0, Vec2::Zero(), 2.0);
  EXPECT_EQ(m.slot, (std::vector<int>{0, 2, 1}));  // 2 before 5, whatever the distance
  // The order in the input does not matter.
  team = ring({2, 9, 5}, {90, 0, 90}, {3.0, 2.0, 2.0});
  m = angular_matching(team, 1, Vec2::Zero(), 2.0);
  EXPECT_EQ(m.slot, (std::vector<int>{1, 0, 2}));
}

TEST(AngularMatching, TheLeaderKeepsPointZeroEvenAgainstALowerIdOnItsRay) {
  const auto team = ring({7, 1, 3}, {45, 45, 200}, {2.5, 4.0, 2.0});
  const Matching m = angular_matching(team, 0, Vec2::Zero(), 2.0);
  EXPECT_EQ(m.slot[0], 0);
  expect_point(m.ideal[0], at(45, 2.0));
}

TEST(AngularMatching, RobotsOnTheirPointsStayThere) {
  for (int n = 3; n <= 6; ++n) {
    std::vector<int> ids;
    std::vector<double> deg;
    for (int k = 0; k < n; ++k) {
      ids.push_back(10 - k);
      deg.push_back(33.0 + 360.0 * k / n);
    }
    const auto team = ring(ids, deg, 2.0, Vec2(-4, 7));
    for (int leader = 0; leader < n; ++leader)
      EXPECT_NEAR(max_displacement(team, angular_matching(team, leader, Vec2(-4, 7), 2.0)), 0.0,
                  1e-12);
  }
}

}  // namespace
}  // namespace hunt::bcsla
