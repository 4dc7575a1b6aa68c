// A whole hunt tick (events, sense, decide, direction optimization, actuate, step, record
// nothing) at N = 5, 50, 500 agents on the same grid world as BM_BareBox2dTick, plus the
// per-call cost of the pure decision code.
#include <benchmark/benchmark.h>

#include <memory>

#include "bench/grid_world.h"
#include "hunt/limits.h"
#include "bench/no_capture_team.h"
#include "engine/simulation.h"
#include "hunt/episode.h"
#include "engine/episode_parts.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/direction_optimizer.h"
#include "strategies/factory.h"
#include "strategies/safety_motion.h"

namespace {

void fill_defaults(hunt::StrategySpec& s, hunt::StrategyInfo::Kind kind) {
  const hunt::StrategyInfo* info = hunt::strategy_catalog().find(kind, s.name);
  for (const auto& p : info->params) s.params.emplace(p.name, p.default_value);
}

hunt::WorldSpec hunt_world(int n) {
  hunt::WorldSpec w = hunt_bench::grid_world(n);
  w.name = "bench";
  w.max_steps = hunt::limits::kMaxSteps;  // the most a world may run: a bench never ends it
  w.team.name = "greedy";
  w.evader_strategy.name = "safety-motion";
  fill_defaults(w.team, hunt::StrategyInfo::Kind::Team);
  fill_defaults(w.evader_strategy, hunt::StrategyInfo::Kind::Evader);
  return w;
}

// The team's search phase only (bcsla eq. 1 random ±τ turns through direction
// optimization): the robots stay spread like the bare loop's grid, so the ratio to
// BM_BareBox2dTick isolates hunt's own overhead from the cost of a crowded scene.
class SearchOnly final : public hunt::TeamStrategy {
 public:
  hunt::TeamDecision decide(const hunt::TeamView& v, hunt::RngStreams& rng) override {
    hunt::TeamDecision d;
    for (const auto& r : v.robots) {
      const double h = r.pose.heading + hunt::deg2rad(10) * rng.robot(r.id).sign();
      d.robots.push_back({r.id, hunt::Command::direction(hunt::unit(h)), "search", {}, {}});
    }
    return d;
  }
};

// An episode of spec at seed 1 with `team` (capture off); its simulation is ticked directly.
std::unique_ptr<hunt::Episode> steady_episode(hunt::WorldSpec spec,
                                              std::unique_ptr<hunt::Team> team) {
  spec.seed = 1;
  return std::make_unique<hunt::Episode>(spec, without_capture(std::move(team)));
}

void BM_HuntTickSearch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  hunt::WorldSpec spec = hunt_world(n);
  spec.evader_strategy.name = "static";
  const auto episode = steady_episode(spec, std::make_unique<SearchOnly>());
  hunt::Simulation& sim = *parts_of(*episode).sim;
  sim.start(nullptr);
  for (auto _ : state) sim.tick(nullptr);
  state.counters["agents"] = n;
}
BENCHMARK(BM_HuntTickSearch)->Arg(5)->Arg(50)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

// A real hunt: greedy robots converge on the safety-motion evader they see, so the scene
// gets crowded around it (more ray hits, more blocked directions) as the bench runs.
void BM_HuntTick(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const hunt::WorldSpec spec = hunt_world(n);
  const auto episode = steady_episode(spec, hunt::make_team_strategy(spec));
  hunt::Simulation& sim = *parts_of(*episode).sim;
  sim.start(nullptr);
  for (auto _ : state) sim.tick(nullptr);
  state.counters["agents"] = n;
}
BENCHMARK(BM_HuntTick)->Arg(5)->Arg(50)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

hunt::SectorScan cluttered_scan() {
  hunt::SectorScan s = hunt::empty_scan(3.0);
  const double d[hunt::kSectors] = {3.0, 1.2, 0.45, 3.0, 0.6, 0.35, 3.0, 2.0, 0.8};
  for (int t = 0; t < hunt::kSectors; ++t) {
    s.sectors[t].hit = d[t] < 3.0;
    s.sectors[t].distance = d[t];
  }
  return s;
}

void BM_DirectionOptimization(benchmark::State& state) {
  const hunt::SectorScan scan = cluttered_scan();
  double theta = 0.0;
  for (auto _ : state) {
    hunt::Motion m = hunt::optimize_direction(scan, 1.0, theta, 0.1, 0.3, hunt::kPi / 2);
    benchmark::DoNotOptimize(m);
    theta += 0.01;
    if (theta > hunt::kPi) theta = -hunt::kPi;
  }
}
BENCHMARK(BM_DirectionOptimization);

void BM_EvaderFeasibility(benchmark::State& state) {
  const hunt::SectorScan scan = cluttered_scan();
  for (auto _ : state) {
    auto f = hunt::feasible_directions(scan, 0.1, 0.39, 24);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_EvaderFeasibility);

}  // namespace
