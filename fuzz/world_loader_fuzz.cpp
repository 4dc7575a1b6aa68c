// The world loader on arbitrary YAML text: a loaded world (then drawn for its seed and its
// narrative checked, as `hunt run` does before running) or an InputError naming where.
#include "hunt/world_loader.h"
#include "engine/narrated_episode.h"
#include "fuzz/fuzz_support.h"
#include "strategies/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const hunt::WorldTemplate world = hunt::WorldTemplate::from_text(
        hunt_fuzz::as_text(data, size), "fuzz.yaml", {}, hunt::strategy_catalog());
    const hunt::WorldSpec spec = world.randomized() ? world.draw(world.base().seed) : world.base();
    hunt::check_world_narrative(spec);
  } catch (const hunt::InputError&) {
  }
  return 0;
}
