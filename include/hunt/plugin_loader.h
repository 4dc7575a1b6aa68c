// Loading plugins (include/hunt/plugin.h) into this process: what `hunt --plugin PATH`,
// HUNT_PLUGINS and the `plugins:` key of world and sweep files do, and what a program of its own
// calls. The strategies a plugin registers then work like the built-in ones: worlds and sweeps
// loaded afterwards may name them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hunt/errors.h"
#include "hunt/strategy_catalog.h"

namespace hunt {

struct PluginInfo {
  std::string path;     // absolute and canonical: what identifies a loaded plugin
  std::string name;     // HUNT_PLUGIN's, else the file name without `lib` and `.so`
  std::string version;  // HUNT_PLUGIN's, else "0"
  std::string hash;     // 16 hex digits over the file's bytes (FNV-1a 64), as loaded
  std::string api_version, hunt_version;                        // what it was built against
  std::vector<std::string> team_strategies, evader_strategies;  // what it registered

  // "chase 1.0 (/abs/libchase.so, file hash 0123456789abcdef)".
  std::string describe() const;
};

// A plugin that cannot be loaded: the file is missing or not a shared library, exports no entry
// point, was built against another plugin API, its registration threw or took a taken name, or it
// registers nothing. A UsageError (exit status 2 at the command line); nothing of it stays
// loaded or registered.
class PluginError : public UsageError {
 public:
  PluginError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

// Loads the plugin at `path` (relative to the current directory) and runs its registration once.
// Loading a loaded plugin again returns it as it is (unless its file changed since: PluginError).
// Not while episodes run on other threads (it registers strategies: include/hunt/registry.h).
PluginInfo load_plugin(const std::string& path);

// Every plugin loaded so far, in load order.
std::vector<PluginInfo> loaded_plugins();

// The plugin that registered the strategy, or nothing for a built-in (or one registered in code).
std::optional<PluginInfo> plugin_of_strategy(StrategyInfo::Kind kind, const std::string& name);

// The plugins of the world's team and evader strategies, each once (team first).
struct WorldSpec;
std::vector<PluginInfo> plugins_of_world(const WorldSpec& spec);

}  // namespace hunt
