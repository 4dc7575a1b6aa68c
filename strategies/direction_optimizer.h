// Direction optimization (bcsla §4.6, eqs 2–8; lilcs eqs 1–4): the collision-free
// turn and step that keeps D_safe from every sector's detecting border. Pure functions;
// angles are in the robot's own frame Σ_Ri (pole = centre, axis = heading).
// Labels such as (A10a) are the decisions listed in docs/decisions.md.
#pragma once

#include <vector>

#include "hunt/motion.h"
#include "hunt/sensing.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/interval_set.h"
#include "strategies/param_fields.h"

namespace hunt {

// The optimizer's two parameters, read from the team strategy's (every strategy whose robots
// it steers lists them); a team without them gets these defaults.
struct PlannerParams {
  double d_safe = 0.3;          // D_safe, eq. 2 (bcsla Table I: r + v_max)
  double zeta_rmax_deg = 90.0;  // ζ_rmax, eq. 6, degrees (bcsla Table I: π/2)
  double zeta_rmax() const { return deg2rad(zeta_rmax_deg); }
  // The parameter table (catalog entries, these members' defaults); from() reads the team's
  // parameter map through it, missing keys keeping the defaults above.
  static const schema::ParamTable<PlannerParams>& table();
  static PlannerParams from(const Params& p) { return schema::from_params(table(), p); }
};

// Maps an angle into (−π, π], where θ_r and β live; core's wrap_pi is [−π, π).
double wrap_angle(double a);

// θ(t): the turns θ ∈ [−ζ_rmax, ζ_rmax] whose next position (rho_a, θ) stays ≥ d_safe from
// every point of sector t's detecting border at radius rho_t (eqs 3–6, cases 1–3).
// Sorted ascending, disjoint; empty when the sector blocks every turn.
std::vector<Interval> sector_feasible_set(double rho_a, double rho_t, int t, double d_safe,
                                          double zeta_rmax);

// The same into `out`; returns false in case 1 (every turn allowed, `out` left empty), so
// eq. 7 can skip the sector: ∩ with [−ζ_rmax, ζ_rmax] leaves Ω as it is.
bool sector_feasible_set(double rho_a, double rho_t, int t, double d_safe, double zeta_rmax,
                         IntervalSet& out);

// Intersection of two sorted, disjoint interval lists (the ∩ of eq. 7).
std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b);

// Ω = ∩_t θ(t) over a scan (eq. 7). A sector with hit = false uses ρ_t = scan.range (s_max):
// the paper's sensor reports s_max when nothing is detected.
std::vector<Interval> feasible_rotations(const SectorScan& scan, double rho_a, double d_safe,
                                         double zeta_rmax);
// The same into `omega`, allocation-free.
void feasible_rotations(const SectorScan& scan, double rho_a, double d_safe, double zeta_rmax,
                        IntervalSet& omega);

// The point of Ω closest to `theta` (|θ − theta| minimal); ties → the smaller θ (A10a).
// Ω must not be empty.
double nearest_rotation(const std::vector<Interval>& omega, double theta);
double nearest_rotation(const IntervalSet& omega, double theta);

// ρ_a = min(v_max, ρ_r): the step toward an ideal position, never overshooting it (A8).
double step_toward(double rho_r, double v_max);

// Eq. 8: β = θ_min, the turn in Ω closest to wrap(θ_r), and step rho_a. ρ_r = 0 (θ_r
// undefined) aims at θ = 0 (A10b). Ω empty → {β = −ζ_rmax, step 0, feasible = false}.
Motion optimize_direction(const SectorScan& scan, double rho_r, double theta_r, double rho_a,
                          double d_safe, double zeta_rmax);

class DirectionOptimizer final : public MotionPlanner {
 public:
  DirectionOptimizer(double d_safe, double zeta_rmax) : d_safe_(d_safe), zeta_rmax_(zeta_rmax) {}
  explicit DirectionOptimizer(const PlannerParams& p)
      : DirectionOptimizer(p.d_safe, p.zeta_rmax()) {}
  Motion plan(const SectorScan& scan, double rho_r, double theta_r, double rho_a) const override;
  std::unique_ptr<MotionPlanner> clone() const override {
    return std::make_unique<DirectionOptimizer>(*this);
  }
  double d_safe() const { return d_safe_; }
  double zeta_rmax() const { return zeta_rmax_; }

 private:
  double d_safe_;
  double zeta_rmax_;
};

}  // namespace hunt
