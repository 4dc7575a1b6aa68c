// Loading a world as `hunt run WORLD --set KEY=VALUE ...` does.
#pragma once

#include <string>
#include <vector>

#include "hunt/world_loader.h"
#include "hunt/world_spec.h"

namespace hunt {

// The world file at `path` with `overrides` ("KEY=VALUE", VALUE parsed as YAML: the CLI's
// --set), checked against strategy_catalog() (so it may name strategies registered before the
// call) and its `narrative:`; a world with a `randomize:` block is drawn for its own seed.
// Throws InputError, whose what() is "FILE:LINE:COL: KEY: problem".
WorldSpec load_world(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace hunt
