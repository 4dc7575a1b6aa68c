// What an Episode (include/hunt/episode.h) is made of: the Box2D world, the strategies, the
// recorders in front of the caller's and the simulation loop. In-tree only (it includes the
// engine's headers); engine/episode_snapshot.cpp reads and restores these members.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "engine/simulation.h"
#include "hunt/episode.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "physics/box2d_world.h"
#include "engine/chain_recorder.h"
#include "engine/run_log.h"
#include "engine/trajectory_fingerprint.h"

namespace hunt {

struct EpisodeParts {
  // `team` / `evader` null: the strategies spec.team / spec.evader_strategy name. Everything
  // below refers to `spec`, so it is kept here; the wall clock starts with the parts.
  EpisodeParts(const WorldSpec& spec, std::unique_ptr<Team> team,
               std::unique_ptr<EvaderStrategy> evader = nullptr);
  EpisodeParts(const EpisodeParts&) = delete;
  EpisodeParts& operator=(const EpisodeParts&) = delete;

  // The recorder the loop records through: the fingerprint, then `user` and the narrative log
  // (chained) — built once, before step 0.
  Recorder* front();

  const WorldSpec spec;
  std::chrono::steady_clock::time_point t0;
  physics::Box2dWorld world;
  std::unique_ptr<Team> team;
  std::unique_ptr<EvaderStrategy> evader;
  std::unique_ptr<MotionPlanner> planner;
  // The world's narrative: a log of the run judged at the end (null when the world names none).
  std::unique_ptr<RunLogRecorder> log;
  Recorder* user = nullptr;                            // Episode::set_recorder
  std::unique_ptr<ChainRecorder> chain;                // user, then log
  std::unique_ptr<TrajectoryFingerprint> fingerprint;  // in front of chain
  bool started = false;                                // step 0 recorded
  std::unique_ptr<Simulation> sim;
  // A shared copy of spec, made by the first snapshot or restore (engine/episode_snapshot.cpp):
  // a snapshot fits only an episode of the same world, and snapshots of one episode share it.
  mutable std::shared_ptr<const WorldSpec> world_copy;
};

// The parts behind an episode (declared a friend of Episode).
EpisodeParts& parts_of(Episode& e);
const EpisodeParts& parts_of(const Episode& e);

// What summary.json reports of the episode so far (Episode::result).
EpisodeResult episode_result(const EpisodeParts& p);

// What a snapshot was taken of: the episode's world (its seed included), the ticks done,
// whether step 0 was recorded, and its team (a copy): enough to take it again by running the
// same world from the start, when the team is the world's own (pickling).
struct SnapshotOrigin {
  std::shared_ptr<const WorldSpec> world;
  int tick = 0;
  bool started = false;
  const Team* team = nullptr;
};
SnapshotOrigin snapshot_origin(const EpisodeSnapshot& s);

}  // namespace hunt
