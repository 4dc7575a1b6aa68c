// A test plugin built "against another plugin API": it exports the entry points HUNT_PLUGIN
// makes, by hand, with an API version no hunt has. The loader must refuse it before its
// registration runs (which would register a strategy).
#include <hunt/hunt.h>

extern "C" __attribute__((visibility("default"))) const char* hunt_plugin_api_version() {
  return "0.0";
}
extern "C" __attribute__((visibility("default"))) const char* hunt_plugin_hunt_version() {
  return "0.0.1";
}
extern "C" __attribute__((visibility("default"))) const char* hunt_plugin_register() {
  hunt::StrategyInfo info;
  info.name = "test-other-api";
  hunt::register_evader_strategy(
      info, [](const hunt::WorldSpec&) { return std::unique_ptr<hunt::EvaderStrategy>(); });
  return nullptr;
}
