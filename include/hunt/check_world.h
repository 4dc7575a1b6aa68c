// Whether a WorldSpec describes a world the engine can run, however it was made (a world file, a
// program, Python): every problem of its content, each with the key path of the value at fault.
// The checks are the ones a world file passes through when it is loaded (the loader converts its
// file, then calls check_world and names each problem's file:line:col): values within the engine's
// limits (include/hunt/limits.h), strategies the catalog knows with their parameters in range,
// kinematics a strategy drives, agents inside the bounds and clear of obstacles and of each other,
// events that name existing robots and free places, and each strategy's own check
// (StrategyInfo::check). An Episode refuses a world with a problem (InputError, the first
// problem's message without a location).
#pragma once

#include <vector>

#include "hunt/problem.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

// Against strategy_catalog() (include/hunt/registry.h): the built-in strategies and those
// registered so far. Empty: the world is fine.
std::vector<Problem> check_world(const WorldSpec& spec);
std::vector<Problem> check_world(const WorldSpec& spec, const StrategyCatalog& catalog);

}  // namespace hunt
