// In-tree helpers beside hunt::Episode (include/hunt/episode.h): the trace's extra columns and
// run_episode (what every batch episode calls). This header does not declare hunt::Episode, so
// files that include it
// (`using namespace hunt`) may keep a local type of that name.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "engine/physics.h"
#include "engine/simulation.h"
#include "hunt/episode_result.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

struct EpisodeColumns {
  std::vector<std::string> team, evader;
};

// The extra trace columns the world's strategies add.
EpisodeColumns episode_columns(const WorldSpec& spec);

// Runs spec with spec.seed. `recorder` may be null. The result carries the trajectory's
// fingerprint and, when the world names a narrative, the verdict on it. When `cancel` is set
// while it runs, it stops at the next tick and the result's outcome is Running (an abandoned
// episode, to be dropped: nothing but its steps is reported).
EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder,
                          const std::atomic<bool>* cancel = nullptr);

}  // namespace hunt
