#include "apps/episode.h"

#include <chrono>
#include <memory>

#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

namespace hunt {

EpisodeColumns episode_columns(const WorldSpec& spec) {
  EpisodeColumns c;
  c.team = make_team_strategy(spec)->extra_columns();
  c.evader = make_evader_strategy(spec)->extra_columns();
  return c;
}

EpisodeResult run_episode(const WorldSpec& spec, Recorder* recorder) {
  const auto t0 = std::chrono::steady_clock::now();
  physics::Box2dWorld world(spec);
  std::unique_ptr<TeamStrategy> team = make_team_strategy(spec);
  std::unique_ptr<EvaderStrategy> evader = make_evader_strategy(spec);
  std::unique_ptr<MotionPlanner> planner = make_motion_planner(spec);
  const StrategyInfo* info = strategy_catalog().find(StrategyInfo::Kind::Team, spec.team.name);

  SimulationParts parts;
  parts.physics = &world;
  parts.team = team.get();
  parts.evader = evader.get();
  parts.planner = planner.get();
  parts.capture_applies = info ? info->capture_applies : true;
  parts.needs_robot_visibility = team->needs_robot_visibility();

  Simulation sim(spec, spec.seed, parts);
  sim.run(recorder);
  const SimState& s = sim.state();

  EpisodeResult r;
  r.outcome = s.outcome;
  r.steps = s.tick;
  r.capture_step = s.capture_step;
  r.robots = static_cast<int>(spec.robots.size());
  for (const auto& a : s.agents)
    if (a.role == Role::Robot && a.failed) r.failed_robots.push_back(a.id);
  r.collisions = s.collisions;
  r.min_clearance = s.min_clearance;
  r.block = team->summary_block();
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace hunt
