// A test plugin whose registration registers one strategy, then throws: the loader must refuse
// it and take the first strategy back.
#include <memory>
#include <stdexcept>

#include <hunt/hunt.h>
#include <hunt/plugin.h>

namespace {

void register_then_throw() {
  hunt::StrategyInfo info;
  info.name = "test-throws-first";
  hunt::register_evader_strategy(
      info, [](const hunt::WorldSpec&) { return std::unique_ptr<hunt::EvaderStrategy>(); });
  throw std::runtime_error("the test plugin's registration gives up");
}

}  // namespace

HUNT_PLUGIN(register_then_throw)
