// Scripted teleports (the evader moved by hand, lilcs Simulation 3): a hand cannot put the
// evader where a robot stands, so a teleport whose target is covered waits until the spot is
// free, a later teleport overtakes one still waiting, and summary.json says when each happened.
#include <gtest/gtest.h>

#include <optional>

#include "engine/run_episode.h"
#include "engine/summary.h"
#include "engine/simulation.h"
#include "hunt/world_loader.h"
#include "physics/box2d_world.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

using namespace hunt;

namespace {

// Robot 1 goes to (0, 0) and stays there until tick `leave_at`, then heads for (-3, 0).
class ParkOnTheTarget : public TeamStrategy {
 public:
  explicit ParkOnTheTarget(int leave_at) : leave_at_(leave_at) {}
  bool capture_applies() const override { return false; }
  TeamDecision decide(const TeamView& view, RngStreams&) override {
    TeamDecision d;
    for (const auto& r : view.robots) {
      AgentDecision a;
      a.id = r.id;
      a.command = Command::position(view.tick < leave_at_ ? Vec2(0, 0) : Vec2(-3, 0));
      d.robots.push_back(a);
    }
    return d;
  }

 private:
  int leave_at_;
};

WorldSpec world(const std::string& events) {
  return load_world_text(
      "name: tp\nmax_steps: 80\nbounds: [-5, -5, 5, 5]\n"
      "robots:\n  - {id: 1, pose: [-1.5, 0, 0], max_step: 0.25}\n"
      "evader: {pose: [3, 3, 0], strategy: static}\nteam: {strategy: greedy}\n"
      "events:\n" +
          events,
      "tp.yaml", {}, strategy_catalog());
}

struct TeleportRun {
  std::vector<int> applied_at;
  std::optional<int> first_tick_at_origin;  // when the evader was first seen at (0, 0)
  bool overlap = false;                     // any tick with the evader's disc on the robot's
};

TeleportRun run(const WorldSpec& spec, int leave_at) {
  physics::Box2dWorld physics(spec);
  ParkOnTheTarget team(leave_at);
  const auto evader = make_evader_strategy(spec);
  const auto planner = make_motion_planner(spec);
  Simulation sim(spec, spec.seed, {&physics, &team, evader.get(), planner.get()});
  sim.start(nullptr);
  TeleportRun r;
  while (!sim.done()) {
    sim.tick(nullptr);
    const SimState& s = sim.state();
    const double gap = (s.agents[0].pose.p - s.evader().pose.p).norm();
    if (gap < spec.robots[0].radius + spec.evader.radius - 1e-9) r.overlap = true;
    if (!r.first_tick_at_origin && s.evader().pose.p.norm() < 1e-9) r.first_tick_at_origin = s.tick;
  }
  r.applied_at = sim.state().event_applied_at;
  return r;
}

}  // namespace

TEST(TeleportEvents, ATeleportOntoARobotWaitsUntilTheSpotIsFree) {
  const WorldSpec spec = world("  - {at: 20, teleport_evader: [0, 0]}\n");
  const TeleportRun r = run(spec, 40);
  ASSERT_EQ(r.applied_at.size(), 1u);
  // The robot parks on (0, 0) by tick 7 and leaves at tick 40: the evader arrives once its
  // disc is clear of the robot's (0.4 between centres at 0.25 a tick: two ticks later).
  EXPECT_GT(r.applied_at[0], 40);
  EXPECT_LE(r.applied_at[0], 43);
  EXPECT_EQ(r.first_tick_at_origin, std::optional<int>(r.applied_at[0]));
  EXPECT_FALSE(r.overlap);
}

TEST(TeleportEvents, AFreeTargetIsTakenAtItsTick) {
  const WorldSpec spec = world("  - {at: 20, teleport_evader: [0, 0]}\n");
  const TeleportRun r = run(spec, 10);  // gone from the target long before tick 20
  ASSERT_EQ(r.applied_at.size(), 1u);
  EXPECT_EQ(r.applied_at[0], 20);
  EXPECT_EQ(r.first_tick_at_origin, std::optional<int>(20));
}

TEST(TeleportEvents, ALaterTeleportOvertakesOneStillWaiting) {
  const WorldSpec spec =
      world("  - {at: 20, teleport_evader: [0, 0]}\n  - {at: 30, teleport_evader: [3, -3]}\n");
  const TeleportRun r = run(spec, 40);
  ASSERT_EQ(r.applied_at.size(), 2u);
  EXPECT_EQ(r.applied_at[0], -1);  // overtaken: never applied, not even after the robot left
  EXPECT_EQ(r.applied_at[1], 30);
  EXPECT_FALSE(r.first_tick_at_origin.has_value());
}

TEST(TeleportEvents, SummaryJsonSaysWhenEachTeleportHappened) {
  std::string path = HUNT_SOURCE_DIR;  // appended: GCC 12 warns falsely on `+` here (bug 105651)
  path += "/worlds/lilcs_sim3.yaml";
  const WorldSpec spec = load_world_file(path, {}, strategy_catalog());
  const EpisodeResult r = run_episode(spec, nullptr);
  ASSERT_EQ(r.teleports.size(), 1u);
  EXPECT_EQ(r.teleports[0].at, 51);
  EXPECT_EQ(r.teleports[0].applied_at, std::optional<int>(51));  // seed 1: the target is free
  const std::string json = summary_json(spec, r, false);
  EXPECT_NE(json.find("\"teleports\": [\n    {\n      \"at\": 51,\n      \"target\": [\n        "
                      "3,\n        -2\n"
                      "      ],\n      \"applied_at\": 51"),
            std::string::npos)
      << json;
}
