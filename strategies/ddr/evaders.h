// the DDR paper's omnidirectional evaders (kinematics: omni, controls (u1, u2)). Each reads the
// first robot it sees as the DDR (pose, v_max, b) and stays put when it sees none. Capture
// does not apply (captured() is false). Trace columns (evader rows): oa_u1, oa_u2 — the
// controls commanded this tick (oa_u2 in degrees).
//
//  ddr-optimal   the paper's OA (ddr §5): u1 = V_e always; u2* of eq. 19 (the fleeing
//                atan2 branch, C1) while the DDR aligns (step i), and a radial motion
//                while it is in step (ii) — aligned (|alignment error| ≤ align_tol_deg, the
//                DDR's own test) or driving straight (its heading unchanged over the last
//                tick while it moved) — as in the paper's simulations: `radial` =
//                1 away (u2 = φ + π, Sim 1), −1 toward (u2 = φ, Sim 2), 0 against the
//                DDR's goal (away while L > L_goal, toward while L < L_goal).
//  ddr-adversary each tick tries `directions` (360) headings at full speed and takes the
//                one leaving the largest M(L, δ) after the tick (the DDR's pose extrapolated
//                from its motion over the last tick), ties (|ΔM| ≤ 1e-12) → the larger
//                |L − L_goal|.
//  ddr-random    full speed (or a uniform speed) along a uniform random direction, redrawn
//                after exponentially distributed times of mean `mean_hold` seconds.
//
// L_goal for ddr-optimal (radial = 0) and ddr-adversary: the evader's own `L_goal` param,
// or when it is 0 (the default) the team's `L_goal` (the adversary is told the goal).
// Labels such as (C1) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/ddr/bounded.h"
#include "strategies/param_fields.h"

namespace hunt::ddr {

// Each evader's parameters: the members' initializers are the defaults, and the tables give
// both the catalog entries and from() (strategies/param_fields.h). L_goal 0: the team's.
struct OptimalParams {
  int radial = 1;
  double L_goal = 0.0;
  double align_tol_deg = BoundedParams{}.align_tol_deg;
  static const schema::ParamTable<OptimalParams>& table();
  static OptimalParams from(const Params& p) { return schema::from_params(table(), p); }
};
struct AdversaryParams {
  double L_goal = 0.0;
  int directions = 360;
  bool predict = true;
  static const schema::ParamTable<AdversaryParams>& table();
  static AdversaryParams from(const Params& p) { return schema::from_params(table(), p); }
};
struct RandomOmniParams {
  double mean_hold = 0.5;
  bool full_speed = true;
  static const schema::ParamTable<RandomOmniParams>& table();
  static RandomOmniParams from(const Params& p) { return schema::from_params(table(), p); }
};

// The L_goal an evader plays against: its own param when > 0, else the team's, else 1.25.
double evader_L_goal(const WorldSpec& w);

class OptimalEvader final : public EvaderStrategy {
 public:
  OptimalEvader(const Params& params, double L_goal);
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView&) const override { return false; }
  std::vector<std::string> extra_columns() const override { return {"oa_u1", "oa_u2"}; }
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<OptimalEvader>(*this);
  }

 private:
  int radial_ = 1;
  double L_goal_ = 1.25;
  double align_tol_ = 0.0;
  std::optional<Vec2> prev_p_;  // the DDR's pose a tick ago
  double prev_heading_ = 0.0;
};

class AdversaryEvader final : public EvaderStrategy {
 public:
  AdversaryEvader(const Params& params, double L_goal);
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView&) const override { return false; }
  std::vector<std::string> extra_columns() const override { return {"oa_u1", "oa_u2", "M_pred"}; }
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<AdversaryEvader>(*this);
  }

 private:
  int directions_ = 360;
  bool predict_ = true;
  double L_goal_ = 1.25;
  std::optional<Vec2> prev_p_;
  double prev_heading_ = 0.0;
};

class RandomOmniEvader final : public EvaderStrategy {
 public:
  explicit RandomOmniEvader(const Params& params);
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView&) const override { return false; }
  std::vector<std::string> extra_columns() const override { return {"oa_u1", "oa_u2"}; }
  std::unique_ptr<EvaderStrategy> clone() const override {
    return std::make_unique<RandomOmniEvader>(*this);
  }

 private:
  double mean_hold_ = 0.5;
  bool full_speed_ = true;
  double left_ = 0.0;  // seconds until the next draw
  double u1_ = 0.0, u2_ = 0.0;
};

}  // namespace hunt::ddr
