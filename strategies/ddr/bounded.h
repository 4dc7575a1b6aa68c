// The pursuer strategy `ddr-bounded` (ddr, Theorem 1): a differential-drive robot
// drives the distance L to an omnidirectional evader into [L_goal − ε, L_goal + ε].
//
// Repeat, from the state observed at the start of each tick:
//   step (i)  (continuous) while δ is not aligned (δ ≢ 0, π within align_tol_deg): hold L
//             with u3 = u3* (eq. 16, from the evader's velocity observed over the last
//             tick, C4) and turn with u4 = clip(φ' − e/dt, ±(V_p − |u3*|)/b).
//   step (ii) (discrete) once aligned: a sub-motion of T̂ = min(T*, |L_C − L_G|/(2V_p))
//             (eq. 36) straight toward the evader if L_C > L_G, away if L_C < L_G, at full
//             speed with u4 = 0 (sign of u3 per C3). L_C is frozen for the sub-motion
//             (Remark 2): it is never interrupted.
// The loop keeps going inside the band (C6) until |L − L_goal| ≤ stop_tolerance, where
// the episode ends `goal_reached` — or, with `hold`, the DDR holds L with step (i) only
// (Remark 2) until max_steps, which is then `goal_reached` if L has stayed in the band.
// `escaped` when step (i) needs |u3*| > V_p (constant-distance tracking is broken: only
// possible when M ≥ 0) or the evader is out of sight. Nothing stops a start with M ≥ 0 —
// it is reported (`M_initial`, `hypotheses`), not refused.
//
// Design decisions (also in docs/results-ddr.md):
//  * A sub-motion lasts max(1, round(T̂/dt)) whole ticks at full speed: T̂ to within dt/2,
//    so the bounds of eqs 37–41 hold with T̂ + dt/2 (overshoot ≤ (V_p + V_e)(T̂ + dt/2)).
//    Rounding down instead biases every late sub-motion short: at dt = 1e-4 s the final L
//    of Simulation 1 comes out 1.2509 instead of 1.2508. A fractional last tick does not
//    work: the evader moves for all of that tick, and near L_G the loop stalls.
//  * On the first tick no evader motion has been observed yet; the DDR assumes the
//    optimal evader (eq. 19 at V_e) for that one tick — unless that would already need
//    |u3*| > V_p (a start with M ≥ 0): then it takes the evader as still, so that only an
//    observed motion can end the episode `escaped`.
//  * "Aligned" (step (i) done) is |alignment_error(δ)| ≤ align_tol_deg + 2 V_e dt / L
//    (analysis.h aligned()): align_tol_deg (default 1e-4° = 1.7e-6 rad, a sixtieth of the
//    largest one-tick turn at dt = 1e-4 s, V_p dt / b = 1e-4 rad, and far above the double
//    rounding of δ) plus what the evader can do within the tick the DDR cannot yet see. Without the
//    second term a direction-switching evader (ddr-adversary) holds δ in a ±0.003° limit cycle and
//    step (i) never ends. The C4 turn law lands on δ = 0, to rounding, in the tick after it stops
//    saturating.
//  * The observed evader velocity is the engine's displacement over the last tick / dt:
//    one tick late; positions are double (physics/box2d_world.h), so it is the tick's
//    motion to rounding.
//  * Trace columns (robot rows) describe what the decision saw and did: L, delta, phi, M at
//    the start of the tick; u1, u2 the evader controls observed (last tick); u3, u4 the
//    controls applied this tick; phi_dot the rod rate they predict. delta, phi, u2 in
//    degrees; u4, phi_dot in rad/s (rates).
// Labels such as (C4) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/ddr/analysis.h"
#include "strategies/param_fields.h"

namespace hunt::ddr {

struct BoundedParams {
  double L_goal = 1.25;          // paper Sim 1 (Sim 2: 3.0)
  double epsilon = 0.2;          // paper: 0.20 m
  double stop_tolerance = 1e-3;  // reproduces Figs 8 and 17; = ε: the literal band
  double align_tol_deg = 1e-4;   // |δ| from 0 or 180° that counts as aligned, degrees
  bool hold = false;             // keep holding L after the goal until max_steps
  bool remark1_clamp = true;     // L_B* from max(L_o*, b) (Remark 1) or from L_o*
  double turn_rate = 1.0;        // step (i) turns at most this fraction of eq. 14's bound
  double align_tol() const { return deg2rad(align_tol_deg); }
  // The parameter table (catalog entries, these members' defaults); from() reads the team's
  // parameter map through it.
  static const schema::ParamTable<BoundedParams>& table();
  static BoundedParams from(const Params& p) { return schema::from_params(table(), p); }
};

// align_tol_deg's catalog entry (the team's and the ddr-optimal evader's), default included.
ParamInfo align_tol_deg_param();

class BoundedTeam final : public TeamStrategy {
 public:
  explicit BoundedTeam(const Params& params) : p_(BoundedParams::from(params)) {}
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;
  std::vector<std::string> extra_columns() const override;
  std::optional<SummaryBlock> summary_block() const override;
  Outcome on_timeout() const override;
  // The DDR drives L into a band around L_goal; nothing is captured.
  bool capture_applies() const override { return false; }
  std::unique_ptr<Team> clone() const override { return std::make_unique<BoundedTeam>(*this); }

  const BoundedParams& params() const { return p_; }

 private:
  enum class Phase { Align, Move, Hold };
  BoundedParams p_;
  Bounds k_;
  bool started_ = false;
  Phase phase_ = Phase::Align;
  // The current sub-motion (step ii).
  int move_ticks_left_ = 0;
  double move_u3_ = 0.0;
  double move_sign_ = 0.0;  // sgn(L_C − L_G) of the current / last sub-motion
  // Facts for summary.json.
  double T_star_ = 0.0, L_B_ = 0.0;
  double L_initial_ = 0.0, delta_initial_ = 0.0, M_initial_ = 0.0;
  double L_last_ = 0.0, max_M_ = -1e300;
  double overshoot_ = 0.0;
  int submotions_ = 0;
  int align_ticks_ = 0;
  std::optional<double> align_time_, band_time_, goal_time_, L_band_entry_;
  // The first step (i): its first and last tick's controls, and the range of L it held.
  struct AlignSample {
    double u2_deg = 0.0, u3 = 0.0, u4 = 0.0, phi_dot = 0.0;
  };
  struct FirstAlignment {
    int ticks = 0;
    AlignSample start, end;
    double L_min = 1e300, L_max = -1e300;
  } first_align_;
  std::optional<double> first_align(double AlignSample::*field, bool start) const;
  double max_band_excursion_ = 0.0;  // max |L − L_G| after the band was first entered
  bool left_band_ = false;
  bool goal_ = false;
  bool tracking_lost_ = false, lost_sight_ = false;
  double dt_ = 0.0;
};

}  // namespace hunt::ddr
