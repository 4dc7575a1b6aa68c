// The simulation loop end to end with the real physics and strategies: capture, events,
// failures, kinematics, and the no-overlap invariant.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "engine/simulation.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"
#include "test_helpers.h"

using namespace hunt;

namespace {

WorldSpec load(const std::string& yaml) {
  return load_world_text(yaml, "test.yaml", {}, strategy_catalog());
}

// Robots evenly on a circle of radius R around an evader at the origin.
std::string ring_world(int n, double R, const std::string& evader_strategy, int max_steps,
                       double rotation_deg = 0.0) {
  std::string s = "name: ring\nmax_steps: " + std::to_string(max_steps) + "\nrobots:\n";
  for (int i = 0; i < n; ++i) {
    const double a = deg2rad(rotation_deg + 360.0 * i / n);
    s += "  - {id: " + std::to_string(i + 1) + ", pose: [" + std::to_string(R * std::cos(a)) +
         ", " + std::to_string(R * std::sin(a)) + ", 0]}\n";
  }
  s += "evader: {pose: [0, 0, 0], strategy: " + evader_strategy + "}\nteam: {strategy: greedy}\n";
  return s;
}

// A team that never ends the episode in capture (so a crowd keeps jostling to max_steps).
class NoCapture final : public TeamStrategy {
 public:
  explicit NoCapture(std::unique_ptr<Team> inner)
      : inner_(dynamic_cast<TeamStrategy*>(inner.release())) {}
  bool needs_robot_visibility() const override { return inner_->needs_robot_visibility(); }
  bool capture_applies() const override { return false; }
  TeamDecision decide(const TeamView& v, RngStreams& rng) override {
    return inner_->decide(v, rng);
  }

 private:
  std::unique_ptr<TeamStrategy> inner_;  // the tests give it global teams only
};

struct Rig {
  std::unique_ptr<Episode> episode;
  Simulation* sim = nullptr;
  const EvaderStrategy* evader = nullptr;
};

Rig make_run(const WorldSpec& spec, bool capture_applies = true) {
  Rig r;
  r.episode = capture_applies ? std::make_unique<Episode>(spec)
                              : std::make_unique<Episode>(
                                    spec, std::make_unique<NoCapture>(make_team_strategy(spec)));
  r.sim = parts_of(*r.episode).sim.get();
  r.evader = parts_of(*r.episode).evader.get();
  return r;
}

}  // namespace

TEST(Capture, FourRobotsAtCatchRadiusCaptureAtOnce) {
  for (double rot : {0.0, 10.0, 22.5, 45.0, 77.0}) {
    const WorldSpec spec = load(ring_world(4, 0.5, "safety-motion", 50, rot));
    const EpisodeResult r = run_episode(spec, nullptr);
    EXPECT_EQ(r.outcome, Outcome::Captured) << "rotation " << rot;
    ASSERT_TRUE(r.capture_step.has_value());
    EXPECT_EQ(*r.capture_step, 0);
  }
}

TEST(Capture, FourRobotsAtBesiegingRadiusDoNotCaptureAtOnce) {
  const WorldSpec spec = load(ring_world(4, 2.0, "static", 50));
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  EXPECT_FALSE(r.sim->done());
  EXPECT_FALSE(r.evader->captured(r.sim->evader_view()));
}

TEST(Capture, GreedyTeamClosesInAndCapturesAStaticEvader) {
  const WorldSpec spec = load(ring_world(4, 2.0, "static", 200));
  const EpisodeResult r = run_episode(spec, nullptr);
  EXPECT_EQ(r.outcome, Outcome::Captured);
  ASSERT_TRUE(r.capture_step.has_value());
  EXPECT_GT(*r.capture_step, 10);  // it takes ~15 steps of 0.1 to close 1.5
  EXPECT_EQ(r.collisions, 0);      // D_safe keeps everyone apart
}

TEST(Capture, CaptureIsExactlyNoFeasibleDirection) {
  // Run a greedy hunt and check at every tick that the loop's outcome agrees with the
  // evader's own capture test on a fresh view.
  const WorldSpec spec = load(ring_world(3, 1.5, "safety-motion", 400));
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const bool now = r.evader->captured(r.sim->evader_view());
    ASSERT_EQ(now, r.sim->state().outcome == Outcome::Captured) << "tick " << r.sim->state().tick;
  }
}

TEST(Evader, MovesInOpenSpace) {
  const WorldSpec spec = load(
      "name: open\nmax_steps: 10\nrobots:\n  - {id: 1, pose: [-20, 0, 0]}\n"
      "evader: {pose: [0, 0, 0], strategy: safety-motion}\nteam: {strategy: greedy}\n");
  Rig r = make_run(spec);
  r.sim->run(nullptr);
  const Vec2 p = r.sim->state().evader().pose.p;
  EXPECT_GT(p.norm(), 0.5);  // ten random-walk steps of 0.1 with ±10° turns
  EXPECT_LE(p.norm(), 1.0 + 1e-5);
}

TEST(Events, FailedRobotStopsAndIsReported) {
  const WorldSpec spec = load(
      "name: f\nmax_steps: 40\nrobots:\n"
      "  - {id: 1, pose: [-3, 0, 0], fail_at: 5}\n  - {id: 2, pose: [-3, 1, 0]}\n"
      "evader: {pose: [0, 0, 180], strategy: static}\nteam: {strategy: greedy}\n"
      "events:\n  - {at: 10, fail: 2}\n");
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  Vec2 p1, p2;
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    const int t = r.sim->state().tick;
    if (t == 5) p1 = r.sim->state().agents[0].pose.p;
    if (t == 10) p2 = r.sim->state().agents[1].pose.p;
    if (t > 5) {
      ASSERT_TRUE(r.sim->state().agents[0].failed);
      ASSERT_EQ(r.sim->state().agents[0].pose.p, p1);
    }
    if (t > 10) {
      ASSERT_EQ(r.sim->state().agents[1].pose.p, p2);
    }
  }
  const TeamView v = r.sim->team_view();
  EXPECT_TRUE(v.robots.empty());
  EXPECT_EQ(v.failed, (std::vector<int>{1, 2}));
}

TEST(Events, TeleportMovesTheEvader) {
  const WorldSpec spec = load(
      "name: t\nmax_steps: 3\nrobots:\n  - {id: 1, pose: [-3, 0, 0]}\n"
      "evader: {pose: [0, 0, 180], strategy: static}\nteam: {strategy: greedy}\n"
      "events:\n  - {at: 2, teleport_evader: [5, 5]}\n");
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  r.sim->tick(nullptr);
  EXPECT_NEAR(r.sim->state().evader().pose.p.x(), 0.0, 1e-6);
  r.sim->tick(nullptr);
  EXPECT_NEAR(r.sim->state().evader().pose.p.x(), 5.0, 1e-5);
  EXPECT_NEAR(r.sim->state().evader().pose.p.y(), 5.0, 1e-5);
}

TEST(Views, TeamViewSharesTheEvaderOnlyWhenSeen) {
  const WorldSpec spec = load(
      "name: v\nmax_steps: 3\nrobots:\n  - {id: 1, pose: [-2, 0, 0]}\n  - {id: 2, pose: [-9, 0, "
      "0]}\n"
      "evader: {pose: [0, 0, 180], strategy: static}\nteam: {strategy: greedy}\n");
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  r.sim->tick(nullptr);
  TeamView v = r.sim->team_view();
  ASSERT_TRUE(v.evader.has_value());
  EXPECT_EQ(v.evader_seen_by, (std::vector<int>{1}));
  const WorldSpec far = load(
      "name: v\nmax_steps: 3\nrobots:\n  - {id: 1, pose: [-5, 0, 0]}\n"
      "evader: {pose: [0, 0, 180], strategy: static}\nteam: {strategy: greedy}\n");
  Rig q = make_run(far);
  q.sim->start(nullptr);
  q.sim->tick(nullptr);
  EXPECT_FALSE(q.sim->team_view().evader.has_value());
}

TEST(Views, LocalViewIsInTheRobotsOwnFrame) {
  const WorldSpec spec = load(
      "name: l\nmax_steps: 3\nrobots:\n  - {id: 1, pose: [1, 1, 90]}\n  - {id: 2, pose: [1, 3, "
      "0]}\n"
      "evader: {pose: [0, 1, 0], strategy: static}\nteam: {strategy: lilcs}\n");
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  // sense() runs inside tick(); build the view after one tick of a static world.
  const LocalView v = r.sim->local_view(0);
  ASSERT_EQ(v.robots.size(), 1u);
  const Vec2 me = r.sim->state().agents[0].pose.p;
  const double h = r.sim->state().agents[0].pose.heading;
  const Vec2 expect = rotate(r.sim->state().agents[1].pose.p - me, -h);
  EXPECT_NEAR((v.robots[0].p - expect).norm(), 0.0, 1e-9);
  ASSERT_TRUE(v.evader.has_value());
  // The evader is 1 to the robot's left... heading 90° means its left is −x.
  const Vec2 e = rotate(r.sim->state().evader().pose.p - me, -h);
  EXPECT_NEAR((v.evader->p - e).norm(), 0.0, 1e-9);
}

// Every view carries each agent's whole body, as the world gives it (one AgentBody, copied whole).
TEST(Views, CarryEachAgentsWholeBody) {
  const WorldSpec spec = load(
      "name: b\nmax_steps: 3\nrobots:\n"
      "  - {id: 1, pose: [0, 0, 0], radius: 0.25, max_step: 0.15, sensing_range: 4}\n"
      "  - {id: 2, pose: [1, 0, 0], radius: 0.3, max_step: 0.05, sensing_range: 2.5}\n"
      "evader: {pose: [2, 0, 0], radius: 0.15, max_step: 0.12, sensing_range: 3.5, "
      "strategy: static}\nteam: {strategy: greedy}\n");
  ASSERT_NE(spec.robots[0].body(), spec.robots[1].body());
  ASSERT_NE(spec.robots[0].body(), spec.evader.body());
  Rig r = make_run(spec);
  r.sim->start(nullptr);
  r.sim->tick(nullptr);
  const TeamView t = r.sim->team_view();
  ASSERT_EQ(t.robots.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(t.robots[i].body(), spec.robots[i].body()) << i;
    EXPECT_EQ(r.sim->local_view(static_cast<int>(i)).body(), spec.robots[i].body()) << i;
  }
  EXPECT_EQ(t.evader_body, spec.evader.body());
  const EvaderView e = r.sim->evader_view();
  EXPECT_EQ(e.body(), spec.evader.body());
  ASSERT_EQ(e.robots.size(), 2u);  // both within its 3.5
  for (const auto& seen : e.robots)
    EXPECT_EQ(seen.body(), spec.robot_by_id(seen.id)->body()) << seen.id;
}

TEST(Invariants, LongRandomEpisodeNoOverlapBeyondSlop) {
  // Twelve greedy robots in a cluttered arena crowd around a random evader for 3000
  // ticks: capture is switched off so the jostling goes on the whole time.
  std::string s =
      "name: crowd\nseed: 5\nmax_steps: 3000\nbounds: [-5, -5, 5, 5]\nobstacles:\n"
      "  - circle: {center: [0, 0], radius: 1.0}\n  - box: {center: [3, -3], size: [1, 2], "
      "angle_deg: 20}\n"
      "robots:\n";
  int id = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      s += "  - {id: " + std::to_string(id++) + ", pose: [" + std::to_string(-4 + 0.6 * i) + ", " +
           std::to_string(2 + 0.6 * j) + ", " + std::to_string(30 * i + 70 * j) + "]}\n";
  s += "evader: {pose: [3, 3, 0], strategy: random}\nteam: {strategy: greedy}\n";
  const WorldSpec spec = load(s);
  Rig r = make_run(spec, false);
  r.sim->start(nullptr);
  double worst = 1e9;
  while (!r.sim->done()) {
    r.sim->tick(nullptr);
    worst = std::min(worst, r.sim->state().min_clearance);
    const auto& agents = r.sim->state().agents;
    for (const auto& a : agents) ASSERT_TRUE(spec.bounds->contains(a.pose.p, 0.2 - 0.011));
  }
  EXPECT_EQ(r.sim->state().tick, 3000);
  EXPECT_GE(worst, -0.01);  // Box2D's slop is 0.005 per body
  EXPECT_LT(worst, 0.15);   // the crowd really did press together
  std::cout << "worst clearance " << worst << ", contacts " << r.sim->state().collisions << "\n";
}

TEST(Invariants, SummaryMatchesState) {
  const WorldSpec spec =
      load_world_for_run(hunt_test::world("greedy_open.yaml"), {}, "", std::nullopt);
  const EpisodeResult r = run_episode(spec, nullptr);
  EXPECT_EQ(r.robots, 5);
  EXPECT_EQ(r.failed_robots, (std::vector<int>{2}));
  EXPECT_GE(r.min_clearance, -0.01);
  EXPECT_LE(r.steps, spec.max_steps);
}
