#include "io/recorded_world.h"

#include <limits>
#include <yaml-cpp/yaml.h>

#include "hunt/world_loader.h"
#include "io/yaml_document.h"
#include "io/yaml_overrides.h"
#include "strategies/catalog.h"

namespace hunt {

namespace {

// The catalog entry of a strategy known only by what a world writes of it: any kinematics and
// team size, and each parameter a number (or a boolean) whose default is the value written.
StrategyInfo data_entry(const YAML::Node& map, StrategyInfo::Kind kind, const std::string& name) {
  StrategyInfo info;
  info.name = name;
  info.kind = kind;
  info.summary = "not loaded: read as data from the world file";
  info.kinematics = {Kinematics::Step, Kinematics::Omni, Kinematics::Differential};
  const YAML::Node params = map["params"];
  if (!params.IsMap()) return info;
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (!it->first.IsScalar() || !it->second.IsScalar()) continue;
    ParamInfo p;
    p.name = it->first.Scalar();
    const std::string v = it->second.Scalar();
    if (v == "true" || v == "false") {
      p.type = ParamInfo::Type::Bool;
      p.default_value = v == "true" ? 1.0 : 0.0;
    } else {
      try {
        size_t used = 0;
        p.default_value = std::stod(v, &used);
        if (used != v.size()) continue;
      } catch (const std::exception&) {
        continue;  // not a number: the loader names it as an unknown parameter
      }
    }
    info.params.push_back(p);
  }
  return info;
}

}  // namespace

WorldSpec load_recorded_world(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_text_file(path, "world file");
  YAML::Node doc = parse_yaml_text(text, path, "world file");
  StrategyCatalog catalog = strategy_catalog();
  if (doc.IsMap()) {
    for (const auto& o : overrides) {
      Override ov = parse_override(o);
      apply_override(doc, ov);
    }
    for (const auto& [key, kind] : {std::pair{"team", StrategyInfo::Kind::Team},
                                    std::pair{"evader", StrategyInfo::Kind::Evader}}) {
      const YAML::Node map = doc[key];
      if (!map.IsMap() || !map["strategy"].IsScalar()) continue;
      const std::string name = map["strategy"].Scalar();
      if (!catalog.find(kind, name)) catalog.strategies.push_back(data_entry(map, kind, name));
    }
  }
  std::vector<std::string> sets = overrides;
  sets.push_back("plugins=[]");  // drawn, not run: its plugins are not needed
  return load_world_text(text, path, sets, catalog);
}

}  // namespace hunt
