// the DDR paper's analysis (strategies/ddr/analysis.h): every worked number of the paper's examples
// to its printed precision, Lemma 1's properties over random ρ and b, the closed forms
// against their definitions (δ* by bisection, g by eq. 22 at u2*), u2* against brute force,
// and the control rhombus of eq. 14.
#include <gtest/gtest.h>

#include <cmath>

#include "hunt/rng.h"
#include "strategies/ddr/analysis.h"

using namespace hunt;
using namespace hunt::ddr;

namespace {

const Bounds kPaper{1.0, 0.5, 1.0};  // V_p, V_e, b of both simulations
double deg(double r) { return rad2deg(r); }
double rad(double d) { return deg2rad(d); }

// The simulations' start: evader (1, 0), DDR (3, 0), θ_p = 40°, so L = 2, φ = 0, δ = 40°.
constexpr double kL0 = 2.0, kPhi0 = 0.0;
const double kTh0 = deg2rad(40.0);

}  // namespace

// --- the worked numbers of docs/decisions.md, row by row ------------------------------

TEST(DdrWorkedNumbers, CriticalDistanceAndRemark1) {
  EXPECT_NEAR(L_o_star(kPaper), 0.577350, 5e-7);  // eq. 32
  EXPECT_DOUBLE_EQ(L_o_eff(kPaper), 1.0);         // Remark 1: max(L_o*, b)
  EXPECT_NEAR(L_o_star(kPaper), 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(DdrWorkedNumbers, DeltaStarTable) {
  const struct {
    double L, delta_deg;
  } rows[] = {{0.75, 18.1897}, {1.0, 30.0000},  {1.2, 35.3757},  {1.25, 36.4218},
              {1.4, 39.0752},  {1.45, 39.8287}, {2.0, 45.5225},  {3.0, 50.4059},
              {5.0, 54.2608},  {10.0, 57.1340}, {100.0, 59.7135}};
  for (const auto& r : rows) {
    EXPECT_NEAR(deg(delta_star_closed(r.L, kPaper)), r.delta_deg, 5e-5) << "L = " << r.L;
    EXPECT_NEAR(deg(delta_star_bisect(r.L, kPaper)), r.delta_deg, 5e-5) << "L = " << r.L;
    // The two agree far beyond the printed digits (< 1e-6°).
    EXPECT_LT(std::abs(deg(delta_star_closed(r.L, kPaper) - delta_star_bisect(r.L, kPaper))), 1e-6);
  }
  EXPECT_NEAR(std::sin(delta_star_closed(1.0, kPaper)), 0.5, 1e-15);  // exact at L = b
  EXPECT_NEAR(deg(delta_star_limit(kPaper)), 60.0, 1e-12);            // acos 0.5
}

TEST(DdrWorkedNumbers, ManifoldValues) {
  EXPECT_NEAR(M(2.0, rad(40), kPaper), -0.078151, 5e-7);
  EXPECT_NEAR(M(1.25, 0.0, kPaper), -0.35969, 5e-6);
  EXPECT_NEAR(M(3.0, 0.0, kPaper), -0.47295, 5e-6);
  EXPECT_NEAR(M(1.0, 0.0, kPaper), -0.29289, 5e-6);
  // "The DDR controls, since 40° < δ*(2) = 45.52°".
  EXPECT_LT(rad(40), delta_star_closed(2.0, kPaper));
}

TEST(DdrWorkedNumbers, ControlsAtTheStart) {
  const double u2 = u2_star(kL0, kPhi0, kTh0, kPaper.b);
  EXPECT_NEAR(deg(u2), 163.835, 5e-4);  // eq. 19
  const double u3s = u3_star(kPhi0, kTh0, kPaper.V_e, u2);
  EXPECT_NEAR(u3s, -0.626899, 5e-7);                                             // eq. 16
  EXPECT_NEAR(phi_dot_star(kL0, kPhi0, kTh0, kPaper.V_e, u2), -0.271082, 5e-7);  // eq. 17
  EXPECT_NEAR(max_heading_rate(u3s, kPaper.V_p, kPaper.b), 0.373101, 5e-7);      // eq. 18
  // The cross-check of C2: |φ'| − max|θ_p'| = M/(b|cos δ|) = −0.10202 both ways.
  const double obj = evader_objective(kL0, kPhi0, kTh0, kPaper.V_e, u2, kPaper);
  EXPECT_NEAR(obj, -0.10202, 5e-6);
  EXPECT_NEAR(obj, M(kL0, kTh0 - kPhi0, kPaper) / (kPaper.b * std::cos(kTh0)), 1e-12);
}

TEST(DdrWorkedNumbers, SubMotionTimes) {
  // With Lo_eff = 1 (Remark 1's clamp, the default: C5).
  EXPECT_NEAR(L_B_star(kPaper, 0.2), 1.2, 1e-15);
  EXPECT_NEAR(deg(delta_star_closed(1.2, kPaper)), 35.3757, 5e-5);
  EXPECT_NEAR(T_star_geometric(kPaper, 0.2), 1.38944, 5e-6);
  EXPECT_NEAR(T_star(kPaper, 0.2), 0.1, 1e-15);
  // With the unclamped L_o* = 0.5774.
  EXPECT_NEAR(L_B_star(kPaper, 0.2, false), 0.77735, 5e-6);
  EXPECT_NEAR(deg(delta_star_closed(L_B_star(kPaper, 0.2, false), kPaper)), 19.9683, 5e-5);
  EXPECT_NEAR(T_star_geometric(kPaper, 0.2, false), 0.53093, 5e-6);
  EXPECT_NEAR(T_star(kPaper, 0.2, false), 0.1, 1e-15);
  // First T̂: Simulation 1 min(0.1, 0.75/2), Simulation 2 min(0.1, 1.0/2).
  EXPECT_NEAR(T_hat(0.1, 2.0, 1.25, 1.0), 0.1, 1e-15);
  EXPECT_NEAR(T_hat(0.1, 2.0, 3.0, 1.0), 0.1, 1e-15);
  EXPECT_NEAR(T_hat(0.1, 1.26, 1.25, 1.0), 0.005, 1e-12);  // inside the band: |L_C − L_G|/2V_p
  // Overshoot bound (eq. 41): (V_p + V_e) T̂ ≤ 0.15 < ε.
  EXPECT_NEAR((kPaper.V_p + kPaper.V_e) * T_star(kPaper, 0.2), 0.15, 1e-12);
  EXPECT_LT((kPaper.V_p + kPaper.V_e) * T_star(kPaper, 0.2), 0.2);
  // A nearly as fast evader makes the geometric term bind (ρ = 0.99, b = 0.1: 0.028 s).
  const Bounds fast{1.0, 0.99, 0.1};
  EXPECT_LT(T_star_geometric(fast, 0.2), 0.1);
  EXPECT_DOUBLE_EQ(T_star(fast, 0.2), T_star_geometric(fast, 0.2));
}

TEST(DdrWorkedNumbers, C5TheHypothesesRejectSimulation1OnlyWithTheClamp) {
  // L_B* + ε = 1.4 with Remark 1's clamp: L_G = 1.25 fails; 0.977 without it: it holds.
  EXPECT_FALSE(theorem1_hypotheses(2.0, rad(40), 1.25, 0.2, kPaper, true));
  EXPECT_TRUE(theorem1_hypotheses(2.0, rad(40), 1.25, 0.2, kPaper, false));
  EXPECT_TRUE(theorem1_hypotheses(2.0, rad(40), 3.0, 0.2, kPaper, true));
  EXPECT_FALSE(theorem1_hypotheses(2.0, rad(50), 3.0, 0.2, kPaper, true));  // M(2, 50°) > 0
}

// --- sign conventions --------------------------------------------------------------------

TEST(DdrConventions, C3StepTwoSpeedPointsTheRightWay) {
  // δ = 0: the heading points away from the OA, so approaching (L_C > L_G) is backwards.
  EXPECT_DOUBLE_EQ(step_ii_speed(2.0, 1.25, 0.0, 1.0), -1.0);
  EXPECT_DOUBLE_EQ(step_ii_speed(2.0, 3.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(step_ii_speed(2.0, 1.25, kPi, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(step_ii_speed(2.0, 3.0, -kPi, 1.0), -1.0);
  // And it really changes L that way: L' = u3 cos δ at a still evader.
  EXPECT_LT(L_rate(0.0, 0.0, 0.0, 0.0, step_ii_speed(2.0, 1.25, 0.0, 1.0)), 0.0);
  EXPECT_LT(L_rate(0.0, kPi, 0.0, 0.0, step_ii_speed(2.0, 1.25, kPi, 1.0)), 0.0);
  EXPECT_GT(L_rate(0.0, kPi, 0.0, 0.0, step_ii_speed(2.0, 3.0, kPi, 1.0)), 0.0);
}

TEST(DdrConventions, FoldAndAlignmentError) {
  EXPECT_NEAR(deg(fold_delta(rad(40))), 40, 1e-12);
  EXPECT_NEAR(deg(fold_delta(rad(140))), 40, 1e-12);
  EXPECT_NEAR(deg(fold_delta(rad(-140))), 40, 1e-12);
  EXPECT_NEAR(deg(fold_delta(rad(320))), 40, 1e-12);
  EXPECT_NEAR(deg(alignment_error(rad(40))), 40, 1e-12);
  EXPECT_NEAR(deg(alignment_error(rad(179))), -1, 1e-12);
  EXPECT_NEAR(deg(alignment_error(rad(-179))), 1, 1e-12);
  EXPECT_NEAR(deg(alignment_error(rad(361))), 1, 1e-12);
  EXPECT_NEAR(deg(alignment_error(rad(90))), 90, 1e-12);
  // The tolerance of a tick: tol + 2 V_e dt / L.
  EXPECT_TRUE(aligned(4.9e-5, 2.0, 0.5, 1e-4, 0.0));
  EXPECT_FALSE(aligned(5.1e-5, 2.0, 0.5, 1e-4, 0.0));
  EXPECT_TRUE(aligned(kPi + 1e-6, 2.0, 0.5, 0.0, 2e-6));
}

TEST(DdrConventions, C1U2StarIsTheFleeingAtan2Branch) {
  Rng rng(2, 1);
  for (int i = 0; i < 2000; ++i) {
    const double L = rng.uniform(0.3, 10), phi = rng.uniform(-7, 7), b = rng.uniform(0.2, 3);
    const double th = phi + rng.uniform(0, kTwoPi);
    const double u2 = u2_star(L, phi, th, b);
    ASSERT_LE(std::cos(u2 - phi), 1e-12) << "not the fleeing branch";
  }
  // A one-argument atan would give the other branch at the simulations' start: 343.8°.
  const double r = kPaper.b / kL0;
  const double atan_branch =
      std::atan((-std::sin(kPhi0) + r * std::cos(kTh0)) / (-std::cos(kPhi0) - r * std::sin(kTh0)));
  EXPECT_NEAR(deg(wrap_2pi(atan_branch)), 343.835, 5e-4);
  EXPECT_NEAR(deg(u2_star(kL0, kPhi0, kTh0, kPaper.b)), 163.835, 5e-4);
}

// --- closed forms against their definitions ----------------------------------------------

TEST(DdrClosedForms, U2StarMaximisesTheEvaderObjectiveByBruteForce) {
  Rng rng(3, 1);
  for (int i = 0; i < 60; ++i) {
    const Bounds k{1.0, rng.uniform(0.1, 0.9), rng.uniform(0.3, 3)};
    const double L = rng.uniform(0.5, 6), phi = rng.uniform(-kPi, kPi);
    double delta = rng.uniform(0, kTwoPi);
    if (std::abs(std::cos(delta)) < 0.05) delta += 0.2;  // keep eq. 16 finite
    const double th = phi + delta;
    double best = -1e300;
    for (int q = 0; q < 36000; ++q)
      best = std::max(best, evader_objective(L, phi, th, k.V_e, kTwoPi * q / 36000, k));
    const double u2 = u2_star(L, phi, th, k.b);
    const double at = evader_objective(L, phi, th, k.V_e, u2, k);
    ASSERT_GE(at, best - 1e-7) << i;
    ASSERT_NEAR(evader_objective(L, phi, th, k.V_e, u2 + kPi, k), at, 1e-12);  // C1: + π ties
    // |φ'| − max|θ_p'| = M/(b|cos δ|) at the optimum (eqs 21–28).
    ASSERT_NEAR(at, M(L, delta, k) / (k.b * std::abs(std::cos(delta))), 1e-9) << i;
  }
}

TEST(DdrClosedForms, GClosedFormEqualsEq22AtU2StarInEveryQuadrant) {
  Rng rng(4, 1);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double L = rng.uniform(0.2, 20), phi = rng.uniform(-7, 7), b = rng.uniform(0.1, 5);
    const double delta = rng.uniform(0, kTwoPi);
    worst = std::max(worst, std::abs(g_eq22(L, phi, phi + delta, b) - g_closed(L, delta, b)));
  }
  EXPECT_LT(worst, 1e-12);
  // Eq. 27 itself for δ ∈ [0, π]: sqrt(1 + (2b/L) sin δ + (b/L)²).
  EXPECT_NEAR(g_closed(2.0, rad(40), 1.0), std::sqrt(1.25 + std::sin(rad(40))), 1e-15);
}

TEST(DdrClosedForms, DeltaStarClosedFormEqualsBisection) {
  Rng rng(5, 1);
  for (int i = 0; i < 5000; ++i) {
    const double Vp = rng.uniform(0.5, 3);
    const Bounds kk{Vp, Vp * rng.uniform(0.01, 0.99), rng.uniform(0.05, 5)};
    const double L = L_o_star(kk) * (1.0 + rng.uniform(1e-6, 50.0));
    const double c = delta_star_closed(L, kk), b = delta_star_bisect(L, kk);
    ASSERT_TRUE(std::isfinite(c));
    ASSERT_NEAR(c, b, 1e-9) << "rho " << kk.rho() << " b " << kk.b << " L " << L;
    ASSERT_NEAR(M(L, c, kk), 0.0, 1e-12);  // it is the boundary M = 0 (eq. 29)
  }
  // Below L_o* there is no boundary in [0, π/2]: M > 0 everywhere there.
  EXPECT_TRUE(std::isnan(delta_star_closed(0.5, kPaper)));
  EXPECT_TRUE(std::isnan(delta_star_bisect(0.5, kPaper)));
  EXPECT_GT(M(0.5, 0.0, kPaper), 0.0);
}

// --- Lemma 1 as properties ---------------------------------------------------------------

TEST(DdrLemma1, PropertiesOverRandomRhoAndB) {
  Rng rng(6, 1);
  for (int i = 0; i < 300; ++i) {
    const double rho = rng.uniform(0.02, 0.98), b = rng.uniform(0.05, 5.0);
    const Bounds k{1.0, rho, b};
    const double Lo = L_o_star(k);
    const double limit = std::acos(rho);
    // 1. δ*(L_o*) = 0, with L_o* = ρb / sqrt(1 − ρ²).
    ASSERT_NEAR(Lo, rho * b / std::sqrt(1 - rho * rho), 1e-12);
    ASSERT_NEAR(delta_star_closed(Lo, k), 0.0, 1e-7);
    ASSERT_NEAR(M(Lo, 0.0, k), 0.0, 1e-12);
    // 2. strictly increasing; 4. bounded by acos ρ.
    double prev = -1.0;
    for (double f = 1.0 + 1e-3; f < 1e4; f *= 1.0 + rng.uniform(0.01, 0.5)) {
      const double d = delta_star_closed(Lo * f, k);
      ASSERT_GT(d, prev) << "rho " << rho << " b " << b << " L " << Lo * f;
      ASSERT_LT(d, limit);
      // The M < 0 region is below the curve, M > 0 above it.
      ASSERT_LT(M(Lo * f, 0.999 * d, k), 0.0);
      ASSERT_GT(M(Lo * f, std::min(kPi / 2, 1.001 * d + 1e-9), k), 0.0);
      prev = d;
    }
    // 3. → acos ρ as L → ∞ (eqs 34–35).
    ASSERT_NEAR(delta_star_closed(1e7 * b, k), limit, 1e-5);
  }
  // ρ → 1: L_o* → ∞; ρ → 0: L_o* → 0.
  EXPECT_GT(L_o_star({1.0, 0.9999, 1.0}), 50.0);
  EXPECT_LT(L_o_star({1.0, 1e-4, 1.0}), 1e-3);
  EXPECT_TRUE(std::isinf(L_o_star({1.0, 1.0, 1.0})));
}

// --- the control rhombus (eq. 14) ---------------------------------------------------------

TEST(DdrRhombus, ClampNeverLeavesEq14) {
  Rng rng(7, 1);
  for (int i = 0; i < 100000; ++i) {
    const double Vp = rng.uniform(0.1, 3), b = rng.uniform(0.05, 4);
    const double u3 = rng.uniform(-3 * Vp, 3 * Vp), u4 = rng.uniform(-5 * Vp / b, 5 * Vp / b);
    const Controls c = clamp_to_rhombus(u3, u4, Vp, b);
    ASSERT_TRUE(in_control_set(c.u3, c.u4, Vp, b, 1e-12)) << u3 << " " << u4;
    double wr, wl;
    wheel_speeds(c.u3, c.u4, b, wr, wl);  // eqs 2–5: |w_r|, |w_l| ≤ V_p
    ASSERT_LE(std::abs(wr), Vp * (1 + 1e-12));
    ASSERT_LE(std::abs(wl), Vp * (1 + 1e-12));
    if (in_control_set(u3, u4, Vp, b)) {  // inside: untouched
      ASSERT_EQ(c.u3, u3);
      ASSERT_EQ(c.u4, u4);
    }
    // Step (i)'s turn law always lands inside at u3* (when |u3*| ≤ V_p).
    const double u3s = rng.uniform(-Vp, Vp);
    const double w = align_turn_rate(rng.uniform(-kPi, kPi), rng.uniform(-5, 5), u3s,
                                     rng.uniform(1e-5, 0.1), Vp, b);
    ASSERT_TRUE(in_control_set(u3s, w, Vp, b, 1e-12));
  }
  // The vertices.
  EXPECT_TRUE(in_control_set(1.0, 0.0, 1.0, 2.0));
  EXPECT_TRUE(in_control_set(0.0, 0.5, 1.0, 2.0));
  EXPECT_FALSE(in_control_set(0.5, 0.26, 1.0, 2.0));
  EXPECT_FALSE(in_control_set(1.01, 0.0, 1.0, 2.0));
}

TEST(DdrRhombus, AlignTurnRateDoesNotOvershootWithinATick) {
  // Unsaturated, the law lands δ on 0 in one tick: e + (u4 − φ') dt = 0.
  const double dt = 1e-3, e = 1e-4, pd = 0.1;
  const double u4 = align_turn_rate(e, pd, 0.2, dt, 1.0, 1.0);
  EXPECT_NEAR(e + (u4 - pd) * dt, 0.0, 1e-15);
  // Saturated, it turns at the rhombus edge toward alignment.
  EXPECT_DOUBLE_EQ(align_turn_rate(rad(40), -0.271082, -0.626899, 1e-4, 1.0, 1.0), -0.373101);
  EXPECT_DOUBLE_EQ(align_turn_rate(rad(-40), 0.0, 0.5, 1e-4, 1.0, 1.0), 0.5);
  // A turn_rate fraction f scales the saturation only: f·(V_p − |u3*|)/b.
  EXPECT_DOUBLE_EQ(align_turn_rate(rad(-40), 0.0, 0.5, 1e-4, 1.0, 1.0, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(align_turn_rate(rad(40), 0.0, -0.2, 1e-4, 1.0, 2.0, 0.75), -0.3);
  EXPECT_DOUBLE_EQ(align_turn_rate(e, pd, 0.2, dt, 1.0, 1.0, 0.5), u4);  // unsaturated: as before
}

TEST(DdrRodKinematics, U3StarHoldsTheDistanceAndEq17IsTheRodRate) {
  Rng rng(8, 1);
  for (int i = 0; i < 1000; ++i) {
    const double L = rng.uniform(0.5, 5), phi = rng.uniform(-kPi, kPi);
    const double th = phi + rng.uniform(-1.3, 1.3), u1 = rng.uniform(0, 1),
                 u2 = rng.uniform(0, kTwoPi);
    const double u3s = u3_star(phi, th, u1, u2);
    ASSERT_NEAR(L_rate(phi, th, u1, u2, u3s), 0.0, 1e-12);
    ASSERT_NEAR(rod_rate(L, phi, th, u1, u2, u3s), phi_dot_star(L, phi, th, u1, u2), 1e-12);
  }
  EXPECT_TRUE(std::isinf(u3_star(0.0, kPi / 2, 0.5, 0.0)) ||
              std::abs(u3_star(0.0, kPi / 2, 0.5, 0.0)) > 1e12);
}
