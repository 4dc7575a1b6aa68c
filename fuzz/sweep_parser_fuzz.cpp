// The sweep parser on arbitrary YAML text, read as if it sat in sweeps/ (so `world:` paths
// such as ../worlds/lilcs_sim1.yaml resolve). A sweep that parses is then taken as far as
// `hunt batch` takes it before running: its first grid point's world with the sweep's sets,
// the point's values and its randomize entries, drawn for the first seed.
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "fuzz/fuzz_support.h"
#include "strategies/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const std::string dir = hunt_fuzz::source_dir() + "/sweeps";
    const hunt::SweepSpec s =
        hunt::load_sweep_text(hunt_fuzz::as_text(data, size), dir + "/fuzz.yaml", dir);
    (void)s.keys();
    if (s.point_count() == 0 || s.seeds.empty()) return 0;
    std::vector<std::string> overrides = s.sets;
    const std::vector<std::string> keys = s.keys();
    const std::vector<const hunt::SweepValue*> values = s.point(0);
    for (size_t k = 0; k < keys.size() && k < values.size(); ++k)
      overrides.push_back(keys[k] + "=" + values[k]->text);
    const hunt::WorldTemplate world =
        hunt::WorldTemplate::from_file(s.world, overrides, hunt::strategy_catalog(), s.randomize);
    (void)world.draw(s.seeds.front());
  } catch (const hunt::InputError&) {
  }
  return 0;
}
