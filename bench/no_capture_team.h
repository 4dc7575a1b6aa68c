// Teams whose episodes never end in capture: the benches measure steady ticks, not an
// episode's end. Everything else is the wrapped team's (a global team's decisions, or a
// local team's controllers).
#pragma once

#include <memory>
#include <stdexcept>
#include <utility>

#include "hunt/strategy.h"

class NoCaptureGlobal final : public hunt::TeamStrategy {
 public:
  explicit NoCaptureGlobal(std::unique_ptr<hunt::TeamStrategy> inner) : inner_(std::move(inner)) {}
  bool needs_robot_visibility() const override { return inner_->needs_robot_visibility(); }
  bool capture_applies() const override { return false; }
  hunt::TeamDecision decide(const hunt::TeamView& v, hunt::RngStreams& rng) override {
    return inner_->decide(v, rng);
  }

 private:
  std::unique_ptr<hunt::TeamStrategy> inner_;
};

class NoCaptureLocal final : public hunt::LocalTeam {
 public:
  explicit NoCaptureLocal(std::unique_ptr<hunt::LocalTeam> inner) : inner_(std::move(inner)) {}
  bool needs_robot_visibility() const override { return inner_->needs_robot_visibility(); }
  bool capture_applies() const override { return false; }
  std::unique_ptr<hunt::RobotController> make_controller(int id) const override {
    return inner_->make_controller(id);
  }

 private:
  std::unique_ptr<hunt::LocalTeam> inner_;
};

inline std::unique_ptr<hunt::Team> without_capture(std::unique_ptr<hunt::Team> team) {
  if (auto* g = dynamic_cast<hunt::TeamStrategy*>(team.get())) {
    team.release();
    return std::make_unique<NoCaptureGlobal>(std::unique_ptr<hunt::TeamStrategy>(g));
  }
  if (auto* l = dynamic_cast<hunt::LocalTeam*>(team.get())) {
    team.release();
    return std::make_unique<NoCaptureLocal>(std::unique_ptr<hunt::LocalTeam>(l));
  }
  throw std::invalid_argument("without_capture: not a TeamStrategy or a LocalTeam");
}
