// What the library-layer tests share: a team strategy written against the public headers only.
#pragma once

#include <memory>

#include "hunt/strategy.h"

namespace sim_test {

// Every robot goes for the evader while some robot sees it, else stays (Command::position:
// the engine's direction optimization turns the target into a safe step).
class ChaseTeam final : public hunt::TeamStrategy {
 public:
  hunt::TeamDecision decide(const hunt::TeamView& view, hunt::RngStreams&) override {
    hunt::TeamDecision d;
    for (const hunt::RobotObs& r : view.robots) {
      hunt::AgentDecision a;
      a.id = r.id;
      a.state = view.evader ? "chase" : "wait";
      a.command = view.evader ? hunt::Command::position(*view.evader) : hunt::Command::stay();
      d.robots.push_back(a);
    }
    return d;
  }
  std::unique_ptr<hunt::Team> clone() const override { return std::make_unique<ChaseTeam>(*this); }
};

}  // namespace sim_test
