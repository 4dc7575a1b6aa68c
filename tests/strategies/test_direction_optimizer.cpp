// Direction optimization (bcsla §4.6, eqs 2–8).
// Labels such as (A10a) are the decisions listed in docs/decisions.md.
#include "strategies/direction_optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <utility>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/sensing.h"

namespace hunt {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kRange = 3.0;

// A scan with the given (sector, distance) hits; every other sector reports nothing.
SectorScan scan_of(std::initializer_list<std::pair<int, double>> hits, double range = kRange) {
  SectorScan s = empty_scan(range);
  for (const auto& [t, rho] : hits) {
    auto& r = s.sectors[static_cast<std::size_t>(t)];
    r.hit = true;
    r.distance = rho;
    r.what = HitKind::Obstacle;
  }
  return s;
}

// Exact distance from point p to the arc of radius rho_t spanning sector t, computed in
// cartesian coordinates (independent of eq. 4's cosine form).
double point_to_arc(const Vec2& p, double rho_t, int t) {
  const double lo = sector_lo(t), hi = sector_hi(t);
  const Vec2 a = rho_t * unit(lo), b = rho_t * unit(hi);
  double d = std::min((p - a).norm(), (p - b).norm());
  if (p.norm() > 0.0) {
    const double ang = std::atan2(p.y(), p.x());
    // Inside the sector: the nearest circle point lies on the ray through p.
    double rel = std::fmod(ang - lo, kTwoPi);
    if (rel < 0) rel += kTwoPi;
    if (rel <= hi - lo) d = std::min(d, std::abs(p.norm() - rho_t));
  } else {
    d = rho_t;
  }
  return d;
}

bool in_set(const std::vector<Interval>& set, double theta) {
  for (const auto& iv : set)
    if (theta >= iv.lo && theta <= iv.hi) return true;
  return false;
}

TEST(SectorFeasibleSet, WorkedExampleSectorAhead) {
  // ρ_a = 0.1, ρ_t = 0.35, D_safe = 0.3: V = 0.607143, α = 52.617°.
  const double V = (0.01 + 0.35 * 0.35 - 0.09) / (2 * 0.1 * 0.35);
  EXPECT_NEAR(V, 0.607143, 1e-6);
  EXPECT_NEAR(std::acos(V) / kDeg, 52.617, 1e-3);
  const auto s4 = sector_feasible_set(0.1, 0.35, 4, 0.3, kPi / 2);
  ASSERT_EQ(s4.size(), 2u);
  EXPECT_NEAR(s4[0].lo / kDeg, -90.0, 1e-9);
  EXPECT_NEAR(s4[0].hi / kDeg, -72.617, 1e-3);
  EXPECT_NEAR(s4[1].lo / kDeg, 72.617, 1e-3);
  EXPECT_NEAR(s4[1].hi / kDeg, 90.0, 1e-9);
}

TEST(SectorFeasibleSet, WorkedExampleSectorFive) {
  const auto s5 = sector_feasible_set(0.1, 0.35, 5, 0.3, kPi / 2);
  ASSERT_EQ(s5.size(), 1u);
  EXPECT_NEAR(s5[0].lo / kDeg, -90.0, 1e-9);
  EXPECT_NEAR(s5[0].hi / kDeg, -32.617, 1e-3);
  // Unclipped, the same sector allows [−247.383°, −32.617°] ∪ [112.617°, 327.383°].
  const auto wide = sector_feasible_set(0.1, 0.35, 5, 0.3, 4 * kPi);
  ASSERT_EQ(wide.size(), 2u);
  EXPECT_NEAR(wide[0].lo / kDeg, -247.383, 1e-3);
  EXPECT_NEAR(wide[0].hi / kDeg, -32.617, 1e-3);
  EXPECT_NEAR(wide[1].lo / kDeg, 112.617, 1e-3);
  EXPECT_NEAR(wide[1].hi / kDeg, 327.383, 1e-3);
}

TEST(SectorFeasibleSet, CasesOneAndTwo) {
  // Case 1: |ρ_a − ρ_t| ≥ D_safe, the sector does not constrain.
  const auto far = sector_feasible_set(0.1, 3.0, 4, 0.3, kPi / 2);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_DOUBLE_EQ(far[0].lo, -kPi / 2);
  EXPECT_DOUBLE_EQ(far[0].hi, kPi / 2);
  EXPECT_EQ(sector_feasible_set(0.0, 0.3, 2, 0.3, kPi / 2).size(), 1u);  // ρ_a = 0, ρ_t = D_safe
  // Case 2: ρ_a + ρ_t < D_safe, nothing is allowed.
  EXPECT_TRUE(sector_feasible_set(0.1, 0.15, 0, 0.3, kPi / 2).empty());
  EXPECT_TRUE(sector_feasible_set(0.0, 0.29, 0, 0.3, kPi / 2).empty());
}

TEST(SectorFeasibleSet, AlphaAboveEightNinthsPiIsEmpty) {
  // Sector 0 (behind, [−180°, −140°]): its allowed arc [θ_hi + α, θ_lo − α + 2π] is in front.
  const double a_open = std::acos((0.01 + 0.205 * 0.205 - 0.09) / (2 * 0.1 * 0.205));
  ASSERT_LT(a_open, 8 * kPi / 9);
  const auto open = sector_feasible_set(0.1, 0.205, 0, 0.3, kPi / 2);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_NEAR(open[0].lo, -140 * kDeg + a_open, 1e-12);
  EXPECT_NEAR(open[0].hi, -180 * kDeg - a_open + kTwoPi, 1e-12);
  const double a_shut = std::acos((0.01 + 0.202 * 0.202 - 0.09) / (2 * 0.1 * 0.202));
  ASSERT_GT(a_shut, 8 * kPi / 9);
  EXPECT_TRUE(sector_feasible_set(0.1, 0.202, 0, 0.3, kPi / 2).empty());
}

TEST(SectorFeasibleSet, MatchesBruteForcePointToArcDistance) {
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int checked = 0, inside = 0, outside = 0, mismatches = 0;
  for (int n = 0; n < 300000; ++n) {
    const double rho_a = 0.4 * u01(gen);
    const double rho_t = 1.2 * u01(gen);
    const double d_safe = 0.05 + 0.45 * u01(gen);
    const double zeta = kPi * (0.05 + 0.95 * u01(gen));
    const int t = static_cast<int>(u01(gen) * kSectors) % kSectors;
    const double theta = zeta * (2 * u01(gen) - 1);
    const double d = point_to_arc(rho_a * unit(theta), rho_t, t);
    if (std::abs(d - d_safe) < 1e-9) continue;  // on the border: rounding decides
    const bool expect = d >= d_safe;
    const bool got = in_set(sector_feasible_set(rho_a, rho_t, t, d_safe, zeta), theta);
    if (expect != got) ++mismatches;
    ++checked;
    (expect ? inside : outside)++;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(checked, 290000);
  EXPECT_GT(inside, 50000);  // both outcomes are well represented
  EXPECT_GT(outside, 50000);
}

TEST(Intersect, SortedIntervalLists) {
  const std::vector<Interval> a{{-1.0, -0.5}, {0.0, 1.0}};
  const std::vector<Interval> b{{-0.7, 0.2}, {0.8, 2.0}};
  const auto c = intersect(a, b);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0].lo, -0.7);
  EXPECT_DOUBLE_EQ(c[0].hi, -0.5);
  EXPECT_DOUBLE_EQ(c[1].lo, 0.0);
  EXPECT_DOUBLE_EQ(c[1].hi, 0.2);
  EXPECT_DOUBLE_EQ(c[2].lo, 0.8);
  EXPECT_DOUBLE_EQ(c[2].hi, 1.0);
  EXPECT_TRUE(intersect(a, {{2.0, 3.0}}).empty());
}

TEST(FeasibleRotations, UnsensedSectorsUseTheSensingRange) {
  // A reading without a hit counts at s_max = scan.range, whatever its distance field says.
  SectorScan s = empty_scan(kRange);
  s.sectors[4].distance = 0.05;
  const auto omega = feasible_rotations(s, 0.1, 0.3, kPi / 2);
  ASSERT_EQ(omega.size(), 1u);
  EXPECT_DOUBLE_EQ(omega[0].lo, -kPi / 2);
  EXPECT_DOUBLE_EQ(omega[0].hi, kPi / 2);
  // A short sensing range: the object may sit on every 0.35 border, so nothing is free.
  EXPECT_TRUE(feasible_rotations(empty_scan(0.35), 0.1, 0.3, kPi / 2).empty());
}

TEST(OptimizeDirection, FreeSpaceKeepsTheIdealDirection) {
  const SectorScan s = empty_scan(kRange);
  const Motion m = optimize_direction(s, 2.0, 0.3, 0.1, 0.3, kPi / 2);
  EXPECT_TRUE(m.feasible);
  EXPECT_DOUBLE_EQ(m.beta, 0.3);
  EXPECT_DOUBLE_EQ(m.step, 0.1);
  EXPECT_NEAR(optimize_direction(s, 2.0, kTwoPi + 0.2, 0.1, 0.3, kPi / 2).beta, 0.2, 1e-12);
  EXPECT_NEAR(optimize_direction(s, 2.0, -0.7, 0.1, 0.3, kPi / 2).beta, -0.7, 1e-12);
}

TEST(OptimizeDirection, IdealBehindIsClippedToTheMaximumTurn) {
  const SectorScan s = empty_scan(kRange);
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, 2.5, 0.1, 0.3, kPi / 2).beta, kPi / 2);
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, -2.5, 0.1, 0.3, kPi / 2).beta, -kPi / 2);
  // θ_r in [0, 2π) as PolarFrame::polar gives it: 270° is a right turn.
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, 1.5 * kPi, 0.1, 0.3, kPi / 2).beta, -kPi / 2);
  // wrap() maps into (−π, π], so straight behind (±π) is +π and the turn is left.
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, kPi, 0.1, 0.3, kPi / 2).beta, kPi / 2);
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, -kPi, 0.1, 0.3, kPi / 2).beta, kPi / 2);
  EXPECT_DOUBLE_EQ(optimize_direction(s, 2.0, 2.5, 0.1, 0.3, kPi / 3).beta, kPi / 3);
}

TEST(OptimizeDirection, ObstacleAheadTurnsToTheNearestEndpoint) {
  const SectorScan s = scan_of({{4, 0.35}});
  const double edge = 20 * kDeg + std::acos((0.01 + 0.35 * 0.35 - 0.09) / (2 * 0.1 * 0.35));
  // Straight ahead: both endpoints are equally close, the right turn wins (A10a).
  Motion m = optimize_direction(s, 2.0, 0.0, 0.1, 0.3, kPi / 2);
  EXPECT_TRUE(m.feasible);
  EXPECT_NEAR(m.beta, -edge, 1e-12);
  EXPECT_DOUBLE_EQ(m.step, 0.1);
  EXPECT_NEAR(optimize_direction(s, 2.0, 0.01, 0.1, 0.3, kPi / 2).beta, edge, 1e-12);
  EXPECT_NEAR(optimize_direction(s, 2.0, -0.01, 0.1, 0.3, kPi / 2).beta, -edge, 1e-12);
  // Already outside the blocked band: unchanged.
  EXPECT_NEAR(optimize_direction(s, 2.0, 80 * kDeg, 0.1, 0.3, kPi / 2).beta, 80 * kDeg, 1e-12);
}

TEST(OptimizeDirection, NarrowGapBetweenTwoObstacles) {
  // Obstacles in sectors 3 and 5 at the distance that gives α = 15°: a gap [−5°, 5°] ahead.
  const double alpha = 15 * kDeg;
  const double rho_t =
      0.1 * std::cos(alpha) + std::sqrt(0.01 * std::cos(alpha) * std::cos(alpha) + 0.08);
  ASSERT_NEAR((0.01 + rho_t * rho_t - 0.09) / (0.2 * rho_t), std::cos(alpha), 1e-12);
  const SectorScan s = scan_of({{3, rho_t}, {5, rho_t}});
  const auto omega = feasible_rotations(s, 0.1, 0.3, kPi / 2);
  ASSERT_EQ(omega.size(), 3u);
  EXPECT_NEAR(omega[1].lo / kDeg, -5.0, 1e-9);
  EXPECT_NEAR(omega[1].hi / kDeg, 5.0, 1e-9);
  EXPECT_NEAR(optimize_direction(s, 2.0, 0.0, 0.1, 0.3, kPi / 2).beta, 0.0, 1e-12);
  EXPECT_NEAR(optimize_direction(s, 2.0, 30 * kDeg, 0.1, 0.3, kPi / 2).beta / kDeg, 5.0, 1e-9);
  EXPECT_NEAR(optimize_direction(s, 2.0, -30 * kDeg, 0.1, 0.3, kPi / 2).beta / kDeg, -5.0, 1e-9);
  EXPECT_NEAR(optimize_direction(s, 2.0, 60 * kDeg, 0.1, 0.3, kPi / 2).beta / kDeg, 75.0, 1e-9);
}

TEST(OptimizeDirection, EverythingBlockedTurnsRightWithoutMoving) {
  SectorScan s = empty_scan(kRange);
  for (int t = 0; t < kSectors; ++t) {
    s.sectors[static_cast<std::size_t>(t)].hit = true;
    s.sectors[static_cast<std::size_t>(t)].distance = 0.25;
  }
  Motion m = optimize_direction(s, 2.0, 0.4, 0.1, 0.3, kPi / 2);
  EXPECT_FALSE(m.feasible);
  EXPECT_DOUBLE_EQ(m.beta, -kPi / 2);
  EXPECT_DOUBLE_EQ(m.step, 0.0);
  m = optimize_direction(s, 2.0, 0.4, 0.1, 0.3, kPi / 3);
  EXPECT_FALSE(m.feasible);
  EXPECT_DOUBLE_EQ(m.beta, -kPi / 3);
}

TEST(OptimizeDirection, AtTheIdealPositionHoldsTheHeading) {
  // ρ_r = 0 leaves θ_r undefined: β = 0 (A10b), and ρ_a = min(v_max, 0) = 0 (A8).
  const double rho_a = step_toward(0.0, 0.1);
  EXPECT_DOUBLE_EQ(rho_a, 0.0);
  const Motion m = optimize_direction(scan_of({{4, 0.5}}), 0.0, 1.2, rho_a, 0.3, kPi / 2);
  EXPECT_TRUE(m.feasible);
  EXPECT_DOUBLE_EQ(m.beta, 0.0);
  EXPECT_DOUBLE_EQ(m.step, 0.0);
}

TEST(StepToward, NeverOvershootsTheIdealPosition) {
  EXPECT_DOUBLE_EQ(step_toward(0.05, 0.1), 0.05);
  EXPECT_DOUBLE_EQ(step_toward(2.0, 0.1), 0.1);
}

TEST(DirectionOptimizer, PlanUsesItsParameters) {
  const DirectionOptimizer opt(0.3, kPi / 3);
  const SectorScan s = empty_scan(kRange);
  const Motion m = opt.plan(s, 2.0, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(m.beta, kPi / 3);
  EXPECT_DOUBLE_EQ(m.step, 0.1);
  const DirectionOptimizer strict(0.5, kPi / 2);  // D_safe 0.5 > ρ_a + 0.35: blocked ahead
  EXPECT_FALSE(
      strict.plan(scan_of({{4, 0.35}, {3, 0.35}, {5, 0.35}, {2, 0.35}, {6, 0.35}}), 2.0, 0.0, 0.1)
          .feasible);
}

// Over random scenes: a feasible answer keeps D_safe from every point of every detecting
// border (sampled densely), stays within ±ζ_rmax, and no sampled feasible turn is closer
// to θ_r; an infeasible answer means no sampled turn is feasible.
TEST(OptimizeDirection, PropertyKeepsDSafeFromEveryBorder) {
  std::mt19937_64 gen(777);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  constexpr int kArc = 400;     // samples per border arc
  constexpr int kTurns = 1441;  // candidate turns for the optimality check
  const double d_safe = 0.3;
  int feasible = 0, blocked = 0;

  auto clearance = [&](const SectorScan& s, const Vec2& p) {
    double c = 1e9;
    for (int t = 0; t < kSectors; ++t) {
      const auto& r = s.sectors[static_cast<std::size_t>(t)];
      const double rho = r.hit ? r.distance : s.range;
      for (int k = 0; k <= kArc; ++k) {
        const double th = sector_lo(t) + (sector_hi(t) - sector_lo(t)) * k / kArc;
        c = std::min(c, (p - rho * unit(th)).norm());
      }
    }
    return c;
  };

  for (int n = 0; n < 2000; ++n) {
    SectorScan s = empty_scan(kRange);
    for (auto& r : s.sectors) {
      if (u01(gen) < 0.5) {
        r.hit = true;
        r.distance = 0.15 + 0.6 * u01(gen);
      }
    }
    const double rho_a = 0.1 * (0.05 + 0.95 * u01(gen));
    const double theta_r = kPi * (2 * u01(gen) - 1);
    const double zeta = n % 2 ? kPi / 2 : kPi * (0.2 + 0.8 * u01(gen));
    const Motion m = optimize_direction(s, 1.0, theta_r, rho_a, d_safe, zeta);
    if (m.feasible) {
      ++feasible;
      EXPECT_LE(std::abs(m.beta), zeta + 1e-12);
      EXPECT_DOUBLE_EQ(m.step, rho_a);
      EXPECT_GE(clearance(s, m.step * unit(m.beta)), d_safe - 1e-9) << "scene " << n;
    } else {
      ++blocked;
      EXPECT_DOUBLE_EQ(m.beta, -zeta);
      EXPECT_DOUBLE_EQ(m.step, 0.0);
    }
    // Optimality over a fine grid of turns, with the exact point-to-arc distance.
    const double best = m.feasible ? std::abs(m.beta - wrap_angle(theta_r)) : 1e9;
    for (int k = 0; k < kTurns; ++k) {
      const double th = -zeta + 2 * zeta * k / (kTurns - 1);
      double c = 1e9;
      for (int t = 0; t < kSectors; ++t) {
        const auto& r = s.sectors[static_cast<std::size_t>(t)];
        c = std::min(c, point_to_arc(rho_a * unit(th), r.hit ? r.distance : s.range, t));
      }
      if (c >= d_safe + 1e-9) {
        EXPECT_TRUE(m.feasible) << "scene " << n << " turn " << th;
        EXPECT_GE(std::abs(th - wrap_angle(theta_r)), best - 1e-9) << "scene " << n;
        if (!m.feasible) break;
      }
    }
  }
  EXPECT_GT(feasible, 50);
  EXPECT_GT(blocked, 20);
}

}  // namespace
}  // namespace hunt
