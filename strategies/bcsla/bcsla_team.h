// The BCSLA team and its three baselines as one implementation with two
// switches: besiege first or not (BCS / DS), adjust the leader or not
// (LA / LF). Per step: the normal-robot set is the view's robots (failed ones
// send nothing and drop out of every set); the evader position, seen or supposed, feeds
// leader selection; the events drive σ; the new state's strategy gives every robot an
// ideal position or direction, which the loop passes through direction optimization.
// Labels such as (A1) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "strategies/param_fields.h"
#include "hunt/world_spec.h"
#include "strategies/bcsla/angular_matching.h"
#include "strategies/bcsla/prediction.h"
#include "strategies/bcsla/task_model.h"

namespace hunt::bcsla {

// Table I's leader-adjusting, search and predict parameters.
struct BcslaParams {
  double tau_deg = 10.0;    // τ, eq. 1, degrees (bcsla Table I)
  double r_s = 2.0;         // besieging radius (§4.2)
  double r_c = 0.5;         // shrunk (catch) radius (§4.2)
  double k_d = 0.75;        // distance-constraint factor, threshold k_d(s_max − 3r) (step3_3)
  double k_as = 0.9;        // current-leader bonus, < 1 (step4_2)
  int n_prediction = 20;    // N_prediction, steps allowed in q4 (§4.5)
  bool catch_exit = false;  // A1's optional extension (not the paper): q3 {esc1} → q4
  double tau() const { return deg2rad(tau_deg); }
  // The parameter table (catalog entries, these members' defaults); from() reads a
  // strategy's parameter map through it, missing keys keeping the defaults.
  static const schema::ParamTable<BcslaParams>& table();
  static BcslaParams from(const Params& p) { return schema::from_params(table(), p); }
};

// The two switches (A12).
struct Variant {
  // true (BCS): outflank on r_s (q2) and shrink to r_c only when §4.2.2 holds.
  // false (DS, direct seizing): catch points AM(R_s, r_c) from detection on, no shrink test
  // (esc3 always holds, so σ goes q1 → q3 and q4 → q3; q2 is never entered).
  bool besiege = true;
  // true (LA): §4.2.3 runs every step the evader position is known — except in q3 for BCS,
  // where the paper fixes the leader; DS has no other pursuit state, so DSLA adjusts in q3.
  // false (LF): the leader is chosen once by §4.2.3 at the first detection and replaced only
  // when it fails (it is kept across a return to search).
  bool adjust_leader = true;
};

class BcslaTeam final : public TeamStrategy {
 public:
  BcslaTeam(const Params& params, Variant variant);

  // Dispersion search (eq. 1, b1) needs to know which robots each robot sees.
  bool needs_robot_visibility() const override { return true; }
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;
  // n_normal: N this step; slot: the AM point n the robot takes (−1 in search).
  std::vector<std::string> extra_columns() const override { return {"n_normal", "slot"}; }
  // "bcsla": {min_normal_robots, below_three_at, leader_changes, leader_replacements,
  // first_seen_at, first_surround_at, first_catch_at, surround_entries, catch_entries,
  // predict_entries, search_returns, catch_unseen_steps}.
  std::optional<SummaryBlock> summary_block() const override;
  std::unique_ptr<Team> clone() const override { return std::make_unique<BcslaTeam>(*this); }

  // For tests: the group state and leader after the last decide().
  GroupState state() const { return state_; }
  int leader() const { return leader_; }
  int prediction_count() const { return k_; }
  const Prediction& prediction() const { return prediction_; }
  const BcslaParams& params() const { return p_; }

 private:
  BcslaParams p_;
  Variant variant_;

  GroupState state_ = GroupState::Search;
  int leader_ = 0;              // 0: none (before the first detection; after a failure)
  bool leader_failed_ = false;  // the leader dropped out; the next selection replaces it
  int k_ = 0;                   // prediction counter of q4
  int unseen_ = 0;              // consecutive steps without a sighting
  Prediction prediction_;

  // Summary facts.
  int min_normal_ = -1;
  std::optional<int> below_three_at_, first_seen_at_, first_surround_at_, first_catch_at_;
  int leader_changes_ = 0, leader_replacements_ = 0;
  int surround_entries_ = 0, catch_entries_ = 0, predict_entries_ = 0, search_returns_ = 0;
  int catch_unseen_steps_ = 0;
};

}  // namespace hunt::bcsla
