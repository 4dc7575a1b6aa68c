// The BCSLA team at scale: a whole tick at N = 100, 300, 1000, 2000 robots in a
// 120 × 120 walled arena, the team's decision alone at N = 100, 1000, and leader
// selection (bcsla §4.2.3) alone at N = 10, 100, 1000.
//
// BM_ScaleBcslaSearch: the evader starts out of every robot's sight, so the team is in
// dispersion search (q1, eq. 1) for the whole bench — the strategy's work is per robot over
// what it sees, O(N) per tick in all.
// BM_ScaleBcslaSurround: robot 1 sees the evader from the first tick, so the whole team
// surrounds it (q2) and leader selection runs every tick. The part of that which is
// quadratic in N is select_leader's d_lm, an angular matching scored for every candidate
// (most robots are candidates on a besieging circle): O(N) per candidate, O(N²) per tick in
// the worst case (BM_LeaderSelect/exact_ring:1). The paper's §4.2.3 evaluates every
// candidate's matching, so this is inherent; candidates whose partial d_lm already loses
// are dropped early, which makes the usual (jittered) case far cheaper.
//
// BM_ScaleBcslaSearchDense: the search with the arena grown with N so that the density is
// that of 1000 robots in 120 × 120 at every N (up to 10,000). In the fixed arena each robot has ten
// times more neighbours in range at N = 1000 than at 100; here it has the same, so the per-robot
// cost isolates what depends on N itself (tree depth, caches) from what depends on crowding.
//
// Both run a fixed number of ticks from the same start, so two builds run the same ticks
// (the simulation is deterministic) and their times compare directly. The time column is
// per tick; the `per_robot` counter is that divided by N.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "hunt/limits.h"
#include "hunt/rng.h"
#include "bench/no_capture_team.h"
#include "engine/simulation.h"
#include "hunt/episode.h"
#include "engine/episode_parts.h"
#include "physics/box2d_world.h"
#include "strategies/bcsla/leader_selection.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

namespace {

using hunt::Vec2;

constexpr double kHalf = 60.0;        // the arena is [−60, 60]²
constexpr double kMinGap = 0.6;       // centre distance between robots at the start
constexpr double kClearEvader = 8.0;  // no robot this close to the evader (range is 3)

void fill_defaults(hunt::StrategySpec& s, hunt::StrategyInfo::Kind kind) {
  const hunt::StrategyInfo* info = hunt::strategy_catalog().find(kind, s.name);
  for (const auto& p : info->params) s.params.emplace(p.name, p.default_value);
}

// N robots at uniformly random, well-separated positions (a fixed seed: every run and build
// gets the same layout); the evader at (half/3, half/3). With `seen`, robot 1 stands 2.5 from it
// (in range 3, nothing in between) and the others keep clear; without, every robot keeps clear.
hunt::WorldSpec scale_world(int n, bool seen, double half = kHalf) {
  hunt::WorldSpec w;
  w.name = "bench_scale";
  w.max_steps = hunt::limits::kMaxSteps;  // the most a world may run: a bench never ends it
  w.bounds = hunt::Bounds{-half, -half, half, half};
  w.team.name = "bcsla";
  w.evader_strategy.name = "safety-motion";
  fill_defaults(w.team, hunt::StrategyInfo::Kind::Team);
  fill_defaults(w.evader_strategy, hunt::StrategyInfo::Kind::Evader);
  w.evader.id = 0;
  w.evader.role = hunt::Role::Evader;
  w.evader.pose.p = Vec2(half / 3.0, half / 3.0);  // (20, 20) in the 120 × 120 arena

  hunt::Rng rng(7, 0);
  std::vector<Vec2> placed;
  if (seen) placed.push_back(w.evader.pose.p + Vec2(-2.5, 0.0));
  while (static_cast<int>(placed.size()) < n) {
    const Vec2 p(rng.uniform(-half + 1.0, half - 1.0), rng.uniform(-half + 1.0, half - 1.0));
    if ((p - w.evader.pose.p).norm() < kClearEvader) continue;
    bool ok = true;
    for (const Vec2& q : placed) ok = ok && (p - q).norm() >= kMinGap;
    if (ok) placed.push_back(p);
  }
  for (int i = 0; i < n; ++i) {
    hunt::AgentSpec a;
    a.id = i + 1;
    a.pose.p = placed[i];
    a.pose.heading = rng.uniform(-hunt::kPi, hunt::kPi);
    w.robots.push_back(a);
  }
  return w;
}

// Time per iteration is the benchmark's own column; these add N and the time per robot
// (seconds, printed with an SI prefix: 2.5u = 2.5 µs).
void per_robot_counters(benchmark::State& state, int n) {
  state.counters["robots"] = n;
  state.counters["per_robot"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// An episode of spec at seed 1 with that team.
std::unique_ptr<hunt::Episode> steady_episode(hunt::WorldSpec spec) {
  spec.seed = 1;
  return std::make_unique<hunt::Episode>(spec, without_capture(hunt::make_team_strategy(spec)));
}

void run_ticks(benchmark::State& state, bool seen, bool dense) {
  const int n = static_cast<int>(state.range(0));
  // Dense: 1000 robots per 120², whatever N.
  const double half = dense ? kHalf * std::sqrt(n / 1000.0) : kHalf;
  const hunt::WorldSpec spec = scale_world(n, seen, half);
  const auto episode = steady_episode(spec);
  hunt::Simulation& sim = *parts_of(*episode).sim;
  sim.start(nullptr);
  for (auto _ : state) sim.tick(nullptr);
  per_robot_counters(state, n);
}

// Fixed tick counts per N (Iterations applies to a whole registration, hence one per N) so
// that every run covers the same ticks of the same deterministic episode.
const bool kRegistered = [] {
  const struct {
    const char* name;
    bool seen, dense;
  } variants[] = {{"BM_ScaleBcslaSearch", false, false},
                  {"BM_ScaleBcslaSurround", true, false},
                  {"BM_ScaleBcslaSearchDense", false, true}};
  const struct {
    int n;
    int ticks;
  } sizes[] = {{100, 400}, {300, 150}, {1000, 40}, {2000, 20}, {10000, 4}};
  for (const auto& v : variants)
    for (const auto& s : sizes) {
      if (s.n > 2000 && !v.dense) continue;  // 10,000 robots only at constant density
      benchmark::RegisterBenchmark(v.name,
                                   [v](benchmark::State& st) { run_ticks(st, v.seen, v.dense); })
          ->Arg(s.n)
          ->Iterations(s.ticks)
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

// Per-robot random streams for calling a team strategy outside the simulation.
class Streams final : public hunt::RngStreams {
 public:
  hunt::Rng& robot(int id) override {
    auto it = streams_.find(id);
    if (it == streams_.end())
      it = streams_.emplace(id, hunt::Rng(1, static_cast<uint64_t>(id))).first;
    return it->second;
  }

 private:
  std::map<int, hunt::Rng> streams_;
};

// The strategy's decision alone (BcslaTeam::decide on the first tick's view, again and
// again), without sensing and physics: what the strategy itself costs per tick.
// Search: eq. 1 for every robot. Surround: leader selection on the scattered team, the
// angular matching, the shrink test.
void BM_ScaleBcslaDecide(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool seen = state.range(1) != 0;
  const hunt::WorldSpec spec = scale_world(n, seen);
  const auto episode = steady_episode(spec);
  hunt::Simulation& sim = *parts_of(*episode).sim;
  sim.start(nullptr);
  const hunt::TeamView view = sim.team_view();
  auto team = hunt::make_team_strategy(spec);
  auto& decider = dynamic_cast<hunt::TeamStrategy&>(*team);  // bcsla: a global team
  Streams rng;
  for (auto _ : state) {
    hunt::TeamDecision d = decider.decide(view, rng);
    benchmark::DoNotOptimize(d);
  }
  per_robot_counters(state, n);
}
BENCHMARK(BM_ScaleBcslaDecide)
    ->ArgsProduct({{100, 1000}, {0, 1}})
    ->ArgNames({"robots", "seen"})
    ->Unit(benchmark::kMicrosecond);

// §4.2.3 alone, N robots around the evader, r_s = 2. Jittered: evenly on a circle of radius
// ≈ 2.2 with small deterministic angle and radius jitter (every robot a candidate, as on a
// besieging circle); a candidate is dropped as soon as its partial d_lm loses, so most
// matchings stop early. Exact ring: evenly on r_s itself, so every candidate's d_lm is 0
// up to rounding, nothing is dropped and all N matchings run to the end — the O(N²) worst
// case of §4.2.3.
void BM_LeaderSelect(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool exact = state.range(1) != 0;
  hunt::Rng rng(11, 0);
  std::vector<hunt::bcsla::Member> team;
  for (int i = 0; i < n; ++i) {
    const double a = hunt::kTwoPi * i / n;
    if (exact)
      team.push_back({i + 1, 2.0 * hunt::unit(a)});
    else
      team.push_back({i + 1, 2.2 * rng.uniform(0.98, 1.02) *
                                 hunt::unit(a + rng.uniform(-0.2, 0.2) * hunt::kTwoPi / n)});
  }
  int leader = 1;
  for (auto _ : state) {
    const hunt::bcsla::LeaderChoice c =
        hunt::bcsla::select_leader(team, Vec2::Zero(), 2.0, 0.9, leader);
    benchmark::DoNotOptimize(c);
    leader = team[c.leader].id;
  }
  per_robot_counters(state, n);
}
BENCHMARK(BM_LeaderSelect)
    ->ArgsProduct({{10, 100, 1000}, {0, 1}})
    ->ArgNames({"robots", "exact_ring"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
