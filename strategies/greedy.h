// The greedy baseline team: every robot heads straight for the evader once the team sees
// it, and searches by eq. 1's random turn (without dispersion) until then. Ideal positions
// and directions go through the loop's direction optimizer like every other strategy's.
#pragma once

#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

class GreedyTeam final : public TeamStrategy {
 public:
  // Keys: tau_deg (eq. 1's random rotation, bcsla Table I: 10°).
  explicit GreedyTeam(const Params& params);
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;
  std::unique_ptr<Team> clone() const override { return std::make_unique<GreedyTeam>(*this); }
  double tau() const { return tau_; }

 private:
  double tau_;  // radians
};

}  // namespace hunt
