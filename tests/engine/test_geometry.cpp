#include <gtest/gtest.h>

#include "hunt/geometry.h"
#include "hunt/rng.h"

using namespace hunt;

TEST(Angles, Wrap2PiRange) {
  EXPECT_DOUBLE_EQ(wrap_2pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_2pi(kTwoPi), 0.0);
  EXPECT_NEAR(wrap_2pi(-kPi / 2), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_2pi(5 * kPi), kPi, 1e-12);
  EXPECT_LT(wrap_2pi(-1e-18), kTwoPi);  // tiny negative must not round up to 2π
  Rng rng(3, 4);
  for (int i = 0; i < 10000; ++i) {
    const double a = rng.uniform(-100, 100);
    const double w = wrap_2pi(a);
    ASSERT_GE(w, 0.0);
    ASSERT_LT(w, kTwoPi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(Angles, WrapPiRange) {
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), -kPi);  // [-π, π): π maps to −π
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), -kPi);
  EXPECT_NEAR(wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-15);
  Rng rng(5, 6);
  for (int i = 0; i < 10000; ++i) {
    const double a = rng.uniform(-100, 100);
    const double w = wrap_pi(a);
    ASSERT_GE(w, -kPi);
    ASSERT_LT(w, kPi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(Angles, AngleBetweenIsUnsigned) {
  EXPECT_NEAR(angle_between(Vec2(1, 0), Vec2(0, 1)), kPi / 2, 1e-15);
  EXPECT_NEAR(angle_between(Vec2(1, 0), Vec2(0, -1)), kPi / 2, 1e-15);
  EXPECT_NEAR(angle_between(Vec2(1, 0), Vec2(-1, 0)), kPi, 1e-15);
  EXPECT_NEAR(angle_between(Vec2(2, 2), Vec2(1, 1)), 0.0, 1e-15);
}

TEST(Geometry, RotateAndCross) {
  const Vec2 r = rotate(Vec2(1, 0), kPi / 2);
  EXPECT_NEAR(r.x(), 0.0, 1e-15);
  EXPECT_NEAR(r.y(), 1.0, 1e-15);
  EXPECT_GT(cross(Vec2(1, 0), Vec2(0, 1)), 0.0);  // CCW positive
  EXPECT_LT(cross(Vec2(1, 0), Vec2(0, -1)), 0.0);
}

TEST(PolarFrame, ToLocalAndBack) {
  const PolarFrame f{Vec2(2, 1), kPi / 2};  // axis along +y
  const Vec2 l = f.to_local(Vec2(2, 3));    // 2 ahead along the axis
  EXPECT_NEAR(l.x(), 2.0, 1e-12);
  EXPECT_NEAR(l.y(), 0.0, 1e-12);
  const Vec2 left = f.to_local(Vec2(1, 1));  // −x in the world is to the axis' left
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
  Rng rng(1, 2);
  for (int i = 0; i < 1000; ++i) {
    const PolarFrame g{Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(-7, 7)};
    const Vec2 p(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec2 back = g.to_world(g.to_local(p));
    ASSERT_NEAR((back - p).norm(), 0.0, 1e-12);
    const Vec2 pol = g.polar(p);
    ASSERT_GE(pol.y(), 0.0);
    ASSERT_LT(pol.y(), kTwoPi);
    ASSERT_NEAR((g.from_polar(pol.x(), pol.y()) - p).norm(), 0.0, 1e-12);
  }
}

TEST(PolarFrame, PolarAngleOfPointBehindIsPi) {
  const PolarFrame f{Vec2(0, 0), 0.3};
  const Vec2 pol = f.polar(-unit(0.3) * 2.0);
  EXPECT_NEAR(pol.x(), 2.0, 1e-12);
  EXPECT_NEAR(pol.y(), kPi, 1e-12);
}
