#include "apps/figures/figure.h"

#include <unistd.h>

#include "apps/batch.h"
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

std::filesystem::path sweep_aggregate(const Context& ctx, const std::string& stem) {
  BatchOptions o;
  o.sweep = (ctx.sweeps / (stem + ".yaml")).string();
  o.out = (ctx.results / stem).string();
  o.jobs = ctx.jobs;
  o.resume = true;
  o.quiet = ctx.quiet;
  o.progress_tty = ::isatty(2) != 0;
  o.resume_hint = "`hunt figures` goes on from there when run again";
  if (batch_command(o) == 130)
    throw Interrupted("interrupted while running the episodes of " + o.sweep);
  return ctx.results / stem / "aggregate.csv";
}

}  // namespace hunt::figures
