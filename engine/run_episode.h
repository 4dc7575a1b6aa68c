// In-tree helpers beside hunt::Episode (include/hunt/episode.h): the trace's extra columns,
// run_episode (what every batch episode calls) and LiveEpisode, for code that drives the
// Simulation itself. This header does not declare hunt::Episode, so files that include it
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

struct EpisodeParts;  // engine/episode_parts.h

// An episode whose Simulation the caller runs, built of the same parts as hunt::Episode:
// run_episode(spec, r) is LiveEpisode(spec), simulation().run(recorder(r)), result().
class LiveEpisode {
 public:
  // `team` null: the strategy spec.team names.
  explicit LiveEpisode(const WorldSpec& spec, std::unique_ptr<Team> team = nullptr);
  ~LiveEpisode();
  LiveEpisode(const LiveEpisode&) = delete;
  LiveEpisode& operator=(const LiveEpisode&) = delete;

  Simulation& simulation();
  const Simulation& simulation() const;
  // The live physics world: agents indexed like SimState::agents.
  const Physics& physics() const;
  // The recorder to run the simulation with: the episode's fingerprint and narrative log
  // around `next` (may be null). Call it once, before the first tick.
  Recorder* recorder(Recorder* next);
  // The team strategy driving the robots.
  Team& team();
  // What summary.json reports of the simulation so far (as Episode::result).
  EpisodeResult result() const;

 private:
  std::unique_ptr<EpisodeParts> parts_;
};

}  // namespace hunt
