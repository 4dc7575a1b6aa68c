#include "python/src/world_handle.h"

#include "hunt/registry.h"
#include "hunt/world.h"

namespace hunt::python {

WorldHandle WorldHandle::load(const std::string& path, const std::vector<std::string>& overrides) {
  WorldHandle w;
  w.path = path;
  w.overrides = overrides;
  w.base = std::make_shared<const WorldSpec>(load_world(path, overrides));
  // load_world draws a randomized world for its own seed; the template draws the others.
  WorldTemplate t = WorldTemplate::from_file(path, overrides, strategy_catalog());
  if (t.randomized()) w.tmpl = std::move(t);
  return w;
}

WorldHandle WorldHandle::of(const WorldSpec& spec) {
  WorldHandle w;
  w.base = std::make_shared<const WorldSpec>(spec);
  return w;
}

std::shared_ptr<const WorldSpec> WorldHandle::spec_for(std::optional<uint64_t> seed) const {
  if (tmpl) return std::make_shared<const WorldSpec>(tmpl->draw(seed ? *seed : base->seed));
  if (!seed || *seed == base->seed) return base;
  auto s = std::make_shared<WorldSpec>(*base);
  s->seed = *seed;
  return s;
}

}  // namespace hunt::python
