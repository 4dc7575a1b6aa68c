// The strategies this build knows, with their parameter schemas and the papers' defaults
// (what the world loader validates files against).
#pragma once

#include "hunt/strategy_catalog.h"

namespace hunt {

const StrategyCatalog& strategy_catalog();

}  // namespace hunt
