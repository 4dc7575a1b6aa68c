// ./custom WORLD OUTDIR: registers the team strategy "chase" and runs WORLD with it, writing
// OUTDIR/summary.json, trace.csv and world.yaml as `hunt run --out OUTDIR` does.
#include <exception>
#include <iostream>
#include <memory>

#include <hunt/hunt.h>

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

 private:
  double lead_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: custom WORLD OUTDIR\n";
    return 2;
  }
  try {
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

    // The world file may name `team: {strategy: chase}` itself; the override makes any world do.
    const hunt::WorldSpec spec = hunt::load_world(argv[1], {"team.strategy=chase"});
    hunt::write_run(spec, argv[2], /*with_timing=*/true);
    std::cout << argv[2] << "/summary.json\n";
    return 0;
  } catch (const hunt::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "custom: " << e.what() << "\n";
    return 1;
  }
}
