// A test plugin that registers a team strategy under a built-in's name ("greedy").
#include <memory>

#include <hunt/hunt.h>
#include <hunt/plugin.h>

namespace {

void register_greedy_again() {
  hunt::StrategyInfo info;
  info.name = "greedy";
  hunt::register_team_strategy(
      info, [](const hunt::WorldSpec&) { return std::unique_ptr<hunt::Team>(); });
}

}  // namespace

HUNT_PLUGIN(register_greedy_again, "greedy-again")
