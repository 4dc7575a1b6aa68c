// A short episode of any world the loader accepts, through the code `hunt run` uses
// (include/hunt/episode.h: an Episode, its recorders, the trace writer with sensor columns, the
// fingerprint, summary.json and the resolved world.yaml), capped at kMaxTicks ticks. The
// loader must reject whatever the physics cannot run: a world it accepts that aborts or
// trips a sanitizer in Box2D, the strategies or the writers is a finding. The trace goes to
// a scratch file on tmpfs that is never committed (AtomicFile removes it).
#include <algorithm>

#include "output/atomic_file.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "hunt/episode.h"
#include "engine/narrated_episode.h"
#include "engine/summary.h"
#include "recording/trace_writer.h"
#include "engine/trajectory_fingerprint.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "fuzz/fuzz_support.h"
#include "strategies/catalog.h"

namespace {
constexpr int kMaxTicks = 200;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hunt::WorldSpec spec;
  try {
    const hunt::WorldTemplate world = hunt::WorldTemplate::from_text(
        hunt_fuzz::as_text(data, size), "fuzz.yaml", {}, hunt::strategy_catalog());
    spec = world.randomized() ? world.draw(world.base().seed) : world.base();
    hunt::check_world_narrative(spec);
  } catch (const hunt::InputError&) {
    return 0;
  }
  spec.max_steps = std::min(spec.max_steps, kMaxTicks);
  static const std::string trace_path = (hunt_fuzz::scratch_dir() / "trace.csv").string();
  const hunt::EpisodeColumns cols = hunt::episode_columns(spec);
  hunt::AtomicFile trace(trace_path);
  hunt::TraceWriter writer(trace, cols.team, cols.evader, /*sensors=*/true);
  hunt::Episode episode(spec);
  writer.set_physics(&hunt::parts_of(episode).world);
  episode.set_recorder(&writer);
  episode.run();
  const hunt::EpisodeResult r = episode.result();
  (void)hunt::summary_json(spec, r, false);
  (void)hunt::world_to_yaml(spec, &hunt::strategy_catalog());
  return 0;
}
