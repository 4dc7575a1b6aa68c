#include "strategies/registry.h"

#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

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
  if (r.catalog.find(info.kind, info.name))
    throw std::invalid_argument(what + ": the name is taken");
  if (!has_factory) throw std::invalid_argument(what + ": the factory is empty");
  if (info.min_robots < 1 || info.max_robots < info.min_robots)
    throw std::invalid_argument(what + ": min_robots must be >= 1 and <= max_robots");
  if (info.kinematics.empty())
    throw std::invalid_argument(what + ": it must allow at least one kinematics");
  std::set<std::string> names;
  for (const ParamInfo& p : info.params) {
    if (p.name.empty()) throw std::invalid_argument(what + ": a parameter needs a name");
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
  r.catalog.strategies.push_back(info);
  r.families.back().teams.push_back(TeamEntry{std::move(info), std::move(make)});
}

void register_evader_strategy(StrategyInfo info, EvaderFactory make) {
  info.kind = StrategyInfo::Kind::Evader;
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  check_new(r, info, static_cast<bool>(make));
  r.catalog.strategies.push_back(info);
  r.families.back().evaders.push_back(EvaderEntry{std::move(info), std::move(make)});
}

}  // namespace hunt
