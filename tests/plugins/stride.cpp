// A test plugin: the team strategy "test-stride" (every robot heads for the evader when it is
// seen, else straight ahead) with the parameter `reach`, and the evader strategy "test-still".
// Built twice (tests/CMake: STRIDE_AHEAD 1 and 2), so that a rebuilt plugin of the same name and
// version behaves differently.
#include <cmath>
#include <memory>

#include <hunt/hunt.h>
#include <hunt/plugin.h>

#ifndef STRIDE_AHEAD
#error "STRIDE_AHEAD: how far ahead a robot aims when it sees nothing"
#endif

namespace {

class Stride final : public hunt::TeamStrategy {
 public:
  explicit Stride(double reach) : reach_(reach) {}
  hunt::TeamDecision decide(const hunt::TeamView& view, hunt::RngStreams&) override {
    hunt::TeamDecision d;
    for (const hunt::RobotObs& r : view.robots) {
      hunt::AgentDecision a;
      a.id = r.id;
      a.state = view.evader ? "stride-seen" : "stride-ahead";
      const hunt::Vec2 ahead(std::cos(r.pose.heading), std::sin(r.pose.heading));
      a.command = hunt::Command::position(view.evader ? *view.evader
                                                      : r.pose.p + STRIDE_AHEAD * reach_ * ahead);
      d.robots.push_back(a);
    }
    return d;
  }

 private:
  double reach_;
};

class Still final : public hunt::EvaderStrategy {
 public:
  hunt::EvaderDecision decide(const hunt::EvaderView&, hunt::Rng&) override {
    hunt::EvaderDecision d;
    d.state = "still";
    return d;
  }
  bool captured(const hunt::EvaderView&) const override { return false; }
};

void register_stride() {
  hunt::StrategyInfo team;
  team.name = "test-stride";
  team.summary = "heads for the evader when seen, else straight ahead";
  hunt::ParamInfo reach;
  reach.name = "reach";
  reach.default_value = 1.0;
  reach.lo = 0.0;
  team.params.push_back(reach);
  hunt::register_team_strategy(team, [](const hunt::WorldSpec& spec) {
    return std::make_unique<Stride>(spec.team.params.at("reach"));
  });
  hunt::StrategyInfo evader;
  evader.name = "test-still";
  evader.summary = "never moves";
  hunt::register_evader_strategy(evader,
                                 [](const hunt::WorldSpec&) { return std::make_unique<Still>(); });
}

}  // namespace

HUNT_PLUGIN(register_stride, "stride", "2.1")
