// The evader of an environment in which it learns (agents "evader" or "all"): it does what its
// action says (python/src/agent_action.h); whether it is captured is still the world's evader
// strategy's test (bcsla eq. 10: no feasible direction left; docs/decisions.md A14), so capture
// means what it means in every other run.
#pragma once

#include <memory>
#include <vector>

#include "hunt/strategy.h"

namespace hunt::python {

class ActionEvader final : public EvaderStrategy {
 public:
  // `world`: the world's evader strategy, for its capture test.
  explicit ActionEvader(std::unique_ptr<EvaderStrategy> world) : world_(std::move(world)) {}
  // The next tick's command, in the evader's own frame (it stays until one is set).
  void set(const Command& local) { command_ = local; }
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView& view) const override { return world_->captured(view); }

 private:
  std::unique_ptr<EvaderStrategy> world_;
  Command command_ = Command::stay();
};

}  // namespace hunt::python
