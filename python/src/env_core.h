// The compiled half of hunt.ParallelEnv (python/hunt/env.py): an episode whose team is driven
// by actions given from outside — each robot's (turn in radians, step length) per tick,
// clipped to [−π, π] and [0, max_step] — and the robots' observations after each tick, as one
// float32 n×12 array: the nine sector distances, then evader seen (0/1), its centre distance
// and its bearing in the robot's frame (radians; both 0 when unseen). "Seen" is the range
// sensor's view: some sector's nearest hit is the evader.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <vector>

#include "hunt/episode.h"
#include "python/src/world_handle.h"

namespace hunt::python {

constexpr int kObsSize = kSectors + 3;

class ActionTeam;

class EnvCore {
 public:
  explicit EnvCore(WorldHandle world);
  ~EnvCore();

  // A new episode of `seed` (the world's own when none); returns the first observations.
  pybind11::array_t<float> reset(std::optional<uint64_t> seed);
  // One tick with `actions` (n×2: turn, step; rows of robots in file order).
  pybind11::array_t<float> step(
      const pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>&
          actions);

  const std::vector<int>& robot_ids() const { return ids_; }
  // Throws ValueError before the first reset().
  const Episode& episode() const;
  const WorldHandle& world() const { return world_; }
  bool started() const { return episode_ != nullptr; }
  const WorldSpec& spec() const { return *spec_; }

 private:
  pybind11::array_t<float> observe() const;

  WorldHandle world_;
  std::vector<int> ids_;
  std::shared_ptr<const WorldSpec> spec_;
  ActionTeam* team_ = nullptr;  // owned by episode_
  std::unique_ptr<Episode> episode_;
};

void bind_env(pybind11::module_& m);

}  // namespace hunt::python
