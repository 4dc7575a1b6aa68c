// One episode of an environment, driven by its learners' actions (python/src/env_setup.h):
// what hunt.ParallelEnv steps, and each of the episodes a hunt.VectorEnv steps together. It
// touches no Python object, so a VectorEnv steps many of them on threads without the GIL.
//
// A step is one tick of the loop; afterwards the next tick is prepared (its scripted events
// applied, every agent sensed: Simulation::prepare_tick), so the observations are what the
// learners decide the next tick on, at the cost of no extra sensing. A learner's episode ends
// at the capture (terminated), when the world's strategies end it (terminated), when the robot
// fails (terminated: a failure scripted for tick t ends it at the step before, the last one
// it acts in), or at max_steps or max_cycles ticks (truncated).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "hunt/episode.h"
#include "python/src/action_team.h"
#include "python/src/env_setup.h"

namespace hunt::python {

class ActionEvader;

class EnvEpisode {
 public:
  explicit EnvEpisode(std::shared_ptr<const EnvSetup> setup);
  ~EnvEpisode();
  EnvEpisode(EnvEpisode&&) noexcept;
  EnvEpisode& operator=(EnvEpisode&&) noexcept;

  // A new episode of `seed` (the world's draw for that seed), at most max_cycles ticks long
  // (<= 0: the world's max_steps). Throws InputError when a randomized world's draw is invalid.
  void reset(uint64_t seed, int max_cycles);
  // One tick. `actions`: two numbers per learner (row i for setup().learners[i]); given[i]
  // false (or a learner already done): it stays. Throws std::invalid_argument, changing
  // nothing, for a non-finite number of a learner that acts, or when nothing is active.
  void step(const double* actions, const uint8_t* given);

  const EnvSetup& setup() const { return *setup_; }
  bool started() const { return episode_ != nullptr; }
  // Every learner is done (or the episode has not started).
  bool over() const;
  const Episode& episode() const { return *episode_; }
  const WorldSpec& spec() const { return *spec_; }
  uint64_t seed() const { return seed_; }
  int horizon() const { return horizon_; }
  int tick() const;
  bool captured() const;

  // Per learner, after the last reset or step. `stepped`: it was an agent before the step
  // (the rows a step reports); `active`: it still is.
  const std::vector<uint8_t>& stepped() const { return stepped_; }
  const std::vector<uint8_t>& active() const { return active_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  const std::vector<uint8_t>& truncated() const { return truncated_; }
  const std::vector<double>& rewards() const { return rewards_; }
  // Robots: it sees the evader now; the evader: some robot sees it.
  bool seen(int learner) const;
  bool failed(int learner) const;
  // The learner's observation now: setup().layouts[learner].size() floats.
  void observe(int learner, float* out) const;
  void fill_state(float* out) const;

  // Every step's actions since the reset (two numbers and a given flag per learner a step),
  // so that the episode can be rebuilt exactly by replaying them (pickling).
  const std::vector<double>& history() const { return history_; }
  const std::vector<uint8_t>& history_given() const { return history_given_; }

 private:
  std::shared_ptr<const EnvSetup> setup_;
  std::shared_ptr<const WorldSpec> spec_;
  std::unique_ptr<RobotCommands> commands_;
  ActionEvader* evader_ = nullptr;  // owned by episode_ (null when the evader does not learn)
  std::unique_ptr<Episode> episode_;
  uint64_t seed_ = 0;
  int horizon_ = 0;
  std::vector<uint8_t> stepped_, active_, terminated_, truncated_;
  std::vector<double> rewards_;
  std::vector<double> history_;
  std::vector<uint8_t> history_given_;
};

}  // namespace hunt::python
