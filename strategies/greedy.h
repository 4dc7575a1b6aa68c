// The greedy baseline team: every robot heads straight for the evader once the team sees
// it, and searches by eq. 1's random turn (without dispersion) until then. Ideal positions
// and directions go through the loop's direction optimizer like every other strategy's.
#pragma once

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/param_fields.h"

namespace hunt {

// Its own parameter (the direction optimizer's, PlannerParams, come with it in the catalog).
struct GreedyParams {
  double tau_deg = 10.0;  // eq. 1's random rotation, degrees (bcsla Table I)
  double tau() const { return deg2rad(tau_deg); }
  static const schema::ParamTable<GreedyParams>& table();
  static GreedyParams from(const Params& p) { return schema::from_params(table(), p); }
};

class GreedyTeam final : public TeamStrategy {
 public:
  explicit GreedyTeam(const Params& params) : p_(GreedyParams::from(params)) {}
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;
  std::unique_ptr<Team> clone() const override { return std::make_unique<GreedyTeam>(*this); }
  double tau() const { return p_.tau(); }

 private:
  GreedyParams p_;
};

}  // namespace hunt
