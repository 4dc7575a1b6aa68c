#include "strategies/registry.h"

namespace hunt {

const std::vector<StrategyFamily>& strategy_families() {
  static const std::vector<StrategyFamily> families{
      engine_family(),
      bcsla_family(),
      lilcs_family(),
      ddr_family(),
  };
  return families;
}

}  // namespace hunt
