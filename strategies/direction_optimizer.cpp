#include "strategies/direction_optimizer.h"

#include <algorithm>
#include <cmath>

namespace hunt {

namespace {

// Endpoint distances this close count as equal, so that symmetric scenes resolve by the
// tie rule rather than by rounding.
constexpr double kTieEps = 1e-12;

void push_clipped(std::vector<Interval>& out, double lo, double hi, double zeta_rmax) {
  lo = std::max(lo, -zeta_rmax);
  hi = std::min(hi, zeta_rmax);
  if (lo <= hi) out.push_back({lo, hi});
}

}  // namespace

double wrap_angle(double a) { return -wrap_pi(-a); }

std::vector<Interval> sector_feasible_set(double rho_a, double rho_t, int t, double d_safe,
                                          double zeta_rmax) {
  std::vector<Interval> out;
  // Case 1: V ≥ 1, every point of the arc is far enough whatever θ (A9: |ρ_a − ρ_t|).
  if (std::abs(rho_a - rho_t) >= d_safe) {
    out.push_back({-zeta_rmax, zeta_rmax});
    return out;
  }
  // Case 2: V < −1, even the farthest direction is too close.
  if (rho_a + rho_t < d_safe) return out;
  // Case 3: here ρ_a, ρ_t > 0 and V ∈ [−1, 1); clamp only against rounding.
  const double V = (rho_a * rho_a + rho_t * rho_t - d_safe * d_safe) / (2.0 * rho_a * rho_t);  // eq. 4
  const double alpha = std::acos(std::clamp(V, -1.0, 1.0));                                   // eq. 5
  // The allowed arc [θ_hi + α, θ_lo − α + 2π] has length 16π/9 − 2α.
  if (alpha > 8.0 * kPi / 9.0) return out;
  const double shift = 2.0 * kPi * t / 9.0;
  push_clipped(out, alpha - 25.0 * kPi / 9.0 + shift, -alpha - kPi + shift, zeta_rmax);  // eq. 6
  push_clipped(out, alpha - 7.0 * kPi / 9.0 + shift, -alpha + kPi + shift, zeta_rmax);   // eq. 6
  return out;
}

std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].lo, b[j].lo);
    const double hi = std::min(a[i].hi, b[j].hi);
    if (lo <= hi) out.push_back({lo, hi});
    if (a[i].hi < b[j].hi)
      ++i;
    else
      ++j;
  }
  return out;
}

std::vector<Interval> feasible_rotations(const SectorScan& scan, double rho_a, double d_safe,
                                         double zeta_rmax) {
  std::vector<Interval> omega{{-zeta_rmax, zeta_rmax}};
  for (int t = 0; t < kSectors && !omega.empty(); ++t) {
    const SectorReading& s = scan.sectors[static_cast<std::size_t>(t)];
    const double rho_t = s.hit ? s.distance : scan.range;
    omega = intersect(omega, sector_feasible_set(rho_a, rho_t, t, d_safe, zeta_rmax));  // eq. 7
  }
  return omega;
}

double nearest_rotation(const std::vector<Interval>& omega, double theta) {
  double best = 0.0;
  double best_d = -1.0;
  for (const Interval& iv : omega) {  // ascending, so a tie keeps the smaller θ (A10a)
    const double c = std::clamp(theta, iv.lo, iv.hi);
    const double d = std::abs(c - theta);
    if (best_d < 0.0 || d < best_d - kTieEps) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

double step_toward(double rho_r, double v_max) { return std::max(0.0, std::min(v_max, rho_r)); }

Motion optimize_direction(const SectorScan& scan, double rho_r, double theta_r, double rho_a,
                          double d_safe, double zeta_rmax) {
  const std::vector<Interval> omega = feasible_rotations(scan, rho_a, d_safe, zeta_rmax);
  if (omega.empty()) return Motion{-zeta_rmax, 0.0, false};  // eq. 8: turn right, stay
  const double aim = rho_r > 0.0 ? wrap_angle(theta_r) : 0.0;  // A10b
  return Motion{nearest_rotation(omega, aim), rho_a, true};    // eq. 8
}

Motion DirectionOptimizer::plan(const SectorScan& scan, double rho_r, double theta_r,
                                double rho_a) const {
  return optimize_direction(scan, rho_r, theta_r, rho_a, d_safe_, zeta_rmax_);
}

}  // namespace hunt
