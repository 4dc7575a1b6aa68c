// The strategies this build knows and those registered at run time (include/hunt/registry.h),
// with their parameter schemas and the papers' defaults (what the world loader validates files
// against).
#pragma once

#include "hunt/strategy_catalog.h"

namespace hunt {

const StrategyCatalog& strategy_catalog();

}  // namespace hunt
