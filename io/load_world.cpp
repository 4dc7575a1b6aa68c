#include "hunt/world.h"

#include "hunt/registry.h"
#include "engine/narrated_episode.h"

namespace hunt {

WorldSpec load_world(const std::string& path, const std::vector<std::string>& overrides) {
  const WorldTemplate world = WorldTemplate::from_file(path, overrides, strategy_catalog());
  WorldSpec spec = world.randomized() ? world.draw(world.base().seed) : world.base();
  check_world_narrative(spec);
  return spec;
}

}  // namespace hunt
