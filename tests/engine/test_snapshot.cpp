// Snapshot and restore below the episode: the loop's SimState, the Box2D world's snapshot
// (spec + replayed mutation log) and the strategies' clones together put a run back exactly.
// Each shipped world runs to tick k, is snapshotted, runs on; the snapshot is restored into
// a fresh rig and into the original one, and both continue with the same bits, tick by tick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.h"
#include "hunt/rng.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

using namespace hunt;

namespace {

std::string bits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  std::ostringstream o;
  o << std::hex << u;
  return o.str();
}

// Everything a tick shows, as exact bits: the state after it and what was decided in it.
class Digest final : public Recorder {
 public:
  std::vector<std::string> rows;
  void record(const WorldSpec&, const SimState& s, const TickRecord& t) override {
    std::ostringstream o;
    o << s.tick << ' ' << s.collisions << ' ' << bits(s.min_clearance);
    for (const AgentState& a : s.agents)
      o << " | " << a.id << ' ' << bits(a.pose.p.x()) << ' ' << bits(a.pose.p.y()) << ' '
        << bits(a.pose.heading) << ' ' << a.failed << ' ' << bits(a.velocity.x()) << ' '
        << bits(a.velocity.y()) << ' ' << bits(a.motion.beta) << ' ' << bits(a.motion.step) << ' '
        << bits(a.controls[0]) << ' ' << bits(a.controls[1]) << ' ' << bits(a.belief.p.x()) << ' '
        << bits(a.belief.heading);
    if (t.team) o << " team " << t.team->team_state << ' ' << t.team->leader;
    for (const AgentDecision* d : t.robot) {
      if (!d) continue;
      o << " : " << d->id << ' ' << d->state << ' ' << static_cast<int>(d->command.kind) << ' '
        << bits(d->command.target.x()) << ' ' << bits(d->command.target.y());
      for (double x : d->extra) o << ' ' << bits(x);
    }
    if (t.evader) {
      o << " ev " << t.evader->state;
      for (double x : t.evader->extra) o << ' ' << bits(x);
    }
    rows.push_back(o.str());
  }
};

// The team's summary facts and the outcome, as text.
std::string ending(const Simulation& sim, const Team& team) {
  std::ostringstream o;
  const SimState& s = sim.state();
  o << to_string(s.outcome) << ' ' << s.tick << ' ' << (s.capture_step ? *s.capture_step : -1)
    << ' ' << s.collisions << ' ' << bits(s.min_clearance);
  if (const auto b = team.summary_block())
    for (const SummaryValue& v : b->values)
      o << ' ' << v.key << '=' << (v.null ? "null" : bits(v.value));
  return o.str();
}

// One episode's parts, wired as an Episode wires them.
struct Rig {
  explicit Rig(const WorldSpec& s, std::unique_ptr<Team> t = nullptr)
      : spec(s),
        world(std::make_unique<physics::Box2dWorld>(spec)),
        team(t ? std::move(t) : make_team_strategy(spec)),
        evader(make_evader_strategy(spec)),
        planner(make_motion_planner(spec)) {
    wire();
  }
  void wire() {
    sim = std::make_unique<Simulation>(
        spec, spec.seed, SimulationParts{world.get(), team.get(), evader.get(), planner.get()});
  }

  const WorldSpec& spec;
  std::unique_ptr<physics::Box2dWorld> world;
  std::unique_ptr<Team> team;
  std::unique_ptr<EvaderStrategy> evader;
  std::unique_ptr<MotionPlanner> planner;
  std::unique_ptr<Simulation> sim;
};

struct Snapshot {
  SimState state;
  std::shared_ptr<const PhysicsSnapshot> physics;
  std::unique_ptr<Team> team;
  std::unique_ptr<EvaderStrategy> evader;
  std::unique_ptr<MotionPlanner> planner;
};

Snapshot take(const Rig& r) {
  Snapshot s{r.sim->state(), r.world->snapshot(), r.team->clone(), r.evader->clone(),
             r.planner->clone()};
  if (!s.team || !s.evader || !s.planner) throw std::logic_error("a strategy without clone()");
  return s;
}

// The snapshot's clones are cloned again, so one snapshot can be restored many times.
void put(Rig& r, const Snapshot& s) {
  r.world->restore(*s.physics);
  r.team = s.team->clone();
  r.evader = s.evader->clone();
  r.planner = s.planner->clone();
  r.wire();
  r.sim->restore(s.state);
}

std::vector<std::string> run_on(Rig& r) {
  Digest d;
  while (!r.sim->done()) r.sim->tick(&d);
  return d.rows;
}

WorldSpec shipped(const std::string& name, std::vector<std::string> overrides) {
  return load_world_file(std::string(HUNT_SOURCE_DIR) + "/worlds/" + name, overrides,
                         strategy_catalog());
}

// Runs `spec` to tick k (or its end, if sooner), snapshots, runs on; then restores the
// snapshot into a fresh rig and into the finished one. All three continuations must agree.
void expect_restores_exactly(const WorldSpec& spec, int k, const Team* team = nullptr) {
  Rig a(spec, team ? team->clone() : nullptr);
  a.sim->start(nullptr);
  while (!a.sim->done() && a.sim->state().tick < k) a.sim->tick(nullptr);
  ASSERT_FALSE(a.sim->done()) << "the episode ended before tick " << k;
  const Snapshot snap = take(a);
  const std::vector<std::string> original = run_on(a);
  const std::string original_end = ending(*a.sim, *a.team);
  ASSERT_FALSE(original.empty());

  Rig b(spec, team ? team->clone() : nullptr);
  put(b, snap);
  const std::vector<std::string> fresh = run_on(b);
  EXPECT_EQ(ending(*b.sim, *b.team), original_end);
  ASSERT_EQ(fresh.size(), original.size());
  for (size_t i = 0; i < original.size(); ++i)
    ASSERT_EQ(fresh[i], original[i]) << "row " << i << " after tick " << k;

  put(a, snap);  // back into the rig that ran on (its world and strategies moved since)
  EXPECT_EQ(run_on(a), original);
  EXPECT_EQ(ending(*a.sim, *a.team), original_end);
}

struct Case {
  const char* world;
  std::vector<std::string> overrides;
  int k;
};

class ShippedWorld : public testing::TestWithParam<Case> {};

TEST_P(ShippedWorld, RestoredRunContinuesBitForBit) {
  const Case& c = GetParam();
  expect_restores_exactly(shipped(c.world, c.overrides), c.k);
}

// Short caps keep it fast; k lies before each capped episode's end (lilcs_sim1 captures at 86).
INSTANTIATE_TEST_SUITE_P(
    Worlds, ShippedWorld,
    testing::Values(
        Case{"bcsla_sim1.yaml", {"max_steps=300"}, 120},
        Case{"bcsla_sim2_env1.yaml", {"max_steps=300"}, 150},
        Case{"bcsla_sim2_env2.yaml", {"max_steps=300"}, 150},
        Case{"ddr_decrease.yaml", {"max_steps=3000"}, 1200},
        Case{"ddr_increase.yaml", {"max_steps=3000"}, 1200},
        Case{"greedy_arena.yaml", {"max_steps=400"}, 150},
        Case{"greedy_open.yaml", {"max_steps=400"}, 150},
        Case{"lilcs_sim1.yaml", {"max_steps=300"}, 40},
        Case{"lilcs_sim2.yaml", {"max_steps=600"}, 450},
        Case{"lilcs_sim3.yaml", {"max_steps=300"}, 60},
        // The noise streams and dead-reckoned beliefs are state too.
        Case{"bcsla_sim1.yaml",
             {"max_steps=300", "team.params.slip_sigma=0.05", "team.params.sense_sigma=0.02"},
             100},
        Case{"lilcs_sim2.yaml",
             {"max_steps=300", "team.params.slip_sigma=0.05", "team.params.sense_sigma=0.02"},
             100}),
    [](const testing::TestParamInfo<Case>& i) {
      std::string n = i.param.world;
      n = n.substr(0, n.find('.'));
      return n + (i.param.overrides.size() > 1 ? "_noise" : "");
    });

// Robots that drive straight at the evader's start (no direction optimization) and never
// capture, so that they collide and keep pushing into each other for the whole run.
class Pushers final : public TeamStrategy {
 public:
  TeamDecision decide(const TeamView& view, RngStreams&) override {
    TeamDecision d;
    for (const RobotObs& r : view.robots) {
      AgentDecision a;
      a.id = r.id;
      a.state = "push";
      const double beta = wrap_pi(angle_of(Vec2(3, 3) - r.pose.p) - r.pose.heading);
      a.command = Command::turn_and_step(beta, r.max_step);
      d.robots.push_back(a);
    }
    return d;
  }
  bool capture_applies() const override { return false; }
  std::unique_ptr<Team> clone() const override { return std::make_unique<Pushers>(*this); }
};

// Twelve robots pressing on a static evader in a cluttered arena: the snapshot falls while
// bodies touch and push, so Box2D's contact impulses and broad-phase tree must come back
// too, not only the positions.
TEST(Snapshot, MidContactCrowdRestoresExactly) {
  std::string s =
      "name: crowd\nseed: 5\nmax_steps: 200\nbounds: [-5, -5, 5, 5]\nobstacles:\n"
      "  - circle: {center: [0, 0], radius: 1.0}\n  - box: {center: [3, -3], size: [1, 2], "
      "angle_deg: 20}\n"
      "robots:\n";
  int id = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      s += "  - {id: " + std::to_string(id++) + ", pose: [" + std::to_string(-4 + 0.6 * i) + ", " +
           std::to_string(2 + 0.6 * j) + ", " + std::to_string(30 * i + 70 * j) + "]}\n";
  s += "evader: {pose: [3, 3, 0], strategy: static}\nteam: {strategy: greedy}\n";
  const WorldSpec spec = load_world_text(s, "crowd.yaml", {}, strategy_catalog());
  const Pushers team;
  Rig probe(spec, team.clone());
  probe.sim->start(nullptr);
  // A few ticks after the first contact began, while the crowd presses on.
  while (!probe.sim->done() && probe.sim->state().collisions == 0) probe.sim->tick(nullptr);
  const int k = probe.sim->state().tick + 3;
  while (!probe.sim->done() && probe.sim->state().tick < k) probe.sim->tick(nullptr);
  ASSERT_FALSE(probe.sim->done()) << "no contact in the crowd";
  const int before = probe.sim->state().collisions;
  probe.sim->run(nullptr);
  ASSERT_GT(probe.sim->state().collisions, before) << "no contact after the snapshot";
  EXPECT_EQ(probe.sim->state().tick, 200);
  std::cout << "snapshot at tick " << k << ", contacts " << before << " then "
            << probe.sim->state().collisions << "\n";
  expect_restores_exactly(spec, k, &team);
}

// The snapshot is immutable: restoring it twice, after the source ran on and was destroyed,
// gives the same continuation.
TEST(Snapshot, OutlivesItsSourceAndRestoresTwice) {
  const WorldSpec spec = shipped("bcsla_sim1.yaml", {"max_steps=250"});
  std::unique_ptr<Snapshot> snap;
  {
    Rig a(spec);
    a.sim->start(nullptr);
    for (int i = 0; i < 100; ++i) a.sim->tick(nullptr);
    snap = std::make_unique<Snapshot>(take(a));
    run_on(a);
  }
  Rig b(spec), c(spec);
  put(b, *snap);
  put(c, *snap);
  const auto rb = run_on(b);
  EXPECT_EQ(rb, run_on(c));
  Rig d(spec);
  put(d, *snap);
  EXPECT_EQ(run_on(d), rb);
}

// Without the strategies' memory the continuation differs: the clones carry real state (the
// BCSLA group state machine and leader, LILCS's per-robot memories).
TEST(Snapshot, StrategyMemoryIsPartOfTheSnapshot) {
  // The snapshot falls where the memory matters: BCSLA's group has left search; a LILCS
  // robot has just lost the evader and predicts where it went.
  const auto bcsla_predicts = [](const std::string& row) {
    return row.find(" team predict ") != std::string::npos;
  };
  const auto lilcs_predicts = [](const std::string& row) {
    return row.find(" predict ") != std::string::npos;
  };
  const std::vector<std::pair<const char*, std::function<bool(const std::string&)>>> cases = {
      {"bcsla_sim2_env1.yaml", bcsla_predicts}, {"lilcs_sim2.yaml", lilcs_predicts}};
  for (const auto& [world, memory_matters] : cases) {
    const WorldSpec spec = shipped(world, {"max_steps=2000"});
    Rig probe(spec);
    Digest all;
    probe.sim->run(&all);
    int k = -1;
    for (size_t i = 0; i < all.rows.size() && k < 0; ++i)
      if (memory_matters(all.rows[i])) k = static_cast<int>(i);
    ASSERT_GT(k, 0) << world << " never gets there";
    ASSERT_LT(k + 1, static_cast<int>(all.rows.size())) << world;
    Rig a(spec);
    a.sim->start(nullptr);
    for (int i = 0; i < k; ++i) a.sim->tick(nullptr);
    const Snapshot snap = take(a);
    const auto original = run_on(a);
    Rig b(spec);
    put(b, snap);
    b.team = make_team_strategy(spec);  // a team that forgot everything
    b.wire();
    b.sim->restore(snap.state);
    EXPECT_NE(run_on(b), original) << world;
  }
}

TEST(Snapshot, RestoreRefusesAStateOfAnotherWorld) {
  const WorldSpec spec = shipped("bcsla_sim1.yaml", {"max_steps=10"});
  const WorldSpec other = shipped("greedy_open.yaml", {"max_steps=10"});
  Rig a(spec), b(other);
  EXPECT_THROW(a.sim->restore(b.sim->state()), std::invalid_argument);
  EXPECT_THROW(a.world->restore(*b.world->snapshot()), std::invalid_argument);
  SimState s = a.sim->state();
  s.noise_rng.pop_back();
  EXPECT_THROW(a.sim->restore(s), std::invalid_argument);
  s = a.sim->state();
  s.agents[0].id += 100;
  EXPECT_THROW(a.sim->restore(s), std::invalid_argument);
}

// The physics world alone: random velocities into each other and a wall, past the log's
// first chunk (4096 mutations), snapshot while touching; a fresh world restored from it
// takes the same velocities to the same bits.
TEST(PhysicsSnapshot, ReplayedWorldMatchesBitForBit) {
  WorldSpec spec;
  spec.bounds = Bounds{-2, -2, 2, 2};
  for (int i = 0; i < 8; ++i) {
    AgentSpec a;
    a.id = i + 1;
    a.role = Role::Robot;
    a.pose = {Vec2(-1.5 + 0.4 * i, 0.3 * ((i % 3) - 1)), 0.0};
    spec.robots.push_back(a);
  }
  spec.evader.role = Role::Evader;
  spec.evader.pose = {Vec2(0, 1.5), 0.0};
  physics::Box2dWorld a(spec);
  Rng rng(5, 1);
  const auto push = [&](physics::Box2dWorld& w, Rng& g) {
    for (int i = 0; i < w.agent_count(); ++i)
      w.set_velocity(i, Vec2(g.uniform(-0.2, 0.2), g.uniform(-0.2, 0.2)));
    w.step(1.0);
  };
  for (int t = 0; t < 700; ++t) push(a, rng);  // 9 agents: 700 × 10 mutations
  a.freeze(3);
  const auto snap = a.snapshot();
  const Rng at_snapshot = rng;
  std::vector<Vec2> original;
  int contacts = 0;
  for (int t = 0; t < 200; ++t) {
    push(a, rng);
    contacts += a.contacts_begun_last_step();
    for (int i = 0; i < a.agent_count(); ++i) original.push_back(a.position(i));
  }
  ASSERT_GT(contacts, 0);
  physics::Box2dWorld b(spec);
  b.restore(*snap);
  Rng g = at_snapshot;
  std::vector<Vec2> replayed;
  for (int t = 0; t < 200; ++t) {
    push(b, g);
    for (int i = 0; i < b.agent_count(); ++i) replayed.push_back(b.position(i));
  }
  ASSERT_EQ(replayed.size(), original.size());
  for (size_t i = 0; i < original.size(); ++i) {
    ASSERT_EQ(bits(replayed[i].x()), bits(original[i].x())) << i;
    ASSERT_EQ(bits(replayed[i].y()), bits(original[i].y())) << i;
  }
}

TEST(PhysicsSnapshot, RefusesWhatItCannotRestore) {
  WorldSpec spec;
  spec.robots.resize(1);
  spec.robots[0].id = 1;
  spec.evader.role = Role::Evader;
  spec.evader.pose = {Vec2(2, 0), 0.0};
  physics::Box2dWorld a(spec);
  struct Foreign final : PhysicsSnapshot {};
  EXPECT_THROW(a.restore(Foreign{}), std::invalid_argument);  // another engine's
  const auto snap = a.snapshot();
  a.disable_snapshots();  // a one-shot run keeps no log
  a.step(1.0);
  EXPECT_THROW((void)a.snapshot(), std::logic_error);
  a.restore(*snap);  // restoring brings the log back
  EXPECT_NO_THROW((void)a.snapshot());
}

// What the loop needs comes from the team strategy itself, and agrees with the catalog for
// every team it lists.
TEST(LoopNeeds, AskedOfTheTeamStrategy) {
  const WorldSpec ddr = shipped("ddr_decrease.yaml", {"max_steps=10"});
  const WorldSpec bcsla = shipped("bcsla_sim1.yaml", {"max_steps=10"});
  const WorldSpec lilcs = shipped("lilcs_sim1.yaml", {"max_steps=10"});
  const WorldSpec greedy = shipped("greedy_open.yaml", {"max_steps=10"});
  int teams = 0;
  for (const StrategyInfo& info : strategy_catalog().strategies) {
    if (info.kind != StrategyInfo::Kind::Team) continue;
    const bool ddr_kind = info.kinematics == std::vector<Kinematics>{Kinematics::Differential};
    WorldSpec w = ddr_kind ? ddr : bcsla;
    w.team.name = info.name;
    // Its own parameters (as the loader gives a swapped strategy): a strategy registered at run
    // time (a plugin's, by another test) reads only the ones it declares.
    w.team.params.clear();
    for (const ParamInfo& p : info.params) w.team.params[p.name] = p.default_value;
    Rig r(w);
    EXPECT_EQ(r.team->capture_applies(), info.capture_applies) << info.name;
    EXPECT_EQ(r.sim->capture_applies(), info.capture_applies) << info.name;
    ++teams;
  }
  EXPECT_GE(teams, 5);
  EXPECT_FALSE(Rig(ddr).sim->capture_applies());
  EXPECT_TRUE(Rig(bcsla).sim->capture_applies());
  EXPECT_TRUE(Rig(bcsla).sim->senses_robot_visibility());  // it asks (dispersion search)
  EXPECT_TRUE(Rig(lilcs).sim->senses_robot_visibility());  // local views list the robots seen
  EXPECT_FALSE(Rig(greedy).sim->senses_robot_visibility());
}

// A team whose goal is not capture is never captured: the loop does not test the evader's
// capture condition. The same static evader is captured at once by the hunting team.
TEST(LoopNeeds, NoCaptureTestForATeamThatDoesNotHunt) {
  const std::string yaml =
      "name: ring\nseed: 1\nmax_steps: 5\nrobots:\n"
      "  - {id: 1, pose: [0.5, 0, 180]}\n  - {id: 2, pose: [0, 0.5, 270]}\n"
      "  - {id: 3, pose: [-0.5, 0, 0]}\n  - {id: 4, pose: [0, -0.5, 90]}\n"
      "evader: {pose: [0, 0, 0], strategy: static}\nteam: {strategy: greedy}\n";
  const WorldSpec spec = load_world_text(yaml, "ring.yaml", {}, strategy_catalog());
  Rig hunting(spec);
  EXPECT_EQ(hunting.sim->run(nullptr), Outcome::Captured);
  class Holding final : public TeamStrategy {
   public:
    TeamDecision decide(const TeamView&, RngStreams&) override { return {}; }
    bool capture_applies() const override { return false; }
  };
  Rig holding(spec, std::make_unique<Holding>());
  EXPECT_EQ(holding.sim->run(nullptr), Outcome::Timeout);
}

}  // namespace
