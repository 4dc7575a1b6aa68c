#include "strategies/catalog.h"

#include "strategies/registry.h"

namespace hunt {

const StrategyCatalog& strategy_catalog() { return registered_catalog(); }

}  // namespace hunt
