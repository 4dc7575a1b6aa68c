// What a learning agent of an environment observes (hunt.ParallelEnv, hunt.VectorEnv;
// docs/python.md "Observations"): named features, each a few floats in the agent's own frame
// (x along its heading), read from what it perceived for the tick it is about to decide
// (SimState::perception, filled by Simulation::prepare_tick). Every value is clipped into the
// layout's bounds, so an observation always lies in its space.
#pragma once

#include <string>
#include <vector>

#include "hunt/sim_state.h"
#include "hunt/world_spec.h"

namespace hunt::python {

enum class Feature {
  Sectors,     // 9: each sector's distance (the sensing range when nothing is there)
  SectorHits,  // 36: per sector, one-hot of what its nearest hit is: robot, evader, obstacle, wall
  Evader,  // 3: evader seen (0/1), its centre distance and bearing (0, 0 when unseen); robots only
  Robots,  // 3k: the k nearest robots seen (present 0/1, x, y), nearest first, zeros after
  Velocity,  // 2: own velocity over the last tick (length per second)
  Tick,      // 1: ticks done in the episode
};

// The feature a name ("sectors", "sector_hits", "evader", "robots", "velocity", "tick") stands
// for; throws std::invalid_argument naming the known ones.
Feature feature_named(const std::string& name);
const char* feature_name(Feature f);

class ObservationLayout {
 public:
  // The observation of agent `agent` (robots by index in file order, then the evader) of
  // worlds like `spec`. normalize: distances over the sensing range, bearings over π,
  // velocities over max_step / dt and the tick over the episode's horizon, so every value lies
  // in [-1, 1]. Throws std::invalid_argument for the evader observing "evader", a repeated
  // feature, no feature or k outside 1..64.
  ObservationLayout(const std::vector<Feature>& features, int k_robots, bool normalize,
                    const WorldSpec& spec, int agent);

  int size() const { return static_cast<int>(low_.size()); }
  const std::vector<float>& low() const { return low_; }
  const std::vector<float>& high() const { return high_; }
  // One name per value ("sectors[0]", "evader.bearing", "robots[1].x", ...).
  const std::vector<std::string>& labels() const { return labels_; }
  bool needs_robot_sight() const;
  const std::vector<Feature>& features() const { return features_; }

  // Writes the agent's observation now (size() floats). `spec` is the episode's (its draw of
  // a randomized world); `horizon` the ticks the episode may last (the normalized tick).
  void fill(const WorldSpec& spec, const SimState& state, int horizon, float* out) const;

 private:
  std::vector<Feature> features_;
  int k_ = 1;
  bool normalize_ = false;
  int agent_ = 0;
  std::vector<float> low_, high_;
  std::vector<std::string> labels_;
};

}  // namespace hunt::python
