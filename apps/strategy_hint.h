// What would make an unknown strategy known, added to the loader's error: the plugin that a run's
// summary.json beside the world names for it (a world.yaml in a run directory), else which
// plugins this process has loaded and how to load one.
#pragma once

#include <string>

#include "hunt/errors.h"

namespace hunt {

// `e` as it is unless it is about an unknown team or evader strategy; then with the hint.
InputError with_strategy_hint(const InputError& e, const std::string& world_path);

}  // namespace hunt
