// The ddr family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories.
#include "strategies/registry.h"

namespace hunt {

StrategyFamily ddr_family() {
  StrategyFamily f;
  return f;
}

}  // namespace hunt
