// The strategy "chase", and the plugin that registers it: built as libchase.so, it is loaded by
// `hunt --plugin libchase.so COMMAND ...` (or HUNT_PLUGINS, or `plugins:` in a world or sweep
// file), and then every command knows `team.strategy: chase`.
#include "chase.h"

#include <memory>

#include <hunt/hunt.h>
#include <hunt/plugin.h>

namespace {

// Every robot heads for the evader while some robot sees it, else stays. Command::position
// hands the engine an ideal position: its direction optimization picks a step that keeps
// the robot clear of walls, obstacles and the others.
class Chase final : public hunt::TeamStrategy {
 public:
  explicit Chase(double lead) : lead_(lead) {}
  hunt::TeamDecision decide(const hunt::TeamView& view, hunt::RngStreams&) override {
    hunt::TeamDecision d;
    for (const hunt::RobotObs& r : view.robots) {
      hunt::AgentDecision a;
      a.id = r.id;
      a.state = view.evader ? "chase" : "wait";
      // Aim `lead` seconds ahead of the evader's last move.
      a.command = view.evader ? hunt::Command::position(*view.evader + lead_ * view.evader_velocity)
                              : hunt::Command::stay();
      d.robots.push_back(a);
    }
    return d;
  }
  // A copy carries on where this one is: episodes running chase can be snapshotted.
  std::unique_ptr<hunt::Team> clone() const override { return std::make_unique<Chase>(*this); }

 private:
  double lead_;
};

}  // namespace

void register_chase() {
  hunt::StrategyInfo info;
  info.name = "chase";
  info.summary = "every robot heads for the evader while it is seen";
  hunt::ParamInfo lead;
  lead.name = "lead";
  lead.default_value = 0.0;
  lead.lo = 0.0;
  lead.hi = 10.0;
  lead.help = "seconds to aim ahead of the evader";
  info.params.push_back(lead);
  hunt::register_team_strategy(info, [](const hunt::WorldSpec& spec) {
    return std::make_unique<Chase>(spec.team.params.at("lead"));
  });
}

HUNT_PLUGIN(register_chase, "chase", "1.0")
