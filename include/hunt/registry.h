// Strategies added at run time: after register_team_strategy("mine", ...), worlds and sweeps
// loaded afterwards may name `team.strategy: mine`, with the parameters its StrategyInfo
// lists (checked and defaulted by the loader as for the built-in strategies).
// Register before loading the worlds that use it, and not while episodes run on other threads.
#pragma once

#include <functional>
#include <memory>

#include "hunt/strategy.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

using TeamFactory = std::function<std::unique_ptr<Team>(const WorldSpec&)>;
using EvaderFactory = std::function<std::unique_ptr<EvaderStrategy>(const WorldSpec&)>;

// info.kind is set to Team (Evader). Throws std::invalid_argument for an empty or taken name
// (built-in or registered before), a null factory, a parameter listed twice, or a parameter
// whose default its own range refuses.
void register_team_strategy(StrategyInfo info, TeamFactory make);
void register_evader_strategy(StrategyInfo info, EvaderFactory make);

// The built-in strategies and everything registered so far (what load_world checks against).
const StrategyCatalog& strategy_catalog();

}  // namespace hunt
