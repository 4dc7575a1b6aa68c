#include "apps/figures/figure.h"

#include "core/world_loader.h"
#include "strategies/catalog.h"

namespace hunt::figures {

const Registry& registry() {
  static const Registry r = [] {
    Registry reg;
    add_bcsla_figures(reg);
    add_lilcs_figures(reg);
    add_ddr_figures(reg);
    return reg;
  }();
  return r;
}

WorldSpec load_shipped_world(const Context& ctx, const std::string& file) {
  return load_world_file((ctx.worlds / file).string(), {}, strategy_catalog());
}

}  // namespace hunt::figures
