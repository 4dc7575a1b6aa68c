// The engine's noise model (docs/worlds.md "Noise"): wheel slip on the executed motion with
// dead-reckoned beliefs for global-frame strategies, and perception noise on measured
// positions. Zero sigmas are the noise-free loop, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "output/atomic_file.h"
#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "recording/trace_writer.h"
#include "engine/simulation.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

struct Rig {
  explicit Rig(const WorldSpec& s, std::unique_ptr<Team> t = nullptr)
      : episode(t ? std::make_unique<Episode>(s, std::move(t)) : std::make_unique<Episode>(s)),
        spec(episode->spec()),
        sim(parts_of(*episode).sim.get()) {}
  std::unique_ptr<Episode> episode;
  const WorldSpec& spec;
  Simulation* sim;
};

WorldSpec load(const std::string& yaml) {
  return load_world_text(yaml, "noise.yaml", {}, strategy_catalog());
}

// The noise keys are read by the loop from any team's parameters; greedy does not declare
// them in the catalog, so tests add them to the loaded spec directly.
WorldSpec with_noise(WorldSpec s, double slip, double sense) {
  s.team.params["slip_sigma"] = slip;
  s.team.params["sense_sigma"] = sense;
  return s;
}

std::string trace_of(const WorldSpec& spec) {
  hunt_test::TempDir d;
  const std::string path = (d / "trace.csv").string();
  {
    AtomicFile f(path);
    const EpisodeColumns cols = episode_columns(spec);
    TraceWriter w(f, cols.team, cols.evader);
    run_episode(spec, &w);
    f.commit();
  }
  return hunt_test::slurp(path);
}

// Four LILCS robots around a safety-motion evader in a walled arena.
const char* kLilcsWorld =
    "name: noise-lilcs\nseed: 3\nmax_steps: 400\nbounds: [-7, -7, 7, 7]\n"
    "obstacles:\n  - circle: {center: [2, 2], radius: 0.6}\n"
    "robots:\n  - {id: 1, pose: [-2.5, 0, 0]}\n  - {id: 2, pose: [0, -2.6, 90]}\n"
    "  - {id: 3, pose: [2.4, -0.5, 180]}\n  - {id: 4, pose: [-5, 5, 270]}\n"
    "evader: {pose: [0, 0.3, 90], strategy: safety-motion}\nteam: {strategy: lilcs}\n";

// A team that sends every robot toward one world point (a global-frame Position command).
class GoTo final : public TeamStrategy {
 public:
  explicit GoTo(Vec2 w) : w_(w) {}
  TeamDecision decide(const TeamView& v, RngStreams&) override {
    TeamDecision d;
    for (const RobotObs& r : v.robots)
      d.robots.push_back({r.id, Command::position(w_), "go", w_, {}});
    return d;
  }

 private:
  Vec2 w_;
};

}  // namespace

TEST(Noise, ModelReadsTheTeamParameters) {
  const NoiseModel none = NoiseModel::from({});
  EXPECT_FALSE(none.slip());
  EXPECT_FALSE(none.sense());
  const NoiseModel m = NoiseModel::from({{"slip_sigma", 0.05}, {"sense_sigma", 0.01}, {"x", 1}});
  EXPECT_DOUBLE_EQ(m.slip_sigma, 0.05);
  EXPECT_DOUBLE_EQ(m.sense_sigma, 0.01);
  EXPECT_THROW(NoiseModel::from({{"slip_sigma", -0.1}}), std::invalid_argument);
  EXPECT_THROW(NoiseModel::from({{"sense_sigma", std::nan("")}}), std::invalid_argument);
  // LILCS declares both keys (default 0); the loader rejects a negative value.
  const WorldSpec s = load(kLilcsWorld);
  EXPECT_EQ(s.team.params.at("slip_sigma"), 0.0);
  EXPECT_EQ(s.team.params.at("sense_sigma"), 0.0);
  EXPECT_THROW(
      load_world_text(kLilcsWorld, "noise.yaml", {"team.params.slip_sigma=-1"}, strategy_catalog()),
      InputError);
}

TEST(Noise, ZeroSigmasAreTheNoiseFreeLoopByteForByte) {
  // Keys present with value 0 and keys absent give the same trace, for a global-frame team
  // (greedy) and for LILCS.
  const WorldSpec greedy = load_world_for_run(hunt_test::world("greedy_arena.yaml"),
                                              {"max_steps=400"}, "", std::nullopt);
  const std::string a = trace_of(greedy);
  EXPECT_EQ(a, trace_of(with_noise(greedy, 0.0, 0.0)));
  EXPECT_GT(a.size(), 10000u);
  const WorldSpec lilcs = load(kLilcsWorld);
  WorldSpec lilcs_absent = lilcs;
  lilcs_absent.team.params.erase("slip_sigma");
  lilcs_absent.team.params.erase("sense_sigma");
  EXPECT_EQ(trace_of(lilcs), trace_of(lilcs_absent));
  // ...and a non-zero sigma does change it (the comparison can fail).
  EXPECT_NE(a, trace_of(with_noise(greedy, 0.02, 0.0)));
}

TEST(Noise, WithoutSlipTheBeliefIsTheTruth) {
  Rig r(load_world_for_run(hunt_test::world("greedy_arena.yaml"), {"max_steps=200"}, "",
                           std::nullopt));
  r.sim->start(nullptr);
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const TeamView v = r.sim->team_view();
    for (size_t k = 0; k < v.robots.size(); ++k) {
      const Pose& t = r.sim->state().agents[k].pose;
      ASSERT_EQ(r.sim->believed_pose(static_cast<int>(k)).p, t.p);
      ASSERT_EQ(v.robots[k].pose.p, t.p);
      ASSERT_EQ(v.robots[k].pose.heading, t.heading);
    }
  }
}

TEST(Noise, SlipMakesTheBeliefDriftFromTheTruth) {
  const WorldSpec spec = with_noise(load_world_for_run(hunt_test::world("greedy_arena.yaml"),
                                                       {"max_steps=600"}, "", std::nullopt),
                                    0.05, 0.0);
  Rig r(spec);
  r.sim->start(nullptr);
  double err_early = 0.0, err_late = 0.0;
  int differ = 0;
  std::vector<Pose> prev_belief(spec.robots.size());
  for (size_t i = 0; i < prev_belief.size(); ++i)
    prev_belief[i] = r.sim->believed_pose(static_cast<int>(i));
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const int t = r.sim->state().tick;
    const TeamView v = r.sim->team_view();
    for (size_t i = 0; i < spec.robots.size(); ++i) {
      const int ii = static_cast<int>(i);
      const Pose& b = r.sim->believed_pose(ii);
      // The team knows the believed pose...
      ASSERT_EQ(v.robots[i].pose.p, b.p);
      // ...which dead-reckons the commanded turn-and-step exactly.
      const Motion& c = r.sim->commanded_motion(ii);
      const double h = wrap_2pi(prev_belief[i].heading + c.beta);
      ASSERT_NEAR(wrap_pi(b.heading - h), 0.0, 1e-12);
      ASSERT_NEAR((b.p - (prev_belief[i].p + c.step * unit(h))).norm(), 0.0, 1e-12);
      prev_belief[i] = b;
      const Motion& x = r.sim->state().agents[i].motion;
      if (c.step > 0 && std::abs(x.step - c.step) > 1e-9) ++differ;
      const double e = (b.p - r.sim->state().agents[i].pose.p).norm();
      if (t == 50) err_early += e / spec.robots.size();
      if (r.sim->done()) err_late += e / spec.robots.size();  // the last tick, capture or not
    }
  }
  // Long enough for drift to build up (the run ends by capture or at max_steps = 600).
  ASSERT_GE(r.sim->state().tick, 300);
  EXPECT_GT(differ, 1000);             // executed steps differ from the commanded ones
  EXPECT_GT(err_late, 0.1);            // the odometry drifts...
  EXPECT_GT(err_late, 2 * err_early);  // ...and the drift grows
}

TEST(Noise, TeamViewPlacesWhatRobotsSeeThroughTheirBelief) {
  WorldSpec spec = with_noise(load(kLilcsWorld), 0.05, 0.0);
  spec.team.name = "greedy";
  spec.team.params = {{"tau_deg", 10}, {"slip_sigma", 0.05}};
  Rig r(spec);
  r.sim->start(nullptr);
  int checked = 0;
  double worst_truth = 0.0;
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const TeamView v = r.sim->team_view();
    if (!v.evader) continue;
    const SimState& s = r.sim->state();
    Vec2 sum = Vec2::Zero();
    int k = 0;
    for (size_t i = 0; i < spec.robots.size(); ++i) {
      if (std::find(v.evader_seen_by.begin(), v.evader_seen_by.end(), s.agents[i].id) ==
          v.evader_seen_by.end())
        continue;
      const Vec2 rel = PolarFrame::of_pose(s.agents[i].pose).to_local(s.evader().pose.p);
      sum += PolarFrame::of_pose(r.sim->believed_pose(static_cast<int>(i))).to_world(rel);
      ++k;
    }
    ASSERT_GT(k, 0);
    EXPECT_NEAR((*v.evader - sum / k).norm(), 0.0, 1e-9);
    worst_truth = std::max(worst_truth, (*v.evader - s.evader().pose.p).norm());
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_GT(worst_truth, 1e-3);  // the team's evader is not the true one
}

TEST(Noise, WorldTargetsAreAimedThroughTheBelievedPose) {
  // In open space the direction optimizer turns straight at the ideal position: the
  // commanded turn is the target's bearing in the robot's *believed* frame.
  WorldSpec spec = load(
      "name: goto\nseed: 2\nmax_steps: 300\nrobots:\n  - {id: 1, pose: [0, 0, 0]}\n"
      "  - {id: 2, pose: [0, 5, 0]}\nevader: {pose: [60, 60, 0], strategy: static}\n"
      "team: {strategy: greedy}\n");
  spec = with_noise(spec, 0.05, 0.0);
  const Vec2 w(40.0, 20.0);
  Rig r(spec, std::make_unique<GoTo>(w));
  r.sim->start(nullptr);
  int checked = 0;
  while (!r.sim->done()) {
    std::vector<Pose> before;
    for (int i = 0; i < 2; ++i) before.push_back(r.sim->believed_pose(i));
    r.sim->tick(nullptr);
    for (int i = 0; i < 2; ++i) {
      const double bearing = angle_of(PolarFrame::of_pose(before[i]).to_local(w));
      if (std::abs(bearing) > kPi / 2 - 1e-6) continue;
      EXPECT_NEAR(r.sim->commanded_motion(i).beta, bearing, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  // The robots believe they head for w, but slip took them elsewhere.
  EXPECT_GT((r.sim->state().agents[0].pose.p - r.sim->believed_pose(0).p).norm(), 0.05);
}

TEST(Noise, LocalViewsAreRelativeAndCarryTheCommandedMotion) {
  // With slip, LILCS's view is still the true relative geometry; its own last motion is the
  // commanded one, which differs from what the wheels did.
  Rig r(with_noise(load(kLilcsWorld), 0.05, 0.0));
  r.sim->start(nullptr);
  int seen = 0, slipped = 0;
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const SimState& s = r.sim->state();
    for (int i = 0; i < 4; ++i) {
      const LocalView v = r.sim->local_view(i);
      EXPECT_EQ(v.last_beta, r.sim->commanded_motion(i).beta);
      EXPECT_EQ(v.last_step, r.sim->commanded_motion(i).step);
      if (std::abs(v.last_beta - s.agents[i].motion.beta) > 1e-9) ++slipped;
      if (!v.evader) continue;
      const Vec2 truth = PolarFrame::of_pose(s.agents[i].pose).to_local(s.evader().pose.p);
      EXPECT_NEAR((v.evader->p - truth).norm(), 0.0, 1e-12);
      for (const LocalSeen& o : v.robots) {
        const Vec2 t = PolarFrame::of_pose(s.agents[i].pose).to_local(s.agents[o.id - 1].pose.p);
        EXPECT_NEAR((o.p - t).norm(), 0.0, 1e-12);
      }
      ++seen;
    }
  }
  EXPECT_GT(seen, 50);
  EXPECT_GT(slipped, 50);
}

TEST(Noise, SlipLeavesTheDecisionStreamsAlone) {
  // Robots alone in open space search with the random turn of eq. 1: their commanded turns
  // (drawn from the decision streams) are the same with and without slip, although the
  // executed motions differ.
  const std::string world =
      "name: lonely\nseed: 9\nmax_steps: 150\nrobots:\n  - {id: 1, pose: [0, 0, 0]}\n"
      "  - {id: 2, pose: [20, 0, 90]}\nevader: {pose: [-40, 40, 0], strategy: static}\n"
      "team: {strategy: lilcs}\n";
  Rig clean(load(world));
  Rig noisy(with_noise(load(world), 0.1, 0.05));
  clean.sim->start(nullptr);
  noisy.sim->start(nullptr);
  int differ = 0;
  while (!clean.sim->done()) {
    clean.sim->tick(nullptr);
    noisy.sim->tick(nullptr);
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(clean.sim->commanded_motion(i).beta, noisy.sim->commanded_motion(i).beta);
      if (clean.sim->state().agents[i].pose.p != noisy.sim->state().agents[i].pose.p) ++differ;
    }
  }
  EXPECT_GT(differ, 100);
}

TEST(Noise, PerceptionNoiseHasTheRequestedSpread) {
  // A static evader watched by two still robots (a team that never moves): the measured
  // positions scatter around the truth with σ per coordinate.
  class StillRobot final : public RobotController {
   public:
    AgentDecision decide(const LocalView& v, Rng&) override {
      AgentDecision d;
      d.id = v.self;
      return d;
    }
  };
  class Still final : public LocalTeam {
   public:
    std::unique_ptr<RobotController> make_controller(int) const override {
      return std::make_unique<StillRobot>();
    }
  };
  WorldSpec spec = load(
      "name: still\nseed: 5\nmax_steps: 2000\nrobots:\n  - {id: 1, pose: [-1.5, 0, 30]}\n"
      "  - {id: 2, pose: [1.5, 0.5, 200]}\nevader: {pose: [0, 1.0, 0], strategy: static}\n"
      "team: {strategy: lilcs}\n");
  spec = with_noise(spec, 0.0, 0.02);
  Rig r(spec, std::make_unique<Still>());
  r.sim->start(nullptr);
  double sum = 0, sum2 = 0, team2 = 0;
  int n = 0;
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const SimState& s = r.sim->state();
    for (int i = 0; i < 2; ++i) {
      const LocalView v = r.sim->local_view(i);
      ASSERT_TRUE(v.evader.has_value());
      const Vec2 e =
          v.evader->p - PolarFrame::of_pose(s.agents[i].pose).to_local(s.evader().pose.p);
      sum += e.x() + e.y();
      sum2 += e.squaredNorm();
      n += 2;
    }
    team2 += (*r.sim->team_view().evader - s.evader().pose.p).squaredNorm();
  }
  const double rms = std::sqrt(sum2 / n);
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(rms, 0.02, 0.002);
  // The team averages its two robots' measurements: σ/√2 per coordinate.
  EXPECT_NEAR(std::sqrt(team2 / (2.0 * r.sim->state().tick)), 0.02 / std::sqrt(2.0), 0.002);
}
