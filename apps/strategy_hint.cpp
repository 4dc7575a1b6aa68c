#include "apps/strategy_hint.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hunt/plugin_loader.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

// The plugin summary.json beside the world says the strategy came from ("" when it names none).
std::string recorded_plugin(const fs::path& world, const std::string& kind,
                            const std::string& name) {
  std::ifstream in(world.parent_path() / "summary.json");
  if (!in) return "";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return "";
  }
  if (!j.is_object() || !j.contains("plugins") || !j["plugins"].is_array()) return "";
  for (const auto& p : j["plugins"]) {
    const std::string key = kind + "_strategy";
    if (!p.is_object() || !p.contains(key) || p[key] != name) continue;
    const std::string file = p.value("file", "");
    std::error_code ec;
    return "summary.json beside it says '" + name + "' came from the plugin " +
           p.value("name", "?") + " " + p.value("version", "?") + " (" + file + ", file hash " +
           p.value("hash", "?") + (fs::exists(file, ec) ? "" : ", no longer there") +
           "): load it with --plugin " + file + " or HUNT_PLUGINS=" + file;
  }
  return "";
}

}  // namespace

InputError with_strategy_hint(const InputError& e, const std::string& world_path) {
  const std::string& k = e.key();
  const std::string kind = k == "team.strategy" ? "team" : k == "evader.strategy" ? "evader" : "";
  const std::string lead = "unknown " + kind + " strategy '";
  if (kind.empty() || e.problem().rfind(lead, 0) != 0) return e;
  const size_t end = e.problem().find('\'', lead.size());
  const std::string name = e.problem().substr(lead.size(), end - lead.size());
  std::string hint = recorded_plugin(world_path, kind, name);
  if (hint.empty()) {
    const std::vector<PluginInfo> loaded = loaded_plugins();
    if (loaded.empty()) {
      hint =
          "no plugin is loaded; a plugin's strategy needs hunt --plugin PATH, HUNT_PLUGINS or "
          "`plugins: [PATH]` in the world file";
    } else {
      hint = "the plugins loaded register no " + kind + " strategy '" + name + "':";
      for (const PluginInfo& p : loaded) {
        hint += " " + p.describe() + " registers";
        std::string names;
        for (const auto& n : kind == "team" ? p.team_strategies : p.evader_strategies)
          names += (names.empty() ? " " : ", ") + n;
        hint += names.empty() ? " none;" : names + ";";
      }
      hint.pop_back();
    }
  }
  return InputError(e.file(), e.line(), e.column(), e.key(), e.problem() + "; " + hint);
}

}  // namespace hunt
