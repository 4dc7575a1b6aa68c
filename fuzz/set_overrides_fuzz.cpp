// `--set KEY=VALUE` on a valid shipped world: the first byte picks the world, each further
// line is one override (as the command line passes them). The result is a loaded world, drawn
// for a seed when it has a randomize block, or an InputError.
#include "hunt/world_loader.h"
#include "engine/narrated_episode.h"
#include "fuzz/fuzz_support.h"
#include "strategies/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto& worlds = hunt_fuzz::shipped_worlds();
  if (size == 0 || worlds.empty()) return 0;
  const hunt_fuzz::ShippedFile& w = worlds[data[0] % worlds.size()];
  std::vector<std::string> overrides;
  const std::string rest = hunt_fuzz::as_text(data + 1, size - 1);
  size_t i = 0;
  while (i <= rest.size() && overrides.size() < 64) {
    const size_t j = rest.find('\n', i);
    overrides.push_back(rest.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  try {
    const hunt::WorldTemplate world =
        hunt::WorldTemplate::from_text(w.text, w.path, overrides, hunt::strategy_catalog());
    const hunt::WorldSpec spec = world.randomized() ? world.draw(world.base().seed) : world.base();
    hunt::check_world_narrative(spec);
  } catch (const hunt::InputError&) {
  }
  return 0;
}
