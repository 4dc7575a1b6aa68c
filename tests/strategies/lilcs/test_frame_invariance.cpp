// Frame invariance, the proof that LILCS uses only local frames: rotating and translating a
// whole world (agents, headings, obstacles) changes none of its decisions. Both worlds run
// through the real loop (Box2D, the safety-motion evader, direction optimization); every
// robot's state, its command and ideal position in its own frame, and every executed turn
// and step agree tick by tick to floating-point tolerance (Box2D keeps positions in float).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "hunt/world_loader.h"
#include "lilcs_test_support.h"
#include "strategies/catalog.h"

using namespace hunt;
using lilcs_test::Rig;

namespace {

struct Transform {
  double deg = 0.0;
  Vec2 t = Vec2::Zero();
  Vec2 p(double x, double y) const { return rotate(Vec2(x, y), deg2rad(deg)) + t; }
  double h(double heading_deg) const { return heading_deg + deg; }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string pt(const Vec2& v) { return "[" + num(v.x()) + ", " + num(v.y()) + "]"; }

// An unbounded world with obstacles of every kind, four robots (one starts out of sight)
// and a safety-motion evader, moved as a whole by `T`. No walls: bounds are axis-aligned.
std::string world(const Transform& T, const std::string& extra_params = "") {
  std::string s = "name: lilcs-frame\nseed: 4\nmax_steps: 400\nobstacles:\n";
  s += "  - circle: {center: " + pt(T.p(1.0, 2.4)) + ", radius: 0.5}\n";
  s += "  - box: {center: " + pt(T.p(-2.5, -2.0)) +
       ", size: [1.2, 0.6], angle_deg: " + num(T.h(25.0)) + "}\n";
  s += "  - polygon: {points: [" + pt(T.p(3.0, -1.5)) + ", " + pt(T.p(4.2, -1.2)) + ", " +
       pt(T.p(3.4, -0.2)) + "]}\n";
  s += "robots:\n";
  const double r[4][3] = {
      {-2.8, -0.5, 10.0}, {0.6, -2.9, 80.0}, {1.0, 3.6, 270.0}, {-6.8, 3.9, 300.0}};
  for (int i = 0; i < 4; ++i)
    s += "  - {id: " + std::to_string(i + 1) + ", pose: [" + num(T.p(r[i][0], r[i][1]).x()) + ", " +
         num(T.p(r[i][0], r[i][1]).y()) + ", " + num(T.h(r[i][2])) + "]}\n";
  s += "evader: {pose: [" + num(T.p(0.2, 0.1).x()) + ", " + num(T.p(0.2, 0.1).y()) + ", " +
       num(T.h(100.0)) + "], strategy: safety-motion}\n";
  s += "team: {strategy: lilcs" + (extra_params.empty() ? "" : ", params: {" + extra_params + "}") +
       "}\n";
  return s;
}

WorldSpec load(const std::string& text) {
  return load_world_text(text, "frame.yaml", {}, strategy_catalog());
}

struct Compared {
  int ticks = 0;
  double worst_target = 0.0, worst_beta = 0.0, worst_step = 0.0, worst_rel = 0.0;
  bool states_equal = true;
  std::set<std::string> states_seen;
};

// Runs both worlds in lockstep and compares everything frame-free.
Compared compare(const WorldSpec& a, const WorldSpec& b, const Transform& T) {
  Rig ra(a), rb(b);
  ra.sim->start(nullptr);
  rb.sim->start(nullptr);
  Compared c;
  while (!ra.sim->done() && !rb.sim->done()) {
    const size_t before = ra.team.log.size();
    ra.sim->tick(nullptr);
    rb.sim->tick(nullptr);
    ++c.ticks;
    EXPECT_EQ(ra.team.log.size(), rb.team.log.size());
    for (size_t k = before; k < ra.team.log.size() && k < rb.team.log.size(); ++k) {
      const auto& x = ra.team.log[k];
      const auto& y = rb.team.log[k];
      c.states_seen.insert(x.state);
      if (x.id != y.id || x.state != y.state || x.command.kind != y.command.kind ||
          x.has_ideal != y.has_ideal)
        c.states_equal = false;
      c.worst_target = std::max(c.worst_target, (x.command.target - y.command.target).norm());
      if (x.has_ideal) c.worst_target = std::max(c.worst_target, (x.ideal - y.ideal).norm());
    }
    const auto& sa = ra.sim->state();
    const auto& sb = rb.sim->state();
    for (size_t i = 0; i < sa.agents.size(); ++i) {
      c.worst_beta =
          std::max(c.worst_beta, std::abs(sa.agents[i].motion.beta - sb.agents[i].motion.beta));
      c.worst_step =
          std::max(c.worst_step, std::abs(sa.agents[i].motion.step - sb.agents[i].motion.step));
      // Positions relative to robot 1, brought back by the inverse transform.
      const Vec2 da = sa.agents[i].pose.p - sa.agents[0].pose.p;
      const Vec2 db = rotate(sb.agents[i].pose.p - sb.agents[0].pose.p, -deg2rad(T.deg));
      c.worst_rel = std::max(c.worst_rel, (da - db).norm());
    }
    if (!c.states_equal) break;
  }
  EXPECT_EQ(ra.sim->state().outcome, rb.sim->state().outcome);
  EXPECT_EQ(ra.sim->state().tick, rb.sim->state().tick);
  return c;
}

}  // namespace

TEST(FrameInvariance, RotatedAndTranslatedWorldMakesTheSameDecisions) {
  const WorldSpec a = load(world(Transform{}));
  for (const Transform& T : {Transform{33.3, Vec2(7.5, -4.25)}, Transform{-121.0, Vec2(-15.0, 9.0)},
                             Transform{90.0, Vec2(0.0, 0.0)}}) {
    SCOPED_TRACE("rotation " + num(T.deg));
    const WorldSpec b = load(world(T));
    const Compared c = compare(a, b, T);
    EXPECT_TRUE(c.states_equal);
    EXPECT_GT(c.ticks, 50);
    std::printf("rotation %g: %d ticks, worst target %.3g, turn %.3g rad, step %.3g, rel %.3g\n",
                T.deg, c.ticks, c.worst_target, c.worst_beta, c.worst_step, c.worst_rel);
    // Box2D keeps positions in float (ulp ~1e-6 at 10 units), so the two runs drift apart by
    // rounding only: ~1e-4 after 400 ticks. A quarter turn about the origin is exact in
    // float, and there they agree to double precision.
    const double tol = T.t.isZero() && std::fmod(T.deg, 90.0) == 0.0 ? 1e-9 : 1e-3;
    EXPECT_LT(c.worst_target, tol);  // Σ_i coordinates of commands and ideal positions
    EXPECT_LT(c.worst_beta, tol);    // executed turns (radians)
    EXPECT_LT(c.worst_step, tol);    // executed steps
    EXPECT_LT(c.worst_rel, tol);     // the whole configuration, up to the rigid motion
    // The run exercises the full state machine, so every branch was compared.
    for (const char* s : {"search", "pursue", "catch", "predict"})
      EXPECT_TRUE(c.states_seen.count(s)) << s;
  }
}

TEST(FrameInvariance, HoldsUnderWheelSlipAndPerceptionNoise) {
  // Noise draws come from per-robot streams and act in each robot's frame, so the rotated
  // world slips and mis-measures exactly alike: LILCS still decides the same.
  const std::string noise = "slip_sigma: 0.05, sense_sigma: 0.01";
  const Transform T{57.0, Vec2(-3.0, 11.0)};
  const Compared c = compare(load(world(Transform{}, noise)), load(world(T, noise)), T);
  EXPECT_TRUE(c.states_equal);
  EXPECT_GT(c.ticks, 50);
  EXPECT_LT(c.worst_target, 1e-3);
  EXPECT_LT(c.worst_beta, 1e-3);
  EXPECT_LT(c.worst_rel, 1e-3);
}

TEST(FrameInvariance, TheComparisonDetectsADifferentWorld) {
  // The check can fail: the same world with one obstacle moved by 0.3 decides differently.
  const Transform T{};
  std::string moved = world(T);
  const std::string from = "center: " + pt(T.p(1.0, 2.4));
  moved.replace(moved.find(from), from.size(), "center: " + pt(T.p(1.3, 2.4)));
  const Compared c = compare(load(world(T)), load(moved), T);
  EXPECT_TRUE(!c.states_equal || c.worst_target > 1e-3 || c.worst_rel > 1e-3);
}
