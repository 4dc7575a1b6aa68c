// The lilcs family's strategies: catalog entries (names, parameters, the papers' defaults)
// and factories.
#include "strategies/registry.h"

namespace hunt {

StrategyFamily lilcs_family() {
  StrategyFamily f;
  return f;
}

}  // namespace hunt
