#include "hunt/episode.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "engine/capture_block.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "engine/narratives.h"
#include "engine/summary.h"
#include "engine/world_checks.h"
#include "hunt/errors.h"
#include "hunt/registry.h"
#include "strategies/factory.h"

namespace hunt {

EpisodeColumns episode_columns(const WorldSpec& spec) {
  EpisodeColumns c;
  c.team = make_team_strategy(spec)->extra_columns();
  c.evader = make_evader_strategy(spec)->extra_columns();
  return c;
}

namespace {

// `spec`, unless check_world finds a problem: then an InputError of the first, without a
// location (what() is "KEY.PATH: problem"). A strategy of the caller's is not the catalog's to
// check.
const WorldSpec& checked(const WorldSpec& spec, bool own_team, bool own_evader) {
  WorldCheckOptions options;
  options.team_strategy = !own_team;
  options.evader_strategy = !own_evader;
  const std::vector<CheckedProblem> problems = world_problems(spec, strategy_catalog(), options);
  if (!problems.empty()) {
    const Problem& p = problems.front().problem;
    throw InputError("", 0, 0, p.key, p.text);
  }
  return spec;
}

}  // namespace

EpisodeParts::EpisodeParts(const WorldSpec& s, std::unique_ptr<Team> t,
                           std::unique_ptr<EvaderStrategy> e)
    : spec(checked(s, t != nullptr, e != nullptr)),
      t0(std::chrono::steady_clock::now()),
      world(spec),
      team(t ? std::move(t) : make_team_strategy(spec)),
      evader(e ? std::move(e) : make_evader_strategy(spec)),
      planner(make_motion_planner(spec)) {
  if (!spec.narrative.empty()) {
    if (!find_narrative(spec.narrative))
      throw std::invalid_argument("unknown narrative '" + spec.narrative + "'");
    log = std::make_unique<RunLogRecorder>();
  }
  SimulationParts p;
  p.physics = &world;
  p.team = team.get();
  p.evader = evader.get();
  p.planner = planner.get();
  sim = std::make_unique<Simulation>(spec, spec.seed, p);
}

Recorder* EpisodeParts::front() {
  if (!fingerprint) {
    Recorder* next = user;
    if (log) {
      chain = std::make_unique<ChainRecorder>(user, log.get());
      next = chain.get();
    }
    fingerprint = std::make_unique<TrajectoryFingerprint>(next);
  }
  return fingerprint.get();
}

Episode::Episode(const WorldSpec& spec) : parts_(std::make_unique<EpisodeParts>(spec, nullptr)) {}

Episode::Episode(const WorldSpec& spec, std::unique_ptr<Team> team) {
  if (!team) throw std::invalid_argument("Episode: the team strategy is null");
  parts_ = std::make_unique<EpisodeParts>(spec, std::move(team));
}

Episode::Episode(const WorldSpec& spec, std::unique_ptr<Team> team,
                 std::unique_ptr<EvaderStrategy> evader)
    : parts_(std::make_unique<EpisodeParts>(spec, std::move(team), std::move(evader))) {}

Episode::~Episode() = default;

void Episode::set_recorder(Recorder* r) {
  if (parts_->fingerprint)
    throw std::logic_error("Episode::set_recorder: the episode has already recorded");
  parts_->user = r;
}

void Episode::step(int n) {
  EpisodeParts& p = *parts_;
  if (!p.started) {
    p.sim->start(p.front());
    p.started = true;
  }
  for (int i = 0; i < n && !p.sim->done(); ++i) p.sim->tick(p.front());
}

Outcome Episode::run(const std::atomic<bool>* cancel) {
  EpisodeParts& p = *parts_;
  if (!p.started) step(0);
  while (!p.sim->done() && !(cancel && cancel->load(std::memory_order_relaxed)))
    p.sim->tick(p.front());
  return p.sim->state().outcome;
}

bool Episode::done() const { return parts_->sim->done(); }

Outcome Episode::outcome() const { return parts_->sim->state().outcome; }

const SimState& Episode::state() const { return parts_->sim->state(); }

SectorScan Episode::scan(int agent) const {
  const SimState& s = state();
  if (agent < 0 || agent >= static_cast<int>(s.agents.size()))
    throw std::out_of_range("Episode::scan: agent " + std::to_string(agent) + " of " +
                            std::to_string(s.agents.size()));
  return parts_->world.scan(agent, s.agents[agent].pose.heading);
}

EpisodeResult episode_result(const EpisodeParts& p) {
  const SimState& s = p.sim->state();
  EpisodeResult r;
  r.outcome = s.outcome;
  r.steps = s.tick;
  r.capture_step = s.capture_step;
  r.first_seen = s.first_seen;
  r.robots = static_cast<int>(p.spec.robots.size());
  for (const auto& a : s.agents)
    if (a.role == Role::Robot && a.failed) r.failed_robots.push_back(a.id);
  for (size_t k = 0; k < p.spec.events.size(); ++k) {
    const Event& e = p.spec.events[k];
    if (e.kind != Event::Kind::TeleportEvader) continue;
    const int at = k < s.event_applied_at.size() ? s.event_applied_at[k] : 0;
    r.teleports.push_back({e.at, e.position, at > 0 ? std::optional<int>(at) : std::nullopt});
  }
  r.collisions = s.collisions;
  r.min_clearance = s.min_clearance;
  r.block = p.team->summary_block();
  if (p.sim->capture_applies())
    r.capture = capture_block(episode_capture_facts(p.spec, s, p.world));
  if (p.log && p.fingerprint) {  // the log saw the run only if it recorded through front()
    const RunLog log = p.log->finish(p.spec, r.outcome, r.capture_step);
    const NarrativeResult verdict =
        judge_narrative(p.spec.narrative, log, p.spec, r.block ? &*r.block : nullptr);
    r.narrative = narrative_block(log, verdict);
    r.narrative_why = verdict.why;
  }
  if (p.fingerprint && s.outcome != Outcome::Running) r.fingerprint = p.fingerprint->finish(r);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.t0).count();
  return r;
}

EpisodeResult Episode::result() const { return episode_result(*parts_); }

std::string Episode::summary_json(bool with_timing) const {
  return hunt::summary_json(parts_->spec, result(), with_timing);
}

const WorldSpec& Episode::spec() const { return parts_->spec; }

EpisodeParts& parts_of(Episode& e) { return *e.parts_; }
const EpisodeParts& parts_of(const Episode& e) { return *e.parts_; }

EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder,
                          const std::atomic<bool>* cancel) {
  Episode e(spec);
  parts_of(e).world.disable_snapshots();  // nobody can snapshot this one: save the call log
  e.set_recorder(recorder);
  if (e.run(cancel) == Outcome::Running) {
    EpisodeResult abandoned;  // nothing of an unfinished episode is reported
    abandoned.steps = e.state().tick;
    return abandoned;
  }
  return e.result();
}

}  // namespace hunt
