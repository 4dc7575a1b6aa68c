#include "strategies/catalog.h"

#include "strategies/registry.h"

namespace hunt {

const StrategyCatalog& strategy_catalog() {
  static const StrategyCatalog catalog = [] {
    StrategyCatalog c;
    for (const auto& f : strategy_families()) {
      for (const auto& t : f.teams) c.strategies.push_back(t.info);
      for (const auto& e : f.evaders) c.strategies.push_back(e.info);
    }
    return c;
  }();
  return catalog;
}

}  // namespace hunt
