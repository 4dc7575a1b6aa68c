// The shrink conditions: the angle constraint for even and odd N, and the
// distance constraint k_d(s_max − 3r) at its threshold.
#include "strategies/bcsla/shrink_condition.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bcsla_test_helpers.h"

namespace hunt::bcsla {
namespace {

using test::at;
using test::ring;

std::vector<int> ids(int n) {
  std::vector<int> v;
  for (int k = 1; k <= n; ++k) v.push_back(k);
  return v;
}

// n robots evenly spaced, the first at `first` degrees.
std::vector<Member> even_ring(int n, double first, double rho, const Vec2& c) {
  std::vector<double> deg;
  for (int k = 0; k < n; ++k) deg.push_back(first + 360.0 * k / n);
  return ring(ids(n), deg, rho, c);
}

TEST(AngleConstraint, IdealConfigurationsHoldForThreeToSix) {
  // The angle constraint's cases: γ = {0,120,240}, {45,135,225,315}, {0,72,...}, {30,...,330}.
  const Vec2 c(2.0, -1.0);
  for (int n = 3; n <= 6; ++n)
    for (double first : {0.0, 17.0, 200.0})
      for (int leader = 0; leader < n; ++leader)
        EXPECT_TRUE(angle_constraint(even_ring(n, first, 2.0, c), leader, c))
            << "N=" << n << " first=" << first << " leader=" << leader;
}

TEST(AngleConstraint, RobotsOnOneSideDoNotHold) {
  const Vec2 c = Vec2::Zero();
  // All in the front half: nobody near the ray behind the evader.
  EXPECT_FALSE(angle_constraint(ring(ids(3), {0, 30, 60}, 2.0), 0, c));
  EXPECT_FALSE(angle_constraint(ring(ids(4), {0, 20, 40, 60}, 2.0), 0, c));
  EXPECT_FALSE(angle_constraint(ring(ids(5), {0, 20, 40, 60, 80}, 2.0), 0, c));
  EXPECT_FALSE(angle_constraint(ring(ids(6), {0, 20, 40, 60, 80, 100}, 2.0), 0, c));
  // Behind the evader, but on one side of the back ray only (γ 120° and 150°).
  EXPECT_FALSE(angle_constraint(ring(ids(3), {0, 120, 150}, 2.0), 0, c));
  // The right side is [π, 3π/2): N = 3 at 0°, 90°, 271° does not hold, 269° does.
  EXPECT_FALSE(angle_constraint(ring(ids(3), {0, 90, 271}, 2.0), 0, c));
  EXPECT_TRUE(angle_constraint(ring(ids(3), {0, 90, 269}, 2.0), 0, c));
}

TEST(AngleConstraint, OddNUsesTheLeaderAxis) {
  // N = 5 at 0°, 160°, 170°, 190°, 200°: with the leader at 0° the others straddle 180°.
  const auto team = ring(ids(5), {0, 160, 170, 190, 200}, 2.0);
  EXPECT_TRUE(angle_constraint(team, 0, Vec2::Zero()));
  // With the leader at 160° the others are at γ = 200°, 10°, 30°, 40°: nobody in [π/2, π).
  EXPECT_FALSE(angle_constraint(team, 1, Vec2::Zero()));
}

TEST(AngleConstraint, EvenNUsesTheBisectorOfTheLeaderAndItsNearestNeighbour) {
  // Leader at 0°, nearest neighbour at 70° → axis 35°: γ = 325°, 35°, 165°, 245° → holds.
  // With the leader's own axis (Σ_ci) γ would be 0°, 70°, 200°, 280° and fail.
  const auto team = ring(ids(4), {0, 70, 200, 280}, 2.0);
  EXPECT_TRUE(angle_constraint(team, 0, Vec2::Zero()));
  // N = 6: leader at 0°, nearest at 50° → axis 25°; the others at 110°, 160°, 215°, 300°
  // give γ = 85°, 135°, 190°, 275°: holds. Rotating the robot at 215° to 250° (γ = 225°)
  // still holds; moving 160° and 110° to 60°/80° (γ 35°, 55°) breaks the left side.
  EXPECT_TRUE(angle_constraint(ring(ids(6), {0, 50, 110, 160, 215, 300}, 2.0), 0, Vec2::Zero()));
  EXPECT_TRUE(angle_constraint(ring(ids(6), {0, 50, 110, 160, 250, 300}, 2.0), 0, Vec2::Zero()));
  EXPECT_FALSE(angle_constraint(ring(ids(6), {0, 50, 60, 80, 215, 300}, 2.0), 0, Vec2::Zero()));
}

TEST(AngleConstraint, EvenNTieForTheNearestNeighbourGoesToTheLowerId) {
  // Leader 3 at 0°; robots 1 (at 80°) and 2 (at −80°) are equally near. l* = 1 → axis 40°:
  // γ(robot 4 at 170°) = 130°, γ(2) = 240° → holds. Were l* = 2 (axis −40°), γ(4) = 210°
  // and γ(1) = 120°: holds too, so check the axis through a configuration where it matters:
  // robot 4 at 225°: l* = 1 → γ(4) = 185°, γ(2) = 240°; left side [90°,180°) empty → fails.
  // With l* = 2 → γ(4) = 265°, γ(1) = 120° → holds. Ids decide.
  const auto a = ring({1, 2, 3, 4}, {80, -80, 0, 225}, 2.0);
  EXPECT_FALSE(angle_constraint(a, 2, Vec2::Zero()));
  const auto b = ring({2, 1, 3, 4}, {80, -80, 0, 225}, 2.0);  // ids of the neighbours swapped
  EXPECT_TRUE(angle_constraint(b, 2, Vec2::Zero()));
}

TEST(DistanceConstraint, ThresholdIsKdTimesSmaxMinusThreeR) {
  EXPECT_NEAR(distance_threshold(0.75, 3.0, 0.2), 1.8, 1e-12);
}

TEST(DistanceConstraint, RobotsOnTheBesiegingPointsAreWithinIt) {
  // r_s points are 1.5 from the r_c points (< 1.8): the constraint holds.
  const double t = distance_threshold(0.75, 3.0, 0.2);
  for (int n = 3; n <= 6; ++n) {
    const auto team = even_ring(n, 10.0, 2.0, Vec2(1, 1));
    EXPECT_TRUE(distance_constraint(team, 0, Vec2(1, 1), 0.5, t));
    EXPECT_TRUE(shrink_condition(team, 0, Vec2(1, 1), 0.5, t));
  }
}

TEST(DistanceConstraint, StrictlyBelowTheThreshold) {
  // Three robots on their r_c points except the leader, which sits on its own ray at
  // distance r_c + x: its only displacement is x.
  const double t = distance_threshold(0.75, 3.0, 0.2);
  auto team_with = [](double x) { return ring({1, 2, 3}, {0, 120, 240}, {0.5 + x, 0.5, 0.5}); };
  EXPECT_TRUE(distance_constraint(team_with(t - 1e-9), 0, Vec2::Zero(), 0.5, t));
  EXPECT_FALSE(distance_constraint(team_with(t + 1e-9), 0, Vec2::Zero(), 0.5, t));
  // Exactly at the threshold it fails ("less than"): 2.0 − 0.5 = 1.5 is exact in binary.
  EXPECT_FALSE(distance_constraint(team_with(1.5), 0, Vec2::Zero(), 0.5, 1.5));
  EXPECT_TRUE(distance_constraint(team_with(1.5), 0, Vec2::Zero(), 0.5, std::nextafter(1.5, 2.0)));
}

TEST(DistanceConstraint, ARobotOnTheBesiegingCircleMayLagAbout59Degrees) {
  // The distance constraint: 2² + 0.5² − 2·2·0.5·cos α = 1.8² at α = 59.7°.
  const double t = distance_threshold(0.75, 3.0, 0.2);
  EXPECT_TRUE(distance_constraint(ring({1, 2, 3}, {0, 120 + 59.0, 240}, {0.5, 2.0, 0.5}), 0,
                                  Vec2::Zero(), 0.5, t));
  EXPECT_FALSE(distance_constraint(ring({1, 2, 3}, {0, 120 + 60.5, 240}, {0.5, 2.0, 0.5}), 0,
                                   Vec2::Zero(), 0.5, t));
}

TEST(ShrinkCondition, NeedsBothConstraints) {
  const double t = distance_threshold(0.75, 3.0, 0.2);
  // Angle holds but a robot is far away (4 from its r_c point).
  EXPECT_TRUE(angle_constraint(ring(ids(3), {0, 120, 240}, {2.0, 4.5, 2.0}), 0, Vec2::Zero()));
  EXPECT_FALSE(
      shrink_condition(ring(ids(3), {0, 120, 240}, {2.0, 4.5, 2.0}), 0, Vec2::Zero(), 0.5, t));
  // Close enough but all on one side.
  EXPECT_TRUE(distance_constraint(ring(ids(3), {0, 30, 60}, 0.6), 0, Vec2::Zero(), 0.5, t));
  EXPECT_FALSE(shrink_condition(ring(ids(3), {0, 30, 60}, 0.6), 0, Vec2::Zero(), 0.5, t));
}

}  // namespace
}  // namespace hunt::bcsla
