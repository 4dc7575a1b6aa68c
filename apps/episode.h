// One episode from a loaded world: builds the physics world and the strategies, runs the
// loop, and reports what summary.json says. Batch runs call the same function.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "core/strategy.h"
#include "core/world_spec.h"

namespace hunt {

struct EpisodeResult {
  Outcome outcome = Outcome::Running;
  int steps = 0;
  std::optional<int> capture_step;
  int robots = 0;
  std::vector<int> failed_robots;
  int collisions = 0;
  double min_clearance = 0.0;  // +inf when nothing ever came within sensing range
  double wall_seconds = 0.0;
  std::optional<SummaryBlock> block;  // the team strategy's own summary facts

  // A fact of `block` by key; nullopt when there is no block, no such key, or it is null.
  std::optional<double> fact(const std::string& key) const {
    const SummaryValue* v = block ? block->find(key) : nullptr;
    return v && !v->null ? std::optional<double>(v->value) : std::nullopt;
  }
};

struct EpisodeColumns {
  std::vector<std::string> team, evader;
};

// The extra trace columns the world's strategies add.
EpisodeColumns episode_columns(const WorldSpec& spec);

// Runs spec with spec.seed. `recorder` may be null.
EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder);

}  // namespace hunt
