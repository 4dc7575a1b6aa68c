// Labels such as (A9) are the decisions listed in docs/decisions.md.
#include "strategies/direction_optimizer.h"

#include <algorithm>
#include <cmath>

namespace hunt {

const schema::ParamTable<PlannerParams>& PlannerParams::table() {
  using namespace schema;
  using P = PlannerParams;
  static const ParamTable<P> t = {
      field(&P::d_safe,
            number("d_safe", 0.0, true, kInf, false,
                   "direction-optimization safety distance D_safe (eq. 2; bcsla Table I: 0.3)")),
      field(&P::zeta_rmax_deg, number("zeta_rmax_deg", 0.0, true, 180.0, false,
                                      "maximum turn per step, degrees (eq. 6; bcsla Table I: 90)")),
  };
  return t;
}

namespace {

// Endpoint distances this close count as equal, so that symmetric scenes resolve by the
// tie rule rather than by rounding.
constexpr double kTieEps = 1e-12;

// The list operations below serve both std::vector (the tested public API) and the
// allocation-free IntervalSet the planner uses each tick, with the same arithmetic.
template <class Out>
void push_clipped(Out& out, double lo, double hi, double zeta_rmax) {
  lo = std::max(lo, -zeta_rmax);
  hi = std::min(hi, zeta_rmax);
  if (lo <= hi) out.push_back({lo, hi});
}

// Cases 2 and 3 of θ(t) into `out`; false for case 1 (every turn allowed, nothing added).
template <class Out>
bool restricted_set(double rho_a, double rho_t, int t, double d_safe, double zeta_rmax, Out& out) {
  // Case 1: V ≥ 1, every point of the arc is far enough whatever θ (A9: |ρ_a − ρ_t|).
  if (std::abs(rho_a - rho_t) >= d_safe) return false;
  // Case 2: V < −1, even the farthest direction is too close.
  if (rho_a + rho_t < d_safe) return true;
  // Case 3: here ρ_a, ρ_t > 0 and V ∈ [−1, 1); clamp only against rounding.
  const double V =
      (rho_a * rho_a + rho_t * rho_t - d_safe * d_safe) / (2.0 * rho_a * rho_t);  // eq. 4
  const double alpha = std::acos(std::clamp(V, -1.0, 1.0));                       // eq. 5
  // The allowed arc [θ_hi + α, θ_lo − α + 2π] has length 16π/9 − 2α.
  if (alpha > 8.0 * kPi / 9.0) return true;
  const double shift = 2.0 * kPi * t / 9.0;
  push_clipped(out, alpha - 25.0 * kPi / 9.0 + shift, -alpha - kPi + shift, zeta_rmax);  // eq. 6
  push_clipped(out, alpha - 7.0 * kPi / 9.0 + shift, -alpha + kPi + shift, zeta_rmax);   // eq. 6
  return true;
}

template <class A, class B, class Out>
void intersect_into(const A& a, const B& b, Out& out) {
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
}

template <class C>
double nearest_in(const C& omega, double theta) {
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

}  // namespace

double wrap_angle(double a) { return -wrap_pi(-a); }

std::vector<Interval> sector_feasible_set(double rho_a, double rho_t, int t, double d_safe,
                                          double zeta_rmax) {
  std::vector<Interval> out;
  if (!restricted_set(rho_a, rho_t, t, d_safe, zeta_rmax, out))
    out.push_back({-zeta_rmax, zeta_rmax});
  return out;
}

bool sector_feasible_set(double rho_a, double rho_t, int t, double d_safe, double zeta_rmax,
                         IntervalSet& out) {
  out.clear();
  return restricted_set(rho_a, rho_t, t, d_safe, zeta_rmax, out);
}

std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> out;
  intersect_into(a, b, out);
  return out;
}

void feasible_rotations(const SectorScan& scan, double rho_a, double d_safe, double zeta_rmax,
                        IntervalSet& omega) {
  omega.clear();
  omega.push_back({-zeta_rmax, zeta_rmax});
  IntervalSet theta_t, next;
  for (int t = 0; t < kSectors && !omega.empty(); ++t) {
    const SectorReading& s = scan.sectors[static_cast<std::size_t>(t)];
    const double rho_t = s.hit ? s.distance : scan.range;
    // Case 1 leaves Ω unchanged (Ω ⊆ [−ζ_rmax, ζ_rmax]), exactly: skip the ∩.
    if (!sector_feasible_set(rho_a, rho_t, t, d_safe, zeta_rmax, theta_t)) continue;
    next.clear();
    intersect_into(omega, theta_t, next);  // eq. 7
    omega = next;
  }
}

std::vector<Interval> feasible_rotations(const SectorScan& scan, double rho_a, double d_safe,
                                         double zeta_rmax) {
  IntervalSet omega;
  feasible_rotations(scan, rho_a, d_safe, zeta_rmax, omega);
  return std::vector<Interval>(omega.begin(), omega.end());
}

double nearest_rotation(const std::vector<Interval>& omega, double theta) {
  return nearest_in(omega, theta);
}
double nearest_rotation(const IntervalSet& omega, double theta) { return nearest_in(omega, theta); }

double step_toward(double rho_r, double v_max) { return std::max(0.0, std::min(v_max, rho_r)); }

Motion optimize_direction(const SectorScan& scan, double rho_r, double theta_r, double rho_a,
                          double d_safe, double zeta_rmax) {
  IntervalSet omega;
  feasible_rotations(scan, rho_a, d_safe, zeta_rmax, omega);
  if (omega.empty()) return Motion{-zeta_rmax, 0.0, false};    // eq. 8: turn right, stay
  const double aim = rho_r > 0.0 ? wrap_angle(theta_r) : 0.0;  // A10b
  return Motion{nearest_rotation(omega, aim), rho_a, true};    // eq. 8
}

Motion DirectionOptimizer::plan(const SectorScan& scan, double rho_r, double theta_r,
                                double rho_a) const {
  return optimize_direction(scan, rho_r, theta_r, rho_a, d_safe_, zeta_rmax_);
}

}  // namespace hunt
