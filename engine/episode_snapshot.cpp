// Episode::snapshot() / restore(): everything of an episode that evolves, copied out and put
// back. The loop's part is its SimState (include/hunt/sim_state.h), the physics world's its
// own snapshot (physics/box2d_world.h: the spec and the replayed call log), the strategies'
// their clones; the episode adds the recorders that judge the run (the trajectory
// fingerprint's running hash, the narrative's log) and whether step 0 was recorded. The
// caller's own recorder is not part of it: a restored episode records into its own.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "hunt/episode.h"
#include "engine/episode_parts.h"

namespace hunt {

struct EpisodeSnapshot {
  std::shared_ptr<const WorldSpec> world;  // the spec it was taken of
  SimState state;
  std::shared_ptr<const PhysicsSnapshot> physics;
  std::unique_ptr<Team> team;
  std::unique_ptr<EvaderStrategy> evader;
  std::unique_ptr<MotionPlanner> planner;
  bool started = false;
  std::optional<uint64_t> fingerprint;  // the running hash, once the episode has recorded
  std::optional<RunLogRecorder> log;    // the narrative's log so far
};

namespace {

// The spec less where it was read from (the same world loaded from another path or text is
// the same world), shared by every snapshot of the episode.
const std::shared_ptr<const WorldSpec>& world_of(const EpisodeParts& p) {
  if (!p.world_copy) {
    WorldSpec w = p.spec;
    w.source.clear();
    w.narrative_at = {};
    p.world_copy = std::make_shared<const WorldSpec>(std::move(w));
  }
  return p.world_copy;
}

template <class T>
std::unique_ptr<T> copy_of(const T& strategy, const char* what) {
  std::unique_ptr<T> c = strategy.clone();
  if (!c)
    throw std::logic_error(std::string("Episode::snapshot: the ") + what +
                           " cannot be copied (its clone() returns null)");
  return c;
}

}  // namespace

std::shared_ptr<const EpisodeSnapshot> Episode::snapshot() const {
  const EpisodeParts& p = *parts_;
  auto s = std::make_shared<EpisodeSnapshot>();
  s->world = world_of(p);
  s->state = p.sim->state();
  s->physics = p.world.snapshot();
  s->team = copy_of(*p.team, "team strategy");
  s->evader = copy_of(*p.evader, "evader strategy");
  s->planner = copy_of(*p.planner, "motion planner");
  s->started = p.started;
  if (p.fingerprint) s->fingerprint = p.fingerprint->running();
  if (p.log) s->log = *p.log;
  return s;
}

SnapshotOrigin snapshot_origin(const EpisodeSnapshot& s) {
  return SnapshotOrigin{s.world, s.state.tick, s.started, s.team.get()};
}

void Episode::restore(const EpisodeSnapshot& s) {
  EpisodeParts& p = *parts_;
  if (world_of(p) != s.world && *world_of(p) != *s.world)
    throw std::invalid_argument("Episode::restore: the snapshot is of another world (or seed)");
  // Everything that can throw comes before the first change, so a refused restore leaves
  // the episode as it was.
  std::unique_ptr<Team> team = s.team->clone();
  std::unique_ptr<EvaderStrategy> evader = s.evader->clone();
  std::unique_ptr<MotionPlanner> planner = s.planner->clone();
  auto sim = std::make_unique<Simulation>(
      p.spec, p.spec.seed, SimulationParts{&p.world, team.get(), evader.get(), planner.get()});
  sim->restore(s.state);
  p.world.restore(*s.physics);
  p.team = std::move(team);
  p.evader = std::move(evader);
  p.planner = std::move(planner);
  p.sim = std::move(sim);
  p.started = s.started;
  if (s.fingerprint) p.front();  // builds the fingerprint in front of the caller's recorder
  if (p.fingerprint)
    p.fingerprint->resume(s.fingerprint.value_or(TrajectoryFingerprint().running()));
  if (p.log) *p.log = s.log.value_or(RunLogRecorder());
}

}  // namespace hunt
