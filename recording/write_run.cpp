// hunt::write_run (include/hunt/write_run.h): the outputs of `hunt run --out DIR` without frames.
#include <optional>
#include <string>

#include "hunt/write_run.h"
#include "hunt/episode.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "recording/run_outputs.h"

namespace hunt {

void write_run(const WorldSpec& spec, const std::string& dir, bool with_timing) {
  RunOutputs outputs(spec, dir, /*trace_sensors=*/false, std::nullopt);
  Episode episode(spec);
  parts_of(episode)
      .world.disable_snapshots();  // nobody snapshots it: memory stays flat in long runs
  episode.set_recorder(&outputs.trace());
  episode.run();
  outputs.finish(spec, episode.summary_json(with_timing));
  outputs.commit();
}

}  // namespace hunt
