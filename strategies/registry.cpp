#include "strategies/registry.h"

#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/text_rules.h"
#include "hunt/registry.h"
#include "strategies/catalog.h"

namespace hunt {

namespace {

std::vector<StrategyFamily> built_in_families() {
  return {
      engine_family(),
      bcsla_family(),
      lilcs_family(),
      ddr_family(),
  };
}

StrategyCatalog catalog_of(const std::vector<StrategyFamily>& families) {
  StrategyCatalog c;
  for (const auto& f : families) {
    for (const auto& t : f.teams) c.strategies.push_back(t.info);
    for (const auto& e : f.evaders) c.strategies.push_back(e.info);
  }
  return c;
}

// The families and the catalog read from them, changed together under the lock.
struct Registry {
  Registry() : families(built_in_families()) {
    families.emplace_back();  // the run-time family
    catalog = catalog_of(families);
  }
  std::mutex mutex;
  std::vector<StrategyFamily> families;  // built-ins, then the run-time family
  StrategyCatalog catalog;
  std::string origin;  // of the registrations now under way (set_registration_origin)
  std::map<std::pair<StrategyInfo::Kind, std::string>, std::string> origins;
};

Registry& registry() {
  static Registry r;
  return r;
}

bool default_in_range(const ParamInfo& p) {
  const double x = p.default_value;
  if (!std::isfinite(x)) return false;
  if (p.below(x) || p.above(x)) return false;
  if (p.type == ParamInfo::Type::Integer && x != std::floor(x)) return false;
  if (p.type == ParamInfo::Type::Bool && x != 0.0 && x != 1.0) return false;
  return true;
}

// What register_* refuses, before anything is added. The caller holds the lock.
void check_new(const Registry& r, const StrategyInfo& info, bool has_factory) {
  const std::string what = (info.kind == StrategyInfo::Kind::Team ? "team" : "evader") +
                           std::string(" strategy '") + info.name + "'";
  if (info.name.empty()) throw std::invalid_argument("a strategy needs a name");
  // A name a world file, a sweep and --strategy can write (the built-ins' form).
  if (const std::string p = strategy_name_problem(info.name); !p.empty())
    throw std::invalid_argument(what + ": " + p);
  if (r.catalog.find(info.kind, info.name)) {
    const StrategyFamily& runtime = r.families.back();
    bool built_in = true;
    for (const auto& t : runtime.teams)
      built_in = built_in && !(info.kind == StrategyInfo::Kind::Team && t.info.name == info.name);
    for (const auto& e : runtime.evaders)
      built_in = built_in && !(info.kind == StrategyInfo::Kind::Evader && e.info.name == info.name);
    const auto it = r.origins.find({info.kind, info.name});
    throw std::invalid_argument(what + ": the name is taken by " +
                                (built_in ? std::string("a built-in strategy")
                                 : it != r.origins.end()
                                     ? "the plugin " + it->second
                                     : std::string("a strategy registered before")));
  }
  if (!has_factory) throw std::invalid_argument(what + ": the factory is empty");
  if (info.min_robots < 1 || info.max_robots < info.min_robots)
    throw std::invalid_argument(what + ": min_robots must be >= 1 and <= max_robots");
  if (info.kinematics.empty())
    throw std::invalid_argument(what + ": it must allow at least one kinematics");
  std::set<std::string> names;
  for (const ParamInfo& p : info.params) {
    if (p.name.empty()) throw std::invalid_argument(what + ": a parameter needs a name");
    if (const std::string problem = param_name_problem(p.name); !problem.empty())
      throw std::invalid_argument(what + ": " + problem);
    if (!names.insert(p.name).second)
      throw std::invalid_argument(what + ": parameter '" + p.name + "' is listed twice");
    if (!default_in_range(p))
      throw std::invalid_argument(what + ": the default of parameter '" + p.name +
                                  "' is outside its own range");
  }
}

}  // namespace

const std::vector<StrategyFamily>& strategy_families() { return registry().families; }

const StrategyCatalog& registered_catalog() { return registry().catalog; }

void register_team_strategy(StrategyInfo info, TeamFactory make) {
  info.kind = StrategyInfo::Kind::Team;
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  check_new(r, info, static_cast<bool>(make));
  if (!r.origin.empty()) r.origins[{info.kind, info.name}] = r.origin;
  r.catalog.strategies.push_back(info);
  r.families.back().teams.push_back(TeamEntry{std::move(info), std::move(make)});
}

void register_evader_strategy(StrategyInfo info, EvaderFactory make) {
  info.kind = StrategyInfo::Kind::Evader;
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  check_new(r, info, static_cast<bool>(make));
  if (!r.origin.empty()) r.origins[{info.kind, info.name}] = r.origin;
  r.catalog.strategies.push_back(info);
  r.families.back().evaders.push_back(EvaderEntry{std::move(info), std::move(make)});
}

RegistryMark registry_mark() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return {r.families.back().teams.size(), r.families.back().evaders.size(),
          r.catalog.strategies.size()};
}

void registry_rollback(const RegistryMark& mark) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  StrategyFamily& runtime = r.families.back();
  for (size_t i = mark.teams; i < runtime.teams.size(); ++i)
    r.origins.erase({StrategyInfo::Kind::Team, runtime.teams[i].info.name});
  for (size_t i = mark.evaders; i < runtime.evaders.size(); ++i)
    r.origins.erase({StrategyInfo::Kind::Evader, runtime.evaders[i].info.name});
  if (mark.teams < runtime.teams.size()) runtime.teams.resize(mark.teams);
  if (mark.evaders < runtime.evaders.size()) runtime.evaders.resize(mark.evaders);
  if (mark.catalog < r.catalog.strategies.size()) r.catalog.strategies.resize(mark.catalog);
}

std::string set_registration_origin(std::string origin) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return std::exchange(r.origin, std::move(origin));
}

std::string registration_origin(StrategyInfo::Kind kind, const std::string& name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.origins.find({kind, name});
  return it == r.origins.end() ? std::string() : it->second;
}

std::vector<std::pair<StrategyInfo::Kind, std::string>> registered_since(const RegistryMark& mark) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::pair<StrategyInfo::Kind, std::string>> out;
  for (size_t i = mark.catalog; i < r.catalog.strategies.size(); ++i)
    out.emplace_back(r.catalog.strategies[i].kind, r.catalog.strategies[i].name);
  return out;
}

}  // namespace hunt
