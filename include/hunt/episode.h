// One episode of a world, stepped or run to the end: the engine's physics world, the world's
// strategies (or a team of the caller's) and the simulation loop, wired as `hunt run` wires them.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "hunt/episode_result.h"
#include "hunt/recorder.h"
#include "hunt/sensing.h"
#include "hunt/sim_state.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

struct EpisodeSnapshot;  // everything that evolves in an episode; opaque
struct EpisodeParts;     // the engine's objects behind an episode (in-tree tools only)

class Episode {
 public:
  // The world's own strategies, seed spec.seed. The episode keeps its own copy of spec; the
  // wall clock (EpisodeResult::wall_seconds) starts here. Throws InputError for a world that
  // check_world (include/hunt/check_world.h) refuses, with the first problem's message and no
  // location ("team.params.tau_deg: must be in [0, 180], got 720"; load_world has already
  // refused such a world at its file:line:col), and std::invalid_argument for a narrative name
  // nothing knows.
  explicit Episode(const WorldSpec& spec);
  // `team` drives the robots instead of spec.team's strategy (whose name need not be
  // registered, and whose parameters and fit to the robots are then not checked); its
  // parameters are still spec.team.params.
  Episode(const WorldSpec& spec, std::unique_ptr<Team> team);
  // `team` and `evader` drive the robots and the evader instead of the world's strategies
  // (either may be null: the world's own; a strategy given here is not checked against the
  // catalog, its name, parameters and kinematics). The world's evader parameters still apply.
  Episode(const WorldSpec& spec, std::unique_ptr<Team> team,
          std::unique_ptr<EvaderStrategy> evader);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // Gets every record (step 0, then each tick). Before the first step; may be null; it must
  // outlive the episode's steps.
  void set_recorder(Recorder* r);
  // n ticks (fewer when the episode ends); the first call records step 0 first (so step(0)
  // on a fresh episode only records it). A no-op once done.
  void step(int n = 1);
  // Steps until done, or until *cancel is set (read before each tick): then the outcome is
  // still Running.
  Outcome run(const std::atomic<bool>* cancel = nullptr);
  bool done() const;
  Outcome outcome() const;
  // Robots in world-file order, then the evader.
  const SimState& state() const;
  // The agent's nine sector readings now, at its current heading (agent indexed like state()).
  SectorScan scan(int agent) const;
  // What summary.json reports of the episode so far (the fingerprint once it is done).
  EpisodeResult result() const;
  // summary.json's text, byte-equal to `hunt run`'s (with_timing = false: `hunt run
  // --reproducible`, "wall_seconds": null).
  std::string summary_json(bool with_timing) const;
  // A copy of everything that evolves; restore() puts this episode (or another of the same
  // world) back there, and it continues byte-identically.
  std::shared_ptr<const EpisodeSnapshot> snapshot() const;
  void restore(const EpisodeSnapshot& s);
  const WorldSpec& spec() const;

  // In-tree tools reach the physics world, strategies and loop behind the episode
  // (engine/episode_parts.h); nothing outside the tree can use them.
  friend EpisodeParts& parts_of(Episode& e);
  friend const EpisodeParts& parts_of(const Episode& e);

 private:
  std::unique_ptr<EpisodeParts> parts_;
};

}  // namespace hunt
