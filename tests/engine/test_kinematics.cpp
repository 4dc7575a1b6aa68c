// Per-agent kinematics in the loop: differential drive (ddr eq. 1) with controls
// clamped to the rhombus of eq. 14, omnidirectional agents, and convergence in dt.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.h"
#include "hunt/episode.h"
#include "hunt/registry.h"
#include "physics/box2d_world.h"
#include "strategies/direction_optimizer.h"

using namespace hunt;

namespace {

class FixedControls final : public TeamStrategy {
 public:
  FixedControls(double u3, double u4) : u3_(u3), u4_(u4) {}
  TeamDecision decide(const TeamView& v, RngStreams&) override {
    TeamDecision d;
    for (const auto& r : v.robots)
      d.robots.push_back({r.id, Command::controls(u3_, u4_), "drive", {}, {}});
    return d;
  }

 private:
  double u3_, u4_;
};

class OmniEvader final : public EvaderStrategy {
 public:
  OmniEvader(double u1, double u2) : u1_(u1), u2_(u2) {}
  EvaderDecision decide(const EvaderView&, Rng&) override {
    EvaderDecision d;
    d.command = Command::controls(u1_, u2_);
    d.state = "omni";
    return d;
  }
  bool captured(const EvaderView&) const override { return false; }

 private:
  double u1_, u2_;
};

WorldSpec ddr_world(double dt, int steps) {
  WorldSpec w;
  w.name = "ddr";
  w.dt = dt;
  w.max_steps = steps;
  AgentSpec r;
  r.id = 1;
  r.pose = {Vec2(3, 0), deg2rad(40)};
  r.kinematics = Kinematics::Differential;
  r.v_max = 1.0;
  r.b = 1.0;
  r.radius = 0.2;
  w.robots.push_back(r);
  w.evader.id = 0;
  w.evader.role = Role::Evader;
  w.evader.pose = {Vec2(-3, 0), 0.0};
  w.evader.kinematics = Kinematics::Omni;
  w.evader.v_max = 0.5;
  return w;
}

struct Result {
  Pose robot;
  Pose evader;
  double u3, u4, u1, u2;
};

// The evader above, by name (its controls from the world's evader params u1, u2).
const char* omni_evader() {
  static const char* name = [] {
    StrategyInfo info;
    info.name = "test-kinematics-omni";
    info.kinematics = {Kinematics::Omni};
    // Declared, as a world's parameters must be (check_world refuses keys not listed).
    for (const char* key : {"u1", "u2"}) {
      ParamInfo p;
      p.name = key;
      info.params.push_back(p);
    }
    register_evader_strategy(info, [](const WorldSpec& w) {
      return std::make_unique<OmniEvader>(w.evader_strategy.params.at("u1"),
                                          w.evader_strategy.params.at("u2"));
    });
    return "test-kinematics-omni";
  }();
  return name;
}

Result drive(double dt, double T, double u3, double u4, double u1, double u2) {
  const int steps = static_cast<int>(std::lround(T / dt));
  WorldSpec w = ddr_world(dt, steps);
  w.seed = 1;
  w.evader_strategy.name = omni_evader();
  w.evader_strategy.params = {{"u1", u1}, {"u2", u2}};
  // The direction optimizer of a team without d_safe / zeta_rmax_deg: 0.3 and 90°.
  Episode episode(w, std::make_unique<FixedControls>(u3, u4));
  episode.run();
  const auto& s = episode.state();
  return {s.agents[0].pose,        s.evader().pose,        s.agents[0].controls[0],
          s.agents[0].controls[1], s.evader().controls[0], s.evader().controls[1]};
}

}  // namespace

TEST(Kinematics, DifferentialControlsAreClampedToTheRhombus) {
  // Asking for more than eq. 14 allows: u3 is clamped to ±V_p, then |u4| ≤ (V_p − |u3|)/b.
  const Result a = drive(0.01, 0.05, 0.6, 5.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(a.u3, 0.6);
  EXPECT_NEAR(a.u4, 0.4, 1e-12);
  const Result b = drive(0.01, 0.05, -3.0, -1.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(b.u3, -1.0);
  EXPECT_DOUBLE_EQ(b.u4, 0.0);
  const Result c = drive(0.01, 0.05, 0.0, -2.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(c.u4, -1.0);
  for (double u3 : {-2.0, -0.7, -0.1, 0.0, 0.3, 0.99, 1.5})
    for (double u4 : {-3.0, -0.5, 0.0, 0.2, 4.0}) {
      const Result r = drive(0.01, 0.02, u3, u4, 0.0, 0.0);
      ASSERT_LE(std::abs(r.u4), (1.0 - std::abs(r.u3)) / 1.0 + 1e-12) << u3 << " " << u4;
      ASSERT_LE(std::abs(r.u3), 1.0);
    }
}

TEST(Kinematics, OmniSpeedIsBounded) {
  const Result r = drive(0.01, 1.0, 0.0, 0.0, 2.0, kPi / 2);
  EXPECT_DOUBLE_EQ(r.u1, 0.5);
  EXPECT_NEAR(r.evader.p.x(), -3.0, 1e-5);
  EXPECT_NEAR(r.evader.p.y(), 0.5, 1e-4);
}

TEST(Kinematics, DifferentialConvergesAsDtShrinks) {
  // Constant (u3, u4) drives an arc of radius u3/u4; explicit Euler is first order, so the
  // error roughly halves with dt.
  const double u3 = 0.5, u4 = 0.3, T = 2.0, th0 = deg2rad(40);
  const double th = th0 + u4 * T;
  const Vec2 exact(3 + (u3 / u4) * (std::sin(th) - std::sin(th0)),
                   0 - (u3 / u4) * (std::cos(th) - std::cos(th0)));
  double prev = 1e9;
  for (double dt : {0.02, 0.01, 0.005}) {
    const Result r = drive(dt, T, u3, u4, 0.0, 0.0);
    const double err = (r.robot.p - exact).norm();
    EXPECT_NEAR(r.robot.heading, th, 1e-9);
    EXPECT_LT(err, prev * 0.6) << "dt " << dt;
    EXPECT_LT(err, 0.02);
    prev = err;
  }
}
