// The evader's safety-motion strategy (bcsla eqs 9–11, lilcs eqs 5–7) and the
// papers' capture test, plus the simple evaders built on the same feasibility test.
// Angles are in the evader's frame Σ_e (pole = centre, axis = heading) unless named world.
// Labels such as (A11) are the decisions listed in docs/decisions.md.
#pragma once

#include <string>
#include <vector>

#include "hunt/motion.h"
#include "hunt/rng.h"
#include "hunt/sensing.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/param_fields.h"
#include "strategies/safety_test.h"

namespace hunt {

// The papers' capture test's parameters (bcsla Table I), every evader's here: all the static
// evader, which never turns, lists.
struct CaptureParams {
  int Q = 24;            // candidate escape directions, eq. 9
  double L_safe = 0.39;  // safety distance, eq. 10
  // The parameter table (catalog entries, these members' defaults); from() reads a strategy's
  // parameter map through it, missing keys keeping the defaults above.
  static const schema::ParamTable<CaptureParams>& table();
  static CaptureParams from(const Params& p) { return schema::from_params(table(), p); }
};

// The moving evaders' parameters: the capture test's and the random turn.
struct SafetyParams : CaptureParams {
  double tau_deg = 10.0;  // random turn τ, eq. 1, degrees
  double tau() const { return deg2rad(tau_deg); }
  // CaptureParams' entries, then tau_deg.
  static const schema::ParamTable<SafetyParams>& table();
  static SafetyParams from(const Params& p) { return schema::from_params(table(), p); }
};

// ζ_q = −π + 2πq/Q (eq. 9).
double candidate_direction(int q, int Q);

// Δ: the angular distance from direction zeta to sector i's interval, 0 inside it.
double sector_angular_distance(double zeta, int i);

// Eq. 10: min over sector i's arc (radius rho_i) of the distance from (V_e, zeta).
double sector_clearance(double V_e, double rho_i, double zeta, int i);

// dis(ζ) = min_i d_i(ζ) over the sensors that sense something (+∞ when none does).
double direction_clearance(const SectorScan& scan, double V_e, double zeta);

// ζ is feasible iff d_i(ζ) ≥ L_safe for every sensing sensor (eq. 10).
bool direction_feasible(const SectorScan& scan, double V_e, double L_safe, double zeta);

// Feasibility of every candidate ζ_q, q = 0..Q−1 (all true when nothing is sensed).
std::vector<bool> feasible_directions(const SectorScan& scan, double V_e, double L_safe, int Q);
int feasible_count(const SectorScan& scan, double V_e, double L_safe, int Q);
// The capture test: no ζ_q of the full set ℑ is feasible.
bool no_feasible_direction(const SectorScan& scan, double V_e, double L_safe, int Q);

// Eq. 11 over precomputed values: the q in Ψ = [Q/4, 3Q/4) that is feasible and maximises
// dis; ties → smallest |ζ_q| (A11), then the smaller ζ_q (the right turn, as A10a).
// −1 when no direction of Ψ is feasible.
int select_direction(const std::vector<double>& dis, const std::vector<bool>& feasible, int Q);

// Eq. 1 with b1 = 0: the random turn −τ·sig, sig = −1 if u < 0.5 else +1 (so +τ, CCW,
// with probability ½).
double random_turn(double tau, Rng& rng);

// One tick of an evader strategy, in the evader frame.
struct EvaderStep {
  Motion motion;
  std::string state;
};

// The full safety-motion step: nothing sensed → random motion (A11); else eq. 11, falling
// back to a right turn of π/2 without moving.
EvaderStep safety_motion(const SectorScan& scan, double V_e, const SafetyParams& p, Rng& rng);
// The same on the scan's verdict already computed (SafetyTest::of with p.Q, V_e, p.L_safe).
EvaderStep safety_motion(const SectorScan& scan, double V_e, const SafetyParams& p,
                         const SafetyVerdict& verdict, Rng& rng);
// The random evader: a random ±τ turn and a full step if feasible, else the right turn.
EvaderStep random_motion(const SectorScan& scan, double V_e, const SafetyParams& p, Rng& rng);

// The evaders. All share the papers' capture test (Q, L_safe from their parameters, V_e =
// view.max_step); `directions` holds the feasible candidates as world angles. Each keeps
// one SafetyTest: the capture check after a step and the next tick's decision read the same
// scan, so the test runs once per tick (a copy from clone() keeps the last verdict too).
class SafetyMotionEvader final : public EvaderStrategy {
 public:
  explicit SafetyMotionEvader(const Params& params) : p_(SafetyParams::from(params)), test_(p_.Q) {}
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView& view) const override;
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<SafetyMotionEvader>(*this);
  }

 private:
  SafetyParams p_;
  mutable SafetyTest test_;  // a cache of the last scan's verdict, not state of the strategy
};

class RandomEvader final : public EvaderStrategy {
 public:
  explicit RandomEvader(const Params& params) : p_(SafetyParams::from(params)), test_(p_.Q) {}
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView& view) const override;
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<RandomEvader>(*this);
  }

 private:
  SafetyParams p_;
  mutable SafetyTest test_;  // a cache of the last scan's verdict, not state of the strategy
};

class StaticEvader final : public EvaderStrategy {
 public:
  explicit StaticEvader(const Params& params) : p_(CaptureParams::from(params)), test_(p_.Q) {}
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView& view) const override;
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<StaticEvader>(*this);
  }

 private:
  CaptureParams p_;
  mutable SafetyTest test_;  // a cache of the last scan's verdict, not state of the strategy
};

}  // namespace hunt
