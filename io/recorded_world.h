// A world a run wrote (DIR/world.yaml), read for what the run shows rather than to run it again:
// what `hunt view` and `hunt render` draw needs only the geometry and the trace, so a strategy
// this process has not loaded is read as data (its name, and its parameters with the values
// written), and the world's `plugins:` are not loaded. Everything else is checked as
// load_world_file checks it.
#pragma once

#include <string>
#include <vector>

#include "hunt/world_spec.h"

namespace hunt {

// Throws InputError like load_world_file.
WorldSpec load_recorded_world(const std::string& path,
                              const std::vector<std::string>& overrides = {});

}  // namespace hunt
