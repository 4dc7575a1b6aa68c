// Labels such as (C1) are the decisions listed in docs/decisions.md.
#include "strategies/ddr/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hunt::ddr {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
}  // namespace

// --- eqs 2–14 --------------------------------------------------------------------------

double max_turn_rate(double u3, double V_p, double b) {
  // Eqs 6–13 combined into eq. 14.
  return std::max(0.0, V_p - std::abs(u3)) / b;
}

bool in_control_set(double u3, double u4, double V_p, double b, double tol) {
  // Eq. 14: |u4| ≤ (V_p − |u3|)/b, which also implies |u3| ≤ V_p.
  return std::abs(u3) <= V_p + tol && std::abs(u4) <= (V_p - std::abs(u3)) / b + tol;
}

Controls clamp_to_rhombus(double u3, double u4, double V_p, double b) {
  Controls c;
  c.u3 = std::clamp(u3, -V_p, V_p);
  const double w = max_turn_rate(c.u3, V_p, b);
  c.u4 = std::clamp(u4, -w, w);
  return c;
}

void wheel_speeds(double u3, double u4, double b, double& w_r, double& w_l) {
  // Eq. 4: u4 = (w_r − u3)/b; eq. 5: u4 = (u3 − w_l)/b (R = 1).
  w_r = u3 + b * u4;
  w_l = u3 - b * u4;
}

// --- eqs 15–18 -------------------------------------------------------------------------

double rod_angle(const Vec2& evader, const Vec2& ddr) {
  // Eq. 15: (x_p, y_p) = (x_e, y_e) + L (cos φ, sin φ).
  return angle_of(ddr - evader);
}

double L_rate(double phi, double theta_p, double u1, double u2, double u3) {
  return u3 * std::cos(theta_p - phi) - u1 * std::cos(u2 - phi);
}

double rod_rate(double L, double phi, double theta_p, double u1, double u2, double u3) {
  return (u3 * std::sin(theta_p - phi) - u1 * std::sin(u2 - phi)) / L;
}

double u3_star(double phi, double theta_p, double u1, double u2) {
  // Eq. 16.
  const double c = std::cos(theta_p - phi);
  const double num = u1 * std::cos(u2 - phi);
  if (c == 0.0) return num == 0.0 ? 0.0 : sgn(num) * kInf;
  return num / c;
}

double phi_dot_star(double L, double phi, double theta_p, double u1, double u2) {
  // Eq. 17.
  return u1 * std::sin(theta_p - u2) / (L * std::cos(theta_p - phi));
}

double max_heading_rate(double u3s, double V_p, double b) {
  // Eq. 18.
  return (V_p - std::abs(u3s)) / b;
}

// --- eqs 19–22, 27 ---------------------------------------------------------------------

double evader_objective(double L, double phi, double theta_p, double u1, double u2,
                        const Bounds& k) {
  // |φ'| (eq. 17) − max|θ_p'| (eq. 18 with eq. 16's u3*).
  const double c = std::abs(std::cos(theta_p - phi));
  const double phidot = u1 * std::abs(std::sin(theta_p - u2)) / (L * c);
  const double u3s = u1 * std::abs(std::cos(u2 - phi)) / c;
  return phidot - (k.V_p - u3s) / k.b;
}

double u2_star(double L, double phi, double theta_p, double b) {
  // Eq. 19, atan2 form (C1). The branch is chosen by δ normalised to [0, 2π).
  const double r = b / L;
  const double delta = wrap_2pi(theta_p - phi);
  double psi;
  if (delta <= kPi)  // ψ4
    psi =
        std::atan2(-std::sin(phi) + r * std::cos(theta_p), -std::cos(phi) - r * std::sin(theta_p));
  else  // ψ3
    psi =
        std::atan2(-std::sin(phi) - r * std::cos(theta_p), -std::cos(phi) + r * std::sin(theta_p));
  return wrap_2pi(psi);
}

double g_eq22(double L, double phi, double theta_p, double b) {
  // Eq. 22 evaluated at eq. 19's u2*.
  const double r = b / L;
  const double u2 = u2_star(L, phi, theta_p, b);
  const double delta = wrap_2pi(theta_p - phi);
  const double s = delta <= kPi ? -1.0 : 1.0;
  return -std::cos(phi - u2) + s * r * std::sin(theta_p - u2);
}

double g_closed(double L, double delta, double b) {
  // Eq. 27 with |sin δ|: valid in every quadrant (C2).
  const double r = b / L;
  return std::sqrt(1.0 + 2.0 * r * std::abs(std::sin(delta)) + r * r);
}

// --- eqs 23–35, Remark 1 -----------------------------------------------------------------

double M(double L, double delta, const Bounds& k) {
  // Eq. 28 (sign of eq. 26), all quadrants (C2).
  return k.V_e * g_closed(L, delta, k.b) - k.V_p * std::abs(std::cos(delta));
}

double fold_delta(double delta) {
  return std::atan2(std::abs(std::sin(delta)), std::abs(std::cos(delta)));
}

double alignment_error(double delta) {
  double e = wrap_pi(delta);  // [−π, π)
  if (e > kPi / 2)
    e -= kPi;
  else if (e <= -kPi / 2)
    e += kPi;
  return e;
}

double L_o_star(const Bounds& k) {
  // Eq. 32.
  const double rho = k.rho();
  if (!(rho < 1.0)) return kInf;
  return rho * k.b / std::sqrt(1.0 - rho * rho);
}

double L_o_eff(const Bounds& k) { return std::max(L_o_star(k), k.b); }  // Remark 1

double delta_star_closed(double L, const Bounds& k) {
  // Square eq. 29 (both sides ≥ 0 on [0, π/2]) and solve the quadratic in s = sin δ:
  //   s² + 2ρ²κ s + ρ²(1 + κ²) − 1 = 0,  κ = b/L  ⇒  s = sqrt((1 − ρ²)(1 − ρ²κ²)) − ρ²κ.
  const double rho = k.rho();
  const double kap = k.b / L;
  if (!(rho < 1.0) || L < L_o_star(k)) return kNaN;
  const double s = std::sqrt((1.0 - rho * rho) * (1.0 - rho * rho * kap * kap)) - rho * rho * kap;
  return std::asin(std::clamp(s, 0.0, 1.0));
}

double delta_star_bisect(double L, const Bounds& k, int iterations) {
  // M(L, ·) is strictly increasing on [0, π/2] (both of its terms are), from
  // V_e sqrt(1 + κ²) − V_p (< 0 iff L > L_o*) to V_e (1 + κ) > 0.
  double lo = 0.0, hi = kPi / 2;
  if (M(L, lo, k) > 0.0) return kNaN;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (M(L, mid, k) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double delta_star_limit(const Bounds& k) { return std::acos(k.rho()); }  // eqs 34–35

// --- eq. 36 ------------------------------------------------------------------------------

double L_B_star(const Bounds& k, double epsilon, bool remark1_clamp) {
  return (remark1_clamp ? L_o_eff(k) : L_o_star(k)) + epsilon;
}

double T_star_geometric(const Bounds& k, double epsilon, bool remark1_clamp) {
  const double LB = L_B_star(k, epsilon, remark1_clamp);
  return LB * std::sin(delta_star_closed(LB, k)) / k.V_e;
}

double T_star(const Bounds& k, double epsilon, bool remark1_clamp) {
  // Eq. 36.
  return std::min(epsilon / (2.0 * k.V_p), T_star_geometric(k, epsilon, remark1_clamp));
}

double T_hat(double T_star_value, double L_C, double L_G, double V_p) {
  return std::min(T_star_value, std::abs(L_C - L_G) / (2.0 * V_p));
}

double step_ii_speed(double L_C, double L_G, double delta, double V_p) {
  // C3: the velocity component toward the OA is sgn(L_C − L_G)·V_p; the heading
  // points away from the OA at δ = 0 (cos δ > 0) and toward it at δ = π.
  const double facing_away = std::cos(delta) >= 0.0 ? 1.0 : -1.0;
  return -sgn(L_C - L_G) * facing_away * V_p;
}

bool theorem1_hypotheses(double L_I, double delta_I, double L_G, double epsilon, const Bounds& k,
                         bool remark1_clamp) {
  const double bound = L_B_star(k, epsilon, remark1_clamp) + epsilon;
  return M(L_I, delta_I, k) < 0.0 && L_I > bound && L_G > bound && L_G - epsilon >= 0.0 &&
         epsilon > 0.0;
}

// --- C4: step (i) -----------------------------------------------------------------------

bool aligned(double delta, double L, double V_e, double dt, double tol) {
  return std::abs(alignment_error(delta)) <= tol + 2.0 * V_e * dt / L;
}

double align_turn_rate(double delta, double phi_dot, double u3s, double dt, double V_p, double b,
                       double f) {
  // δ' = u4 − φ'; the target is e → 0 within one tick: u4 = φ' − e/dt, then eq. 14 at u3*.
  const double w = f * max_turn_rate(u3s, V_p, b);
  return std::clamp(phi_dot - alignment_error(delta) / dt, -w, w);
}

}  // namespace hunt::ddr
