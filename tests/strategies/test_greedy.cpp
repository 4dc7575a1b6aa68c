// The greedy baseline team, and the team side of the catalog and factory.
#include "strategies/greedy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/rng.h"
#include "strategies/catalog.h"
#include "strategies/direction_optimizer.h"
#include "strategies/factory.h"

namespace hunt {
namespace {

constexpr double kDeg = kPi / 180.0;

// One stream per robot id, as the simulation provides them.
class Streams final : public RngStreams {
 public:
  explicit Streams(uint64_t seed) : seed_(seed) {}
  Rng& robot(int id) override {
    auto it = streams_.find(id);
    if (it == streams_.end())
      it = streams_.emplace(id, Rng(seed_, static_cast<uint64_t>(id))).first;
    return it->second;
  }

 private:
  uint64_t seed_;
  std::map<int, Rng> streams_;
};

RobotObs robot(int id, Vec2 p, double heading, double max_step = 0.1) {
  RobotObs r;
  r.id = id;
  r.pose.p = p;
  r.pose.heading = heading;
  r.max_step = max_step;
  r.scan = empty_scan(3.0);
  return r;
}

TeamView three_robots() {
  TeamView v;
  v.tick = 1;
  v.robots = {robot(1, {0, 0}, 0.0), robot(4, {1, 2}, 1.0, 0.15), robot(2, {-3, 1}, -2.5)};
  return v;
}

Params greedy_params(double tau_deg = 10) {
  return {{"tau_deg", tau_deg}, {"d_safe", 0.3}, {"zeta_rmax_deg", 90}};
}

TEST(Greedy, SeenEvaderEveryRobotHeadsForIt) {
  TeamView v = three_robots();
  v.evader = Vec2(2.0, 3.0);
  v.evader_seen_by = {4};
  GreedyTeam g(greedy_params());
  Streams rng(1);
  const TeamDecision d = g.decide(v, rng);
  ASSERT_EQ(d.robots.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const AgentDecision& a = d.robots[i];
    EXPECT_EQ(a.id, v.robots[i].id);
    EXPECT_EQ(a.command.kind, Command::Kind::Position);
    EXPECT_EQ(a.command.target, Vec2(2.0, 3.0));
    EXPECT_EQ(a.state, "pursue");
    ASSERT_TRUE(a.ideal.has_value());
    EXPECT_EQ(*a.ideal, Vec2(2.0, 3.0));
  }
}

TEST(Greedy, UnseenEvaderRandomSearchTurnsByExactlyTau) {
  for (double tau_deg : {10.0, 25.0}) {
    TeamView v = three_robots();
    GreedyTeam g(greedy_params(tau_deg));
    Streams rng(5);
    int left = 0, right = 0;
    for (int tick = 1; tick <= 100; ++tick) {
      v.tick = tick;
      const TeamDecision d = g.decide(v, rng);
      ASSERT_EQ(d.robots.size(), 3u);
      for (std::size_t i = 0; i < 3; ++i) {
        const AgentDecision& a = d.robots[i];
        RobotObs& r = v.robots[i];
        EXPECT_EQ(a.id, r.id);
        EXPECT_EQ(a.state, "search");
        EXPECT_FALSE(a.ideal.has_value());
        ASSERT_EQ(a.command.kind, Command::Kind::Direction);
        EXPECT_DOUBLE_EQ(a.command.step, r.max_step);
        EXPECT_NEAR(a.command.target.norm(), 1.0, 1e-12);
        const double turn = wrap_pi(angle_of(a.command.target) - r.pose.heading);
        EXPECT_NEAR(std::abs(turn), tau_deg * kDeg, 1e-12);
        (turn > 0 ? left : right)++;
        r.pose.heading = angle_of(a.command.target);  // as if it moved along it
      }
    }
    EXPECT_GT(left, 100);
    EXPECT_GT(right, 100);
  }
}

TEST(Greedy, SearchTurnSignFollowsEquationOne) {
  // sig = −1 when u < 0.5, and the turn is Rot(−τ·sig): u < 0.5 turns left (+τ).
  TeamView v = three_robots();
  GreedyTeam g(greedy_params());
  Streams rng(11);
  for (int tick = 0; tick < 40; ++tick) {
    std::map<int, bool> expect_left;
    for (const RobotObs& r : v.robots) {
      Rng probe = rng.robot(r.id);
      expect_left[r.id] = probe.uniform01() < 0.5;
    }
    const TeamDecision d = g.decide(v, rng);
    for (std::size_t i = 0; i < d.robots.size(); ++i) {
      const double turn = wrap_pi(angle_of(d.robots[i].command.target) - v.robots[i].pose.heading);
      EXPECT_EQ(turn > 0, expect_left[d.robots[i].id]);
    }
  }
}

TEST(Greedy, SameSeedSameDecisions) {
  auto run = [](uint64_t seed) {
    TeamView v = three_robots();
    GreedyTeam g(greedy_params());
    Streams rng(seed);
    std::vector<double> angles;
    for (int tick = 1; tick <= 30; ++tick) {
      const TeamDecision d = g.decide(v, rng);
      for (std::size_t i = 0; i < d.robots.size(); ++i) {
        angles.push_back(angle_of(d.robots[i].command.target));
        v.robots[i].pose.heading = angles.back();
      }
    }
    return angles;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(Greedy, EachRobotDrawsFromItsOwnStream) {
  // Removing a robot leaves the others' draws unchanged.
  TeamView all = three_robots();
  TeamView two = all;
  two.robots.erase(two.robots.begin() + 1);
  GreedyTeam g(greedy_params());
  Streams a(3), b(3);
  for (int tick = 1; tick <= 20; ++tick) {
    const TeamDecision da = g.decide(all, a);
    const TeamDecision db = g.decide(two, b);
    EXPECT_EQ(da.robots[0].command.target, db.robots[0].command.target) << "tick " << tick;
    EXPECT_EQ(da.robots[2].command.target, db.robots[1].command.target) << "tick " << tick;
  }
}

TEST(TeamCatalog, GreedyParametersAndDefaults) {
  const StrategyInfo* s = strategy_catalog().find(StrategyInfo::Kind::Team, "greedy");
  ASSERT_NE(s, nullptr);
  EXPECT_FALSE(s->summary.empty());
  EXPECT_EQ(s->min_robots, 1);
  ASSERT_NE(s->param("tau_deg"), nullptr);
  EXPECT_DOUBLE_EQ(s->param("tau_deg")->default_value, 10.0);
  const ParamInfo* d = s->param("d_safe");
  ASSERT_NE(d, nullptr);
  EXPECT_DOUBLE_EQ(d->default_value, 0.3);
  EXPECT_EQ(d->lo, 0.0);
  EXPECT_TRUE(d->lo_open);
  const ParamInfo* z = s->param("zeta_rmax_deg");
  ASSERT_NE(z, nullptr);
  EXPECT_DOUBLE_EQ(z->default_value, 90.0);
  EXPECT_EQ(z->lo, 0.0);
  EXPECT_TRUE(z->lo_open);
  EXPECT_EQ(z->hi, 180.0);
  EXPECT_FALSE(z->hi_open);
  for (const auto& p : s->params) EXPECT_NE(p.help.find("Table I"), std::string::npos) << p.name;
  EXPECT_EQ(strategy_catalog().find(StrategyInfo::Kind::Evader, "greedy"), nullptr);
}

TEST(TeamFactory, BuildsGreedyAndRejectsUnknownNames) {
  WorldSpec w;
  w.team.name = "greedy";
  w.team.params = greedy_params(20);
  const auto t = make_team_strategy(w);
  const auto* g = dynamic_cast<const GreedyTeam*>(t.get());
  ASSERT_NE(g, nullptr);
  EXPECT_NEAR(g->tau(), 20 * kDeg, 1e-15);
  w.team.name = "greedyy";
  EXPECT_THROW(make_team_strategy(w), std::invalid_argument);
}

TEST(MotionPlannerFactory, UsesTeamParametersOrThePapersDefaults) {
  WorldSpec w;
  w.team.name = "greedy";
  w.team.params = {{"tau_deg", 10}, {"d_safe", 0.45}, {"zeta_rmax_deg", 60}};
  auto p = make_motion_planner(w);
  const auto* opt = dynamic_cast<const DirectionOptimizer*>(p.get());
  ASSERT_NE(opt, nullptr);
  EXPECT_DOUBLE_EQ(opt->d_safe(), 0.45);
  EXPECT_NEAR(opt->zeta_rmax(), kPi / 3, 1e-15);
  EXPECT_NEAR(p->plan(empty_scan(3.0), 1.0, 2.0, 0.1).beta, kPi / 3, 1e-15);

  w.team.params = {};  // a strategy without those parameters
  p = make_motion_planner(w);
  opt = dynamic_cast<const DirectionOptimizer*>(p.get());
  ASSERT_NE(opt, nullptr);
  EXPECT_DOUBLE_EQ(opt->d_safe(), 0.3);
  EXPECT_NEAR(opt->zeta_rmax(), kPi / 2, 1e-15);
}

}  // namespace
}  // namespace hunt
