// The catch judgement (lilcs §II-B Steps 1–4): true and false cases for
// n_Π = 2, 3, 4 in the even and odd forms, Γ membership (B4) and "there exists a base" (B5).
// Labels such as (B4) are the decisions listed in docs/decisions.md.
#include <gtest/gtest.h>

#include <vector>

#include "strategies/lilcs/catch_condition.h"
#include "strategies/lilcs/neighbourhood.h"

using namespace hunt;
using namespace hunt::lilcs;

namespace {

constexpr double kXNear = 1.25;
constexpr double kSMax = 3.0;

// R_i at polar (d_self, a_self) around an evader at `e`, the others at (d, angle) too.
struct Ring {
  Vec2 e = Vec2(0.7, -0.4);
  double rot = 0.0;  // rotation of the whole configuration (degrees)
  Vec2 at(double d, double deg) const { return e + d * unit(deg2rad(deg + rot)); }
};

Neighbourhood make(const Ring& g, double d_self, double a_self,
                   const std::vector<std::pair<double, double>>& others) {
  std::vector<Neighbour> seen;
  int id = 2;
  for (const auto& [d, a] : others) seen.push_back({id++, g.at(d, a)});
  return make_neighbourhood(g.at(d_self, a_self), g.e, seen, kSMax);
}

using R = CatchJudgement::Reason;

}  // namespace

TEST(CatchCondition, OnlyEvaluatedWithinXNear) {
  const Ring g;
  const CatchJudgement j = judge_catch(make(g, 1.3, 0, {}), kXNear);
  EXPECT_FALSE(j.may_catch);
  EXPECT_EQ(j.reason, R::OutsideNear);
  EXPECT_TRUE(judge_catch(make(g, 1.2, 0, {}), kXNear).may_catch);
}

TEST(CatchCondition, Step1AloneOrOnePartnerHasToCatch) {
  const Ring g;
  // N_Γ = 0 and N_Γ = 1 (n_Π = 2 with the partner inside x_near, or 1 with it outside).
  for (const auto& others : {std::vector<std::pair<double, double>>{},
                             std::vector<std::pair<double, double>>{{1.0, 20.0}},
                             std::vector<std::pair<double, double>>{{2.5, 20.0}}}) {
    const CatchJudgement j = judge_catch(make(g, 1.0, 0, others), kXNear);
    EXPECT_TRUE(j.may_catch);
    EXPECT_EQ(j.reason, R::Alone);
    EXPECT_LE(j.n_gamma, 1);
  }
}

TEST(CatchCondition, NPi2WithTwoNeighboursIsFalse) {
  // N_Γ = 2 but only one of them within x_near: n_Π = 2 → Step 2 says no, even facing
  // each other across the evader.
  const Ring g;
  const CatchJudgement j = judge_catch(make(g, 1.0, 0, {{1.0, 180.0}, {2.0, 90.0}}), kXNear);
  EXPECT_FALSE(j.may_catch);
  EXPECT_EQ(j.reason, R::TooFew);
  EXPECT_EQ(j.n_gamma, 2);
  EXPECT_EQ(j.n_pi, 2);
}

TEST(CatchCondition, GammaExcludesRobotsFarFromTheEvader) {
  // B4: a robot R_i sees but that is farther than S_max from the evader is not in Γ_i.
  const Ring g;
  const Neighbourhood n = make(g, 1.0, 0, {{1.0, 120.0}, {3.2, 240.0}});
  EXPECT_EQ(n.n_gamma(), 1);
  EXPECT_EQ(judge_catch(n, kXNear).reason, R::Alone);
}

TEST(CatchCondition, NPi3OddFormTrueWhenSpreadAround) {
  for (double rot : {0.0, 37.0, 200.0}) {
    Ring g;
    g.rot = rot;
    const CatchJudgement j = judge_catch(make(g, 1.0, 0, {{1.1, 120.0}, {0.9, 240.0}}), kXNear);
    EXPECT_TRUE(j.may_catch) << rot;
    EXPECT_EQ(j.reason, R::Enclosed);
    EXPECT_EQ(j.n_pi, 3);
  }
}

TEST(CatchCondition, NPi3OddFormFalseWhenOnOneSide) {
  for (double rot : {0.0, 37.0, 200.0}) {
    Ring g;
    g.rot = rot;
    const CatchJudgement j = judge_catch(make(g, 1.0, 0, {{1.1, 30.0}, {0.9, 60.0}}), kXNear);
    EXPECT_FALSE(j.may_catch) << rot;
    EXPECT_EQ(j.reason, R::NotEnclosed);
    EXPECT_EQ(j.n_pi, 3);
  }
}

TEST(CatchCondition, OddFrameAxisIsAlongTheBase) {
  const Ring g;
  const std::vector<Vec2> grp{g.at(1.0, 10.0), g.at(1.0, 130.0), g.at(1.0, 250.0)};
  const std::vector<double> l = base_angles(grp, g.e, 0);
  EXPECT_NEAR(l[0], 0.0, 1e-12);
  EXPECT_NEAR(l[1], deg2rad(120.0), 1e-12);
  EXPECT_NEAR(l[2], deg2rad(240.0), 1e-12);
  EXPECT_TRUE(rear_quadrants_covered(l));
}

TEST(CatchCondition, EvenFrameAxisIsTheInteriorBisectorWithTheNearest) {
  const Ring g;
  // Base at 0°, nearest at 60° (the others at 150° and 250°): the axis is at 30°.
  const std::vector<Vec2> grp{g.at(1.0, 0.0), g.at(1.0, 150.0), g.at(0.8, 60.0), g.at(1.2, 250.0)};
  EXPECT_NEAR(angle_of(base_axis(grp, g.e, 0)), deg2rad(30.0), 1e-12);
  const std::vector<double> l = base_angles(grp, g.e, 0);
  EXPECT_NEAR(l[0], deg2rad(330.0), 1e-12);
  EXPECT_NEAR(l[2], deg2rad(30.0), 1e-12);
  EXPECT_NEAR(l[1], deg2rad(120.0), 1e-12);
  EXPECT_NEAR(l[3], deg2rad(220.0), 1e-12);
}

TEST(CatchCondition, NPi4EvenFormTrueAtRightAngles) {
  for (double rot : {0.0, 10.0, 45.0, 300.0}) {
    Ring g;
    g.rot = rot;
    const CatchJudgement j =
        judge_catch(make(g, 1.0, 0, {{1.0, 90.0}, {1.1, 180.0}, {0.9, 270.0}}), kXNear);
    EXPECT_TRUE(j.may_catch) << rot;
    EXPECT_EQ(j.reason, R::Enclosed);
    EXPECT_EQ(j.n_pi, 4);
  }
}

TEST(CatchCondition, NPi4EvenFormFalseWhenOnOneSide) {
  for (double rot : {0.0, 10.0, 45.0, 300.0}) {
    Ring g;
    g.rot = rot;
    const CatchJudgement j =
        judge_catch(make(g, 1.0, 0, {{1.0, 25.0}, {1.1, 50.0}, {0.9, 80.0}}), kXNear);
    EXPECT_FALSE(j.may_catch) << rot;
    EXPECT_EQ(j.reason, R::NotEnclosed);
  }
}

TEST(CatchCondition, SomeBaseSufficesNotEveryBase) {
  // B5 ("there exists a robot R_base"): robots at 0° (R_i), 60°, 180° and 200°. Base 0°
  // (nearest 60°, axis 30°) gives Λ = {330°, 30°, 150°, 170°}: nothing in [180°, 270°), and
  // base 60° the same; base 180° (nearest 200°, axis 190°) gives {170°, 230°, 350°, 10°},
  // which holds. Every angle is at least 10° from a quadrant boundary.
  const Ring g;
  const Neighbourhood n = make(g, 1.0, 0, {{1.0, 60.0}, {1.0, 180.0}, {1.0, 200.0}});
  const std::vector<Vec2> grp = catch_group(n, kXNear);
  ASSERT_EQ(grp.size(), 4u);
  EXPECT_FALSE(rear_quadrants_covered(base_angles(grp, n.evader, 0)));
  EXPECT_FALSE(rear_quadrants_covered(base_angles(grp, n.evader, 1)));
  EXPECT_TRUE(rear_quadrants_covered(base_angles(grp, n.evader, 2)));
  const CatchJudgement j = judge_catch(n, kXNear);
  EXPECT_TRUE(j.may_catch);
  EXPECT_EQ(j.reason, R::Enclosed);
  EXPECT_EQ(j.base, 2);
}

TEST(CatchCondition, RobotsOutsideXNearAreNotInPi) {
  // Four robots in Γ ∪ {R_i}, one of them beyond x_near: Π has three members.
  const Ring g;
  const Neighbourhood n = make(g, 1.0, 0, {{1.0, 90.0}, {1.0, 180.0}, {1.6, 270.0}});
  EXPECT_EQ(catch_group(n, kXNear).size(), 3u);
  EXPECT_EQ(judge_catch(n, kXNear).n_pi, 3);
  EXPECT_EQ(judge_catch(n, kXNear).n_gamma, 3);
}

TEST(CatchCondition, JudgementIsFrameCovariant) {
  // The same configuration in any frame (rotated and translated) gets the same answer.
  const std::vector<std::vector<std::pair<double, double>>> cases{
      {{1.1, 120.0}, {0.9, 240.0}},
      {{1.1, 30.0}, {0.9, 60.0}},
      {{1.0, 90.0}, {1.1, 180.0}, {0.9, 270.0}},
      {{1.0, 60.0}, {1.0, 180.0}, {1.0, 200.0}},
      {{1.0, 25.0}, {1.1, 50.0}, {0.9, 80.0}}};
  for (const auto& c : cases) {
    Ring a;
    const bool ref = judge_catch(make(a, 1.0, 5.0, c), kXNear).may_catch;
    for (double rot : {13.0, 91.0, 179.0, 271.5}) {
      Ring b;
      b.rot = rot;
      b.e = Vec2(-40.0, 12.5);
      EXPECT_EQ(judge_catch(make(b, 1.0, 5.0, c), kXNear).may_catch, ref) << rot;
    }
  }
}
