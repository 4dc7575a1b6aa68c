// Writes a loaded WorldSpec back as a world file with every default made explicit
// (`hunt check --resolved`): what a run actually used, and a round trip of the loader.
#pragma once

#include <string>

#include "core/world_spec.h"

namespace hunt {

std::string world_to_yaml(const WorldSpec& spec);

}  // namespace hunt
