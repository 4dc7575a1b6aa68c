// The strategy "chase", and the plugin that registers it: built as libchase.so, it is loaded by
// `hunt --plugin libchase.so COMMAND ...` (or HUNT_PLUGINS, or `plugins:` in a world or sweep
// file), and then every command knows `team.strategy: chase`.
#include "chase.h"

#include <memory>

#include <hunt/hunt.h>
#include <hunt/plugin.h>

namespace {

// Every robot heads for the evader while some robot sees it, aiming `lead` seconds ahead of its
// last move; else it wanders (a turn of at most 20 degrees either way, then a full step).
// Command::position and Command::direction hand the engine an ideal position or direction: its
// direction optimization picks a step that keeps the robot clear of walls, obstacles and the
// others.
class Chase final : public hunt::TeamStrategy {
 public:
  explicit Chase(double lead) : lead_(lead) {}
  hunt::TeamDecision decide(const hunt::TeamView& view, hunt::RngStreams& rng) override {
    hunt::TeamDecision d;
    for (const hunt::RobotObs& r : view.robots) {
      hunt::AgentDecision a;
      a.id = r.id;
      if (view.evader) {
        a.state = "chase";
        a.command = hunt::Command::position(*view.evader + lead_ * view.evader_velocity);
      } else {
        a.state = "wander";  // each robot's own random stream: the run is a function of its seed
        const double turn = rng.robot(r.id).uniform(-1.0, 1.0) * hunt::deg2rad(20.0);
        a.command = hunt::Command::direction(hunt::unit(r.pose.heading + turn), r.max_step);
      }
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
  info.summary = "every robot heads for the evader while it is seen, else wanders";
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
