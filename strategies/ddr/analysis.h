// ddr: a differential-drive robot (DDR) tracking an omnidirectional agent (OA) at a
// bounded variable distance. The paper's analysis as plain functions, each with its
// equation number. Conventions:
//   φ      the rod angle, from the OA to the DDR (eq. 15)
//   θ_p    the DDR heading (direction of forward motion, u3 > 0)
//   δ      θ_p − φ (eq. 25); δ = 0: the heading points away from the OA
//   (u1, u2) the OA's speed and direction; (u3, u4) the DDR's speed and turn rate
//   V_p, V_e the speed bounds, ρ = V_e / V_p < 1 (eq. 33); b half the wheel base; R = 1.
// Angles in radians, CCW positive. Nothing here keeps state.
// Labels such as (C1) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>

#include "hunt/geometry.h"

namespace hunt::ddr {

// The players' bounds.
struct Bounds {
  double V_p = 1.0;                         // DDR speed bound (paper: 1 m/s)
  double V_e = 0.5;                         // OA speed bound (paper: 0.5 m/s)
  double b = 1.0;                           // half the wheel base (paper: 1 m)
  double rho() const { return V_e / V_p; }  // eq. 33
};

// ---------------------------------------------------------------------------------------
// The DDR's control space: eqs 2–14.

// Eq. 14: the largest turn rate allowed at speed u3, (V_p − |u3|)/b (0 when |u3| ≥ V_p).
double max_turn_rate(double u3, double V_p, double b);
// Eq. 14: |u4| ≤ (V_p − |u3|)/b with |u3| ≤ V_p — the rhombus with vertices (±V_p, 0),
// (0, ±V_p/b). `tol` absorbs rounding when checking computed controls.
bool in_control_set(double u3, double u4, double V_p, double b, double tol = 0.0);
struct Controls {
  double u3 = 0.0;
  double u4 = 0.0;
};
// Eq. 14 as a clamp: u3 to [−V_p, V_p] first, then u4 to the rhombus at that u3 (the same
// rule as the engine's actuate(), so a clamped control is left unchanged by the engine).
Controls clamp_to_rhombus(double u3, double u4, double V_p, double b);
// Eqs 2–3 with R = 1: the wheel speeds of (u3, u4); both within ±V_p ⇔ eq. 14.
void wheel_speeds(double u3, double u4, double b, double& w_r, double& w_l);

// ---------------------------------------------------------------------------------------
// Rod kinematics (eq. 15 differentiated) and constant-distance tracking (eqs 16–18).

// Eq. 15: φ, the direction from the OA to the DDR.
double rod_angle(const Vec2& evader, const Vec2& ddr);
// L' = u3 cos(θ_p − φ) − u1 cos(u2 − φ).
double L_rate(double phi, double theta_p, double u1, double u2, double u3);
// φ' = (u3 sin(θ_p − φ) − u1 sin(u2 − φ)) / L  (general, any u3).
double rod_rate(double L, double phi, double theta_p, double u1, double u2, double u3);
// Eq. 16: u3* = u1 cos(u2 − φ) / cos(θ_p − φ), the speed that keeps L' = 0
// (±∞ at cos δ = 0).
double u3_star(double phi, double theta_p, double u1, double u2);
// Eq. 17: φ' = u1 sin(θ_p − u2) / (L cos(θ_p − φ)), the rod rate while u3 = u3*.
double phi_dot_star(double L, double phi, double theta_p, double u1, double u2);
// Eq. 18: max|θ_p'| = (V_p − |u3*|) / b (negative when |u3*| > V_p: tracking impossible).
double max_heading_rate(double u3s, double V_p, double b);

// ---------------------------------------------------------------------------------------
// The OA's optimal direction (eq. 19) and the function g (eqs 21–22, 27).

// |φ'| − max|θ_p'| for the OA playing (u1, u2) against u3 = u3* (eqs 17–18): the quantity
// the OA maximises.
double evader_objective(double L, double phi, double theta_p, double u1, double u2,
                        const Bounds& k);
// Eq. 19 with atan2 (C1): δ ∈ [0, π]: ψ4; δ ∈ (π, 2π): ψ3. This is the fleeing
// branch (cos(u2* − φ) ≤ 0: the OA moves away from the DDR); u2* + π is equally optimal.
// Returned in [0, 2π).
double u2_star(double L, double phi, double theta_p, double b);
// Eq. 22: g = −cos(φ − u2*) ∓ (b/L) sin(θ_p − u2*) (− for δ ∈ [0, π], + for (π, 2π)).
double g_eq22(double L, double phi, double theta_p, double b);
// Eq. 27, extended to all quadrants (C2): g = sqrt(1 + (2b/L)|sin δ| + (b/L)²).
double g_closed(double L, double delta, double b);

// ---------------------------------------------------------------------------------------
// The manifold M (eqs 23–28) and Lemma 1 (eqs 29–35), Remark 1.

// Eq. 28 for any δ (C2): M = V_e sqrt(1 + (2b/L)|sin δ| + (b/L)²) − V_p |cos δ|.
// M < 0: the DDR controls (it can hold L and align); M > 0: the OA can break tracking.
double M(double L, double delta, const Bounds& k);
// C2: δ folded onto the paper's quadrant, atan2(|sin δ|, |cos δ|) ∈ [0, π/2].
double fold_delta(double delta);
// The signed angle from the nearest alignment (δ ≡ 0 or δ ≡ π, C2) to δ, in
// (−π/2, π/2]: the heading error step (i) drives to zero.
double alignment_error(double delta);
// Eq. 32: L_o* = ρb / sqrt(1 − ρ²) = V_e b / sqrt(V_p² − V_e²) (+∞ when ρ ≥ 1).
double L_o_star(const Bounds& k);
// Remark 1: L_o* clamped to the robot, max(L_o*, b).
double L_o_eff(const Bounds& k);
// Lemma 1 in closed form (C9): sin δ*(L) = sqrt((1 − ρ²)(1 − ρ²k²)) − ρ²k, k = b/L.
// δ*(L) ∈ [0, acos ρ) for L ≥ L_o*; NaN for L < L_o* (no M = 0 in [0, π/2]: M > 0 there).
double delta_star_closed(double L, const Bounds& k);
// The same boundary by bisection of M(L, ·) on [0, π/2] (M is increasing in δ there).
double delta_star_bisect(double L, const Bounds& k, int iterations = 200);
// Lemma 1 property 3 (eqs 34–35): lim_{L→∞} δ*(L) = acos ρ.
double delta_star_limit(const Bounds& k);

// ---------------------------------------------------------------------------------------
// Theorem 1: the sub-motion times (eq. 36).

// L_B* = L_o + ε, where L_o is L_o_eff (Remark 1's clamp, the default: C5) or L_o*.
double L_B_star(const Bounds& k, double epsilon, bool remark1_clamp = true);
// Eq. 36: T* = min(ε / (2V_p), L_B* sin δ*(L_B*) / V_e).
double T_star(const Bounds& k, double epsilon, bool remark1_clamp = true);
// The second term of eq. 36 alone, L_B* sin δ*(L_B*) / V_e.
double T_star_geometric(const Bounds& k, double epsilon, bool remark1_clamp = true);
// Theorem 1 step (ii): T̂ = min(T*, |L_C − L_G| / (2V_p)).
double T_hat(double T_star_value, double L_C, double L_G, double V_p);
// C3: the step (ii) speed u3. V points toward the OA when L_C > L_G and away when
// L_C < L_G; at δ = 0 the heading points away from the OA, so u3 = −sgn(L_C − L_G)·V_p,
// and at δ = π, u3 = +sgn(L_C − L_G)·V_p. `delta` picks the nearest alignment.
double step_ii_speed(double L_C, double L_G, double delta, double V_p);
// Theorem 1's hypotheses: M(L_I, δ_I) < 0, L_I and L_G > L_B* + ε, L_G − ε ≥ 0.
// (C5: with Remark 1's clamp the paper's Simulation 1 does not satisfy them.)
bool theorem1_hypotheses(double L_I, double delta_I, double L_G, double epsilon, const Bounds& k,
                         bool remark1_clamp = true);

// ---------------------------------------------------------------------------------------
// Step (i)'s turn law (C4) and its end.

// "δ(L_C) = 0" on a time grid: |alignment_error(δ)| ≤ tol + 2 V_e dt / L. The DDR sees the
// evader's velocity one tick late, and within a tick the evader can move V_e dt in any
// direction, turning the rod by up to V_e dt / L away from the prediction either way; an
// evader that switches direction every tick (ddr-adversary does) keeps δ oscillating
// within that band, so a tolerance below it would never end step (i).
bool aligned(double delta, double L, double V_e, double dt, double tol);

// u4 = clip(φ' − e/dt, ±f·(V_p − |u3*|)/b), e = alignment_error(δ): the largest turn toward
// alignment within f (0 < f ≤ 1) of eq. 14's bound that does not overshoot within one
// tick. `phi_dot` is eq. 17's φ'. The paper does not give its turn law; f = 1 is the fastest.
double align_turn_rate(double delta, double phi_dot, double u3s, double dt, double V_p, double b,
                       double f = 1.0);

}  // namespace hunt::ddr
