// A team strategy whose episodes never end in capture: the benches measure steady ticks,
// not an episode's end. Everything else is the wrapped team's.
#pragma once

#include <memory>
#include <utility>

#include "hunt/strategy.h"

class NoCapture final : public hunt::TeamStrategy {
 public:
  explicit NoCapture(std::unique_ptr<hunt::TeamStrategy> inner) : inner_(std::move(inner)) {}
  ViewKind view_kind() const override { return inner_->view_kind(); }
  bool needs_robot_visibility() const override { return inner_->needs_robot_visibility(); }
  bool capture_applies() const override { return false; }
  hunt::TeamDecision decide(const hunt::TeamView& v, hunt::RngStreams& rng) override { return inner_->decide(v, rng); }
  hunt::AgentDecision decide_local(const hunt::LocalView& v, hunt::Rng& rng) override {
    return inner_->decide_local(v, rng);
  }

 private:
  std::unique_ptr<hunt::TeamStrategy> inner_;
};
