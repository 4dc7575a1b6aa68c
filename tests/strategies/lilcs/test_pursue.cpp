// Pursue (lilcs §II-B): zone distances, the cooperation angle ς, the rotated
// ideal positions and the rotation sign (B6), which spreads two robots apart; catch ideal
// positions (§II-C, B8).
// Labels such as (B6) are the decisions listed in docs/decisions.md.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "strategies/lilcs/catch_motion.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/neighbourhood.h"
#include "strategies/lilcs/pursue.h"

using namespace hunt;
using namespace hunt::lilcs;

namespace {

const Zones kZones = Zones::of(LilcsParams{}, 3.0, 0.2);

double polar_angle(const Vec2& p, const Vec2& e) { return angle_of(p - e); }
double deg_between(const Vec2& a, const Vec2& b, const Vec2& e) {
  return rad2deg(angle_between(a - e, b - e));
}

}  // namespace

TEST(Zones, ProposedTableIValues) {
  EXPECT_NEAR(kZones.x_far, 1.75, 1e-12);
  EXPECT_NEAR(kZones.x_near, 1.25, 1e-12);
  EXPECT_NEAR(kZones.x_near - 2 * kZones.delta, 1.05, 1e-12);
  EXPECT_NEAR(kZones.r_c, 0.5, 1e-12);
  // The text's constraints: x_far ∈ (S/2, 2S/3), x_near ∈ (S/3, S/2), r_c < x_near − 2Δ.
  EXPECT_GT(kZones.x_far, 1.5);
  EXPECT_LT(kZones.x_far, 2.0);
  EXPECT_GT(kZones.x_near, 1.0);
  EXPECT_LT(kZones.x_near, 1.5);
  EXPECT_LT(kZones.r_c, kZones.x_near - 2 * kZones.delta);
}

TEST(Zones, ParametersComeFromTheMap) {
  const LilcsParams p = LilcsParams::from({{"k1", 6.0},
                                           {"k2", 9.0},
                                           {"delta", 0.05},
                                           {"k3", 3.0},
                                           {"alpha_s_deg", 20.0},
                                           {"step_catch", 7},
                                           {"step_predict", 5}});
  const Zones z = Zones::of(p, 3.0, 0.2);
  EXPECT_NEAR(z.x_far, 1.8, 1e-12);
  EXPECT_NEAR(z.x_near, 1.2, 1e-12);
  EXPECT_NEAR(z.r_c, 0.6, 1e-12);
  EXPECT_NEAR(p.alpha_s(), deg2rad(20.0), 1e-15);
  EXPECT_EQ(p.step_catch, 7);
  EXPECT_EQ(p.step_predict, 5);
  // A robot derives its zones from its own range and radius.
  const Zones big = Zones::of(LilcsParams{}, 4.0, 0.2);
  EXPECT_NEAR(big.x_far, 2.75, 1e-12);
}

TEST(Zones, ApproachDistanceClosesZoneByZone) {
  EXPECT_DOUBLE_EQ(kZones.approach_distance(2.9), 1.75);  // far zone: to x_far
  EXPECT_DOUBLE_EQ(kZones.approach_distance(1.76), 1.75);
  EXPECT_DOUBLE_EQ(kZones.approach_distance(1.75), 1.05);  // (x_near, x_far]: to x_near − 2Δ
  EXPECT_DOUBLE_EQ(kZones.approach_distance(1.3), 1.05);
  EXPECT_DOUBLE_EQ(kZones.approach_distance(0.8), 1.05);  // inside x_near: wait at x_near − 2Δ
}

TEST(Pursue, AloneGoesToItsOwnRayAtTheZoneDistance) {
  const Vec2 e(1.0, 2.0);
  for (double d : {2.8, 1.6, 0.9}) {
    const Vec2 self = e + d * unit(deg2rad(200.0));
    const Neighbourhood n = make_neighbourhood(self, e, {}, 3.0);
    const IdealPosition p = pursue_position(n, kZones);
    EXPECT_NEAR((p.p - e).norm(), kZones.approach_distance(d), 1e-12) << d;
    EXPECT_NEAR(wrap_2pi(polar_angle(p.p, e)), deg2rad(200.0), 1e-12);
    EXPECT_EQ(p.partner, 0);
    EXPECT_LT(p.phi_min, 0.0);
  }
}

TEST(Pursue, CooperationAngle) {
  EXPECT_NEAR(rad2deg(cooperation_angle(0)), 120.0, 1e-12);
  EXPECT_NEAR(rad2deg(cooperation_angle(1)), 120.0, 1e-12);
  EXPECT_NEAR(rad2deg(cooperation_angle(2)), 120.0, 1e-12);
  EXPECT_NEAR(rad2deg(cooperation_angle(3)), 90.0, 1e-12);
  EXPECT_NEAR(rad2deg(cooperation_angle(4)), 72.0, 1e-12);
}

TEST(Pursue, CloseNeighbourRotatesTheIdealByVarsigma) {
  // R_min 30° clockwise of R_i (seen from E): the ideal is on R_min's ray rotated 120° toward
  // R_i's side, at d_ie.
  const Vec2 e(0.0, 0.0);
  const Vec2 self = 2.5 * unit(deg2rad(40.0));
  const Neighbourhood n = make_neighbourhood(self, e, {{7, 2.0 * unit(deg2rad(10.0))}}, 3.0);
  const IdealPosition p = pursue_position(n, kZones);
  EXPECT_EQ(p.partner, 7);
  EXPECT_NEAR(rad2deg(p.phi_min), 30.0, 1e-9);
  EXPECT_NEAR(rad2deg(polar_angle(p.p, e)), 130.0, 1e-9);
  EXPECT_NEAR(p.p.norm(), 1.75, 1e-12);
}

TEST(Pursue, FarNeighbourLeavesTheOwnIntention) {
  // ϕ_min = 150° ≥ ς = 120°: Step 4.
  const Vec2 e(0.0, 0.0);
  const Vec2 self = 1.5 * unit(deg2rad(0.0));
  const Neighbourhood n = make_neighbourhood(self, e, {{2, 1.5 * unit(deg2rad(150.0))}}, 3.0);
  const IdealPosition p = pursue_position(n, kZones);
  EXPECT_EQ(p.partner, 0);
  EXPECT_NEAR(p.p.x(), 1.05, 1e-12);
  EXPECT_NEAR(p.p.y(), 0.0, 1e-12);
}

TEST(Pursue, MinimumAngleNeighbourIsTheOneConsidered) {
  // Three neighbours (ς = 90°): the one 20° away is R_min, rotated by 90° to R_i's side.
  const Vec2 e(3.0, -1.0);
  const Vec2 self = e + 2.0 * unit(deg2rad(0.0));
  const Neighbourhood n = make_neighbourhood(self, e,
                                             {{2, e + 1.5 * unit(deg2rad(100.0))},
                                              {3, e + 1.5 * unit(deg2rad(-20.0))},
                                              {4, e + 2.5 * unit(deg2rad(200.0))}},
                                             3.0);
  const IdealPosition p = pursue_position(n, kZones);
  EXPECT_EQ(p.partner, 3);
  EXPECT_NEAR(rad2deg(polar_angle(p.p, e)), 70.0, 1e-9);
  EXPECT_NEAR((p.p - e).norm(), 1.75, 1e-12);
}

TEST(Pursue, RotationSignPushesEachRobotToItsOwnSide) {
  const Vec2 e(0.0, 0.0);
  const Vec2 b = 2.0 * unit(0.0);
  EXPECT_EQ(rotation_sign(e, b, 2.0 * unit(deg2rad(30.0))), 1);    // R_i counter-clockwise
  EXPECT_EQ(rotation_sign(e, b, 2.0 * unit(deg2rad(-30.0))), -1);  // R_i clockwise
  EXPECT_EQ(rotation_sign(e, b, 3.0 * unit(0.0)), 1);              // on the ray: +1
  // Both robots of a close pair aim at their own side of the other: neither crosses.
  for (double gap : {5.0, 20.0, 60.0, 110.0}) {
    const Vec2 a = 2.0 * unit(deg2rad(10.0));
    const Vec2 c = 2.2 * unit(deg2rad(10.0 + gap));
    const IdealPosition pa = pursue_position(make_neighbourhood(a, e, {{2, c}}, 3.0), kZones);
    const IdealPosition pc = pursue_position(make_neighbourhood(c, e, {{1, a}}, 3.0), kZones);
    EXPECT_LT(cross(c - e, pa.p - e), 0.0) << gap;  // A's ideal stays clockwise of C
    EXPECT_GT(cross(a - e, pc.p - e), 0.0) << gap;  // C's ideal stays counter-clockwise of A
    EXPECT_NEAR(deg_between(pa.p, c, e), 120.0, 1e-9);
    EXPECT_NEAR(deg_between(pc.p, a, e), 120.0, 1e-9);
  }
}

TEST(Pursue, TwoRobotsSpreadApartToTheCooperationAngle) {
  // Iterate two robots that each step 0.1 toward their own ideal around a fixed evader: they
  // start 10° apart and end at least ς = 120° apart, each on the side it started on.
  const Vec2 e(0.5, 0.5);
  Vec2 a = e + 2.0 * unit(deg2rad(80.0));
  Vec2 c = e + 2.0 * unit(deg2rad(90.0));
  const double side0 = cross(a - e, c - e);
  for (int k = 0; k < 300; ++k) {
    const Vec2 ta = pursue_position(make_neighbourhood(a, e, {{2, c}}, 3.0), kZones).p;
    const Vec2 tc = pursue_position(make_neighbourhood(c, e, {{1, a}}, 3.0), kZones).p;
    const auto step = [](const Vec2& p, const Vec2& t) {
      const Vec2 d = t - p;
      return d.norm() <= 0.1 ? t : Vec2(p + 0.1 * d.normalized());
    };
    a = step(a, ta);
    c = step(c, tc);
    ASSERT_GT(cross(a - e, c - e) * side0, 0.0) << "crossed at step " << k;
  }
  EXPECT_GE(deg_between(a, c, e), 120.0 - 1e-6);
  EXPECT_NEAR((a - e).norm(), 1.05, 1e-9);
  EXPECT_NEAR((c - e).norm(), 1.05, 1e-9);
}

TEST(CatchMotion, AloneHeadsStraightForTheEvader) {
  const Vec2 e(1.0, 1.0);
  const IdealPosition p = catch_position(make_neighbourhood(Vec2(0.0, 0.0), e, {}, 3.0), kZones);
  EXPECT_EQ(p.p, e);
}

TEST(CatchMotion, OnePartnerCooperatesAtTheCatchRadius) {
  // B8a: pursue Steps 1–4 with d_ie = r_c.
  const Vec2 e(0.0, 0.0);
  const Vec2 self = 1.0 * unit(deg2rad(50.0));
  const IdealPosition p =
      catch_position(make_neighbourhood(self, e, {{2, 1.0 * unit(deg2rad(0.0))}}, 3.0), kZones);
  EXPECT_NEAR(p.p.norm(), 0.5, 1e-12);
  EXPECT_NEAR(rad2deg(polar_angle(p.p, e)), 120.0, 1e-9);
  EXPECT_EQ(p.partner, 2);
}

TEST(CatchMotion, GroupClosesOnItsOwnRayToTheCatchRadius) {
  const Vec2 e(2.0, -1.0);
  const Vec2 self = e + 1.0 * unit(deg2rad(200.0));
  const IdealPosition p = catch_position(
      make_neighbourhood(self, e, {{2, e + unit(deg2rad(80.0))}, {3, e + unit(deg2rad(320.0))}},
                         3.0),
      kZones);
  EXPECT_NEAR((p.p - e).norm(), 0.5, 1e-12);
  EXPECT_NEAR(wrap_2pi(polar_angle(p.p, e)), deg2rad(200.0), 1e-12);
}
