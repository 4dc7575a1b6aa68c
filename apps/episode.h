// One episode from a loaded world: builds the physics world and the strategies, runs the
// loop, and reports what summary.json says. Batch runs call the same function.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

struct EpisodeResult {
  Outcome outcome = Outcome::Running;
  int steps = 0;
  std::optional<int> capture_step;
  int robots = 0;
  std::vector<int> failed_robots;
  // Each scripted teleport (world order): its tick, target and the tick it happened, later
  // when a robot stood on the target (nullopt: never within the run, or overtaken by a later one).
  struct Teleport {
    int at = 0;
    Vec2 target = Vec2::Zero();
    std::optional<int> applied_at;
  };
  std::vector<Teleport> teleports;
  int collisions = 0;
  double min_clearance = 0.0;  // +inf when nothing ever came within sensing range
  double wall_seconds = 0.0;
  std::optional<SummaryBlock> block;  // the team strategy's own summary facts
  // summary.json's `capture` block (apps/capture_block.h): who makes the capture, at the
  // capture step (null facts when not captured). Every hunting world has it; none when
  // capture does not apply to the team (seed 002's goal-seeking DDR).
  std::optional<SummaryBlock> capture;
  std::optional<uint64_t> fingerprint;  // of the trajectory (apps/trajectory_fingerprint.h)
  // The world's narrative (WorldSpec::narrative) judged on this run: summary.json's
  // `narrative` block (apps/narratives.h: happened 0/1 and the capture geometry) and its
  // `why`, the sequence as it happened or the first condition that failed. None when the
  // world names no narrative, or the run did not record through LiveEpisode::recorder().
  std::optional<SummaryBlock> narrative;
  std::string narrative_why;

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

// Runs spec with spec.seed. `recorder` may be null. The result carries the trajectory's
// fingerprint (a TrajectoryFingerprint records in front of `recorder`) and, when the world
// names a narrative, the verdict on it. When `cancel` is set while it runs, it stops at
// the next tick and the result's outcome is Running (an abandoned episode, to be dropped).
EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder,
                          const std::atomic<bool>* cancel = nullptr);

// One episode's physics world, strategies and simulation, for callers that step it
// themselves (`hunt probe`) or read its physics while it runs (`hunt run --trace-sensors`).
// run_episode(spec, r) is LiveEpisode(spec), simulation().run(recorder(r)), result().
class LiveEpisode {
 public:
  // `spec` must outlive the episode. The wall clock starts here.
  explicit LiveEpisode(const WorldSpec& spec);
  ~LiveEpisode();
  LiveEpisode(const LiveEpisode&) = delete;
  LiveEpisode& operator=(const LiveEpisode&) = delete;

  Simulation& simulation() { return *sim_; }
  const Simulation& simulation() const { return *sim_; }
  // The live physics world: agents indexed like SimState::agents.
  const Physics& physics() const;
  // The recorder to run the simulation with: `next` (may be null), with the log that judges
  // the world's narrative chained after it when the world names one, else `next` itself.
  // Call it once, before the first tick; it lives as long as the episode. Throws
  // std::invalid_argument for a narrative name that is not known (check_world_narrative
  // reports it where it is written).
  Recorder* recorder(Recorder* next);
  // What summary.json reports of the simulation so far: the capture block of a hunting
  // world (from the state and physics as they are now: the capture step once captured),
  // and the narrative verdict when the simulation recorded through recorder().
  EpisodeResult result() const;

 private:
  struct Parts;
  const WorldSpec& spec_;
  std::chrono::steady_clock::time_point t0_;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<Simulation> sim_;
};

}  // namespace hunt
