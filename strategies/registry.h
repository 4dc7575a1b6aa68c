// Every strategy the build knows, grouped in families (one per paper, plus the engine's
// baselines), and those registered at run time (include/hunt/registry.h) as one more family,
// last. Each family lists its strategies' catalog entries (names, parameter schemas, the
// papers' defaults) with a factory; strategy_catalog() and make_*_strategy() read them all.
// Adding a built-in family is one line in registry.cpp.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

struct TeamEntry {
  StrategyInfo info;
  std::function<std::unique_ptr<Team>(const WorldSpec&)> make;
};

struct EvaderEntry {
  StrategyInfo info;
  std::function<std::unique_ptr<EvaderStrategy>(const WorldSpec&)> make;
};

struct StrategyFamily {
  std::vector<TeamEntry> teams;
  std::vector<EvaderEntry> evaders;
};

StrategyFamily
engine_family();  // strategies/engine_family.cpp: greedy; safety-motion, random, static
StrategyFamily bcsla_family();  // strategies/bcsla/family.cpp: bcsla (bcsla, bcslf, dsla, dslf)
StrategyFamily lilcs_family();  // strategies/lilcs/family.cpp: lilcs
StrategyFamily
ddr_family();  // strategies/ddr/family.cpp: ddr (ddr-bounded; ddr-optimal, ddr-adversary)

// The built-in families, then the one registered at run time.
const std::vector<StrategyFamily>& strategy_families();
// Their catalog entries, in the same order (what strategy_catalog() returns).
const StrategyCatalog& registered_catalog();

// What the plugin loader (engine/plugin_loader.cpp) needs of the run-time family: a mark of how
// much is registered, the removal of everything registered after a mark (a plugin whose
// registration failed leaves nothing behind), and the origin recorded with each strategy
// registered while it is set (a plugin's path: named when another takes the name, and the
// strategy's provenance).
struct RegistryMark {
  size_t teams = 0, evaders = 0, catalog = 0;
};
RegistryMark registry_mark();
void registry_rollback(const RegistryMark& mark);
// Set for the registrations that follow ("" : registered in code); returns the previous one.
std::string set_registration_origin(std::string origin);
// The origin a run-time strategy was registered with ("" for built-ins and code).
std::string registration_origin(StrategyInfo::Kind kind, const std::string& name);
// The run-time strategies registered after `mark`, as (kind, name) in registration order.
std::vector<std::pair<StrategyInfo::Kind, std::string>> registered_since(const RegistryMark& mark);

}  // namespace hunt
