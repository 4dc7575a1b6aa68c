#include "apps/episode.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "apps/capture_block.h"
#include "apps/chain_recorder.h"
#include "apps/narratives.h"
#include "apps/run_log.h"
#include "apps/trajectory_fingerprint.h"
#include "physics/box2d_world.h"
#include "strategies/factory.h"

namespace hunt {

EpisodeColumns episode_columns(const WorldSpec& spec) {
  EpisodeColumns c;
  c.team = make_team_strategy(spec)->extra_columns();
  c.evader = make_evader_strategy(spec)->extra_columns();
  return c;
}

struct LiveEpisode::Parts {
  explicit Parts(const WorldSpec& spec)
      : world(spec),
        team(make_team_strategy(spec)),
        evader(make_evader_strategy(spec)),
        planner(make_motion_planner(spec)) {}
  physics::Box2dWorld world;
  std::unique_ptr<TeamStrategy> team;
  std::unique_ptr<EvaderStrategy> evader;
  std::unique_ptr<MotionPlanner> planner;
  // The world's narrative: the log beside the caller's recorder (LiveEpisode::recorder).
  std::unique_ptr<RunLogRecorder> log;
  std::unique_ptr<ChainRecorder> chain;
};

LiveEpisode::LiveEpisode(const WorldSpec& spec)
    : spec_(spec), t0_(std::chrono::steady_clock::now()), parts_(std::make_unique<Parts>(spec)) {
  SimulationParts parts;
  parts.physics = &parts_->world;
  parts.team = parts_->team.get();
  parts.evader = parts_->evader.get();
  parts.planner = parts_->planner.get();
  parts.capture_applies = world_hunts(spec);
  parts.needs_robot_visibility = parts_->team->needs_robot_visibility();
  sim_ = std::make_unique<Simulation>(spec, spec.seed, parts);
}

LiveEpisode::~LiveEpisode() = default;

const Physics& LiveEpisode::physics() const { return parts_->world; }

Recorder* LiveEpisode::recorder(Recorder* next) {
  if (spec_.narrative.empty()) return next;
  if (!find_narrative(spec_.narrative))
    throw std::invalid_argument("unknown narrative '" + spec_.narrative + "'");
  parts_->log = std::make_unique<RunLogRecorder>();
  parts_->chain = std::make_unique<ChainRecorder>(next, parts_->log.get());
  return parts_->chain.get();
}

EpisodeResult LiveEpisode::result() const {
  const SimState& s = sim_->state();
  EpisodeResult r;
  r.outcome = s.outcome;
  r.steps = s.tick;
  r.capture_step = s.capture_step;
  r.robots = static_cast<int>(spec_.robots.size());
  for (const auto& a : s.agents)
    if (a.role == Role::Robot && a.failed) r.failed_robots.push_back(a.id);
  for (size_t k = 0; k < spec_.events.size(); ++k) {
    const Event& e = spec_.events[k];
    if (e.kind != Event::Kind::TeleportEvader) continue;
    const int at = k < s.event_applied_at.size() ? s.event_applied_at[k] : 0;
    r.teleports.push_back({e.at, e.position, at > 0 ? std::optional<int>(at) : std::nullopt});
  }
  r.collisions = s.collisions;
  r.min_clearance = s.min_clearance;
  r.block = parts_->team->summary_block();
  if (world_hunts(spec_)) r.capture = capture_block(episode_capture_facts(spec_, s, parts_->world));
  if (parts_->log) {
    const RunLog log = parts_->log->finish(r.outcome, r.capture_step);
    const NarrativeResult verdict = judge_narrative(spec_.narrative, log, spec_, r.block ? &*r.block : nullptr);
    r.narrative = narrative_block(log, verdict);
    r.narrative_why = verdict.why;
  }
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  return r;
}

EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder, const std::atomic<bool>* cancel) {
  LiveEpisode e(spec);
  TrajectoryFingerprint fingerprint(e.recorder(recorder));
  if (e.simulation().run(&fingerprint, cancel) == Outcome::Running) {
    EpisodeResult abandoned;  // nothing of an unfinished episode is reported
    abandoned.steps = e.simulation().state().tick;
    return abandoned;
  }
  EpisodeResult r = e.result();
  r.fingerprint = fingerprint.finish(r);
  return r;
}

}  // namespace hunt
