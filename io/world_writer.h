// Writes a loaded WorldSpec back as a world file with every default made explicit
// (`hunt check --resolved`): what a run actually used, and a round trip of the loader.
#pragma once

#include <string>

#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

// With the catalog, parameters are written in their declared types (true/false for
// booleans, whole numbers for integers) so the loader reads them back unchanged.
std::string world_to_yaml(const WorldSpec& spec, const StrategyCatalog* catalog = nullptr);

}  // namespace hunt
