// The evader's safety-motion strategy and capture test (bcsla eqs 9–11).
#include "strategies/safety_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/rng.h"
#include "hunt/sensing.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

namespace hunt {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kR = 0.2;   // agent radius
constexpr double kVe = 0.1;  // evader step
constexpr double kLsafe = 0.39;
constexpr int kQ = 24;

// Exact nearest distance from the origin to the disc (c, r) inside sector t's wedge
// (centre to nearest surface point in the sector); nullopt if they do not meet.
std::optional<double> disc_in_wedge(const Vec2& c, double r, int t) {
  const double lo = sector_lo(t), hi = sector_hi(t);
  double rel = std::fmod(std::atan2(c.y(), c.x()) - lo, kTwoPi);
  if (rel < 0) rel += kTwoPi;
  if (rel <= hi - lo) return c.norm() - r;  // the disc's nearest point lies in the wedge
  // Otherwise the nearest point of disc ∩ wedge lies on one of the wedge's edge rays.
  std::optional<double> best;
  for (double edge : {lo, hi}) {
    const Vec2 u = unit(edge);
    const double b = u.dot(c);
    const double disc = b * b - c.squaredNorm() + r * r;
    if (b > 0 && disc >= 0) {
      const double s = b - std::sqrt(disc);
      if (!best || s < *best) best = s;
    }
  }
  return best;
}

// The evader's scan (evader at the origin, heading 0) of robots at the given centres.
SectorScan scan_of_discs(const std::vector<Vec2>& centres, double range = 3.0) {
  SectorScan s = empty_scan(range);
  for (int t = 0; t < kSectors; ++t) {
    auto& rd = s.sectors[static_cast<std::size_t>(t)];
    for (const Vec2& c : centres) {
      const auto d = disc_in_wedge(c, kR, t);
      if (d && *d <= range && (!rd.hit || *d < rd.distance)) {
        rd.hit = true;
        rd.distance = *d;
        rd.what = HitKind::Robot;
      }
    }
  }
  return s;
}

std::vector<Vec2> ring(int n, double R, double phase) {
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j) out.push_back(R * unit(phase + kTwoPi * j / n));
  return out;
}

EvaderView view_of(const SectorScan& scan, double heading = 0.0, double max_step = kVe) {
  EvaderView v;
  v.tick = 1;
  v.pose.heading = heading;
  v.scan = scan;
  v.max_step = max_step;
  return v;
}

Params defaults() { return {{"Q", 24}, {"L_safe", 0.39}, {"tau_deg", 10}}; }

TEST(SafetyMotion, CandidateDirections) {
  EXPECT_DOUBLE_EQ(candidate_direction(0, 24), -kPi);
  EXPECT_NEAR(candidate_direction(6, 24), -kPi / 2, 1e-15);
  EXPECT_NEAR(candidate_direction(12, 24), 0.0, 1e-15);
  EXPECT_NEAR(candidate_direction(23, 24), 165 * kDeg, 1e-14);
}

TEST(SafetyMotion, AngularDistanceToASector) {
  EXPECT_DOUBLE_EQ(sector_angular_distance(0.0, 4), 0.0);  // inside [−20°, 20°]
  EXPECT_NEAR(sector_angular_distance(45 * kDeg, 4), 25 * kDeg, 1e-14);
  EXPECT_NEAR(sector_angular_distance(-kPi, 4), 160 * kDeg, 1e-14);
  EXPECT_NEAR(sector_angular_distance(170 * kDeg, 0), 10 * kDeg, 1e-14);  // across ±180°
  EXPECT_NEAR(sector_angular_distance(-100 * kDeg, 0), 40 * kDeg, 1e-14);
  EXPECT_NEAR(sector_angular_distance(-kPi, 8), 0.0, 1e-14);  // −180° ≡ 180°, its hi end
}

TEST(SafetyMotion, WorkedExampleOneRobotAhead) {
  const SectorScan s = scan_of_discs({{0.5, 0.0}});
  EXPECT_NEAR(s.sectors[3].distance, 0.3661, 1e-4);
  EXPECT_NEAR(s.sectors[5].distance, 0.3661, 1e-4);
  EXPECT_NEAR(s.sectors[4].distance, 0.3000, 1e-12);
  for (int t : {0, 1, 2, 6, 7, 8}) EXPECT_FALSE(s.sectors[static_cast<std::size_t>(t)].hit);

  const std::vector<bool> f = feasible_directions(s, kVe, kLsafe, kQ);
  ASSERT_EQ(f.size(), 24u);
  EXPECT_TRUE(f[0]);  // ζ = −180°, the only one
  EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 1);
  EXPECT_NEAR(direction_clearance(s, kVe, -kPi), 0.3955, 1e-4);
  EXPECT_FALSE(no_feasible_direction(s, kVe, kLsafe, kQ));

  // It lies outside Ψ, so this step the evader turns right π/2 in place.
  SafetyMotionEvader ev(defaults());
  Rng rng(1, kEvaderStream);
  const EvaderDecision d = ev.decide(view_of(s, 1.0), rng);
  EXPECT_EQ(d.command.kind, Command::Kind::Motion);
  EXPECT_DOUBLE_EQ(d.command.motion.beta, -kPi / 2);
  EXPECT_DOUBLE_EQ(d.command.motion.step, 0.0);
  EXPECT_FALSE(d.command.motion.feasible);
  EXPECT_EQ(d.state, "turn");
  ASSERT_EQ(d.directions.size(), 1u);  // world angle heading + ζ
  EXPECT_NEAR(d.directions[0], wrap_pi(1.0 - kPi), 1e-12);
  EXPECT_FALSE(ev.captured(view_of(s, 1.0)));
}

TEST(SafetyMotion, WorkedExampleTwoRobotsAtTheSides) {
  const SectorScan s = scan_of_discs({{0.0, 0.8}, {0.0, -0.8}});
  EXPECT_NEAR(s.sectors[6].distance, 0.6, 1e-12);
  EXPECT_NEAR(s.sectors[2].distance, 0.6, 1e-12);
  EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 24);
  EXPECT_NEAR(direction_clearance(s, kVe, 0.0), 0.5568, 1e-4);

  SafetyMotionEvader ev(defaults());
  Rng rng(1, kEvaderStream);
  const EvaderDecision d = ev.decide(view_of(s, 0.5), rng);
  EXPECT_NEAR(d.command.motion.beta, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(d.command.motion.step, kVe);
  EXPECT_TRUE(d.command.motion.feasible);
  EXPECT_EQ(d.state, "flee");
  ASSERT_EQ(d.directions.size(), 24u);
  EXPECT_NEAR(d.directions[12], 0.5, 1e-12);  // ζ_12 = 0° in the world frame
}

TEST(SafetyMotion, FourRobotsAtTheCatchRadiusCaptureForEveryRotation) {
  for (int k = 0; k < 720; ++k) {
    const SectorScan s = scan_of_discs(ring(4, 0.5, k * 0.5 * kDeg));
    EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 0) << "rotation " << k * 0.5;
    EXPECT_TRUE(no_feasible_direction(s, kVe, kLsafe, kQ));
  }
}

TEST(SafetyMotion, FourRobotsAtTheBesiegingRadiusDoNotCapture) {
  for (int k = 0; k < 720; ++k) {
    const SectorScan s = scan_of_discs(ring(4, 2.0, k * 0.5 * kDeg));
    EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 24) << "rotation " << k * 0.5;
    EXPECT_FALSE(no_feasible_direction(s, kVe, kLsafe, kQ));
  }
}

// The largest R at which n evenly spaced robots capture for every rotation: at r_max they do,
// 0.005 beyond they do not (L_safe 0.39, Q 24, the evader's step 0.1).
TEST(SafetyMotion, LargestCapturingRingRadiusForOneToFourRobots) {
  struct Row {
    int n;
    double r_max;
  };
  for (const Row row : {Row{1, 0.49}, Row{2, 0.63}, Row{3, 0.66}, Row{4, 0.68}}) {
    bool all_at = true, all_beyond = true;
    for (int k = 0; k < 720; ++k) {
      const double phase = k * 0.5 * kDeg;
      all_at = all_at &&
               no_feasible_direction(scan_of_discs(ring(row.n, row.r_max, phase)), kVe, kLsafe, kQ);
      all_beyond =
          all_beyond && no_feasible_direction(scan_of_discs(ring(row.n, row.r_max + 0.005, phase)),
                                              kVe, kLsafe, kQ);
    }
    EXPECT_TRUE(all_at) << row.n << " robots at " << row.r_max;
    EXPECT_FALSE(all_beyond) << row.n << " robots at " << row.r_max + 0.005;
  }
  // R ≥ r + V_e + L_safe = 0.69: every direction is feasible.
  for (int k = 0; k < 720; ++k)
    EXPECT_EQ(feasible_count(scan_of_discs(ring(4, 0.7, k * 0.5 * kDeg)), kVe, kLsafe, kQ), 24);
}

TEST(SafetyMotion, CaptureUsesTheEvaderStepAsVe) {
  const SectorScan s = scan_of_discs(ring(4, 0.7, 0.0));
  EXPECT_EQ(feasible_count(s, 0.1, kLsafe, kQ), 24);
  EXPECT_EQ(feasible_count(s, 0.3, kLsafe, kQ), 0);
  SafetyMotionEvader sm(defaults());
  RandomEvader rnd(defaults());
  StaticEvader st(defaults());
  for (const EvaderStrategy* e : std::vector<const EvaderStrategy*>{&sm, &rnd, &st}) {
    EXPECT_FALSE(e->captured(view_of(s, 0.0, 0.1)));
    EXPECT_TRUE(e->captured(view_of(s, 0.0, 0.3)));
  }
}

TEST(SafetyMotion, CaptureUsesItsParameters) {
  const SectorScan s = scan_of_discs(ring(4, 0.7, 0.0));
  SafetyMotionEvader strict({{"Q", 24}, {"L_safe", 0.6}, {"tau_deg", 10}});
  EXPECT_TRUE(strict.captured(view_of(s)));
  SafetyMotionEvader loose(defaults());
  EXPECT_FALSE(loose.captured(view_of(s)));
}

TEST(SafetyMotion, OpenSpaceMovesAFullRandomStep) {
  const SectorScan s = empty_scan(3.0);
  EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 24);  // nothing sensed: all feasible
  EXPECT_FALSE(no_feasible_direction(s, kVe, kLsafe, kQ));
  SafetyMotionEvader ev(defaults());
  Rng rng(42, kEvaderStream);
  int ccw = 0, cw = 0;
  for (int tick = 0; tick < 200; ++tick) {
    Rng probe = rng;                            // the draw the strategy is about to make
    const bool left = probe.uniform01() < 0.5;  // sig = −1 → Rot(+τ)
    const EvaderDecision d = ev.decide(view_of(s, 0.3, 0.1), rng);
    EXPECT_EQ(d.state, "random");
    EXPECT_DOUBLE_EQ(d.command.motion.step, 0.1);
    EXPECT_TRUE(d.command.motion.feasible);
    EXPECT_NEAR(d.command.motion.beta, left ? 10 * kDeg : -10 * kDeg, 1e-15);
    (left ? ccw : cw)++;
    EXPECT_EQ(d.directions.size(), 24u);
  }
  EXPECT_GT(ccw, 50);
  EXPECT_GT(cw, 50);
}

TEST(SafetyMotion, SelectionMaximisesClearanceInTheFrontHalf) {
  std::vector<double> dis(24, 1.0);
  std::vector<bool> feasible(24, true);
  dis[8] = 2.0;
  dis[3] = 5.0;  // outside Ψ: never chosen
  dis[20] = 5.0;
  EXPECT_EQ(select_direction(dis, feasible, 24), 8);
  feasible[8] = false;  // infeasible: skipped even with the best clearance
  EXPECT_EQ(select_direction(dis, feasible, 24), 12);
  std::vector<bool> none(24, false);
  none[0] = none[5] = none[18] = none[23] = true;  // feasible only outside Ψ = q 6..17
  EXPECT_EQ(select_direction(dis, none, 24), -1);
}

TEST(SafetyMotion, TiesPreferTheSmallestTurnThenTheRightTurn) {
  std::vector<bool> feasible(24, true);
  EXPECT_EQ(select_direction(std::vector<double>(24, 0.7), feasible, 24), 12);  // ζ = 0
  std::vector<double> dis(24, 0.5);
  dis[6] = dis[9] = 0.9;  // −90° and −45°: the smaller |ζ| wins
  EXPECT_EQ(select_direction(dis, feasible, 24), 9);
  dis[15] = 0.9;  // +45°: same |ζ| as −45°, the right turn (smaller ζ) wins
  EXPECT_EQ(select_direction(dis, feasible, 24), 9);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(select_direction(std::vector<double>(24, inf), feasible, 24), 12);

  // The same from a scan: every sector at 1.0 gives every ζ_q dis = 0.9.
  SectorScan s = empty_scan(3.0);
  for (auto& r : s.sectors) {
    r.hit = true;
    r.distance = 1.0;
  }
  SafetyMotionEvader ev(defaults());
  Rng rng(3, kEvaderStream);
  const EvaderDecision d = ev.decide(view_of(s), rng);
  EXPECT_EQ(d.state, "flee");
  EXPECT_NEAR(d.command.motion.beta, 0.0, 1e-15);
}

TEST(SafetyMotion, UnsensedSectorsAreIgnored) {
  // A reading without a hit counts as +∞ whatever its distance field says.
  SectorScan s = empty_scan(3.0);
  s.sectors[4].distance = 0.01;
  EXPECT_EQ(feasible_count(s, kVe, kLsafe, kQ), 24);
  EXPECT_TRUE(std::isinf(direction_clearance(s, kVe, 0.0)));
}

TEST(RandomEvader, TurnsRandomlyAndIgnoresWhatItSenses) {
  const SectorScan s = scan_of_discs({{0.0, 0.8}, {0.0, -0.8}});  // safety-motion would go 0°
  RandomEvader ev(defaults());
  Rng rng(9, kEvaderStream);
  for (int tick = 0; tick < 50; ++tick) {
    Rng probe = rng;
    const bool left = probe.uniform01() < 0.5;
    const EvaderDecision d = ev.decide(view_of(s), rng);
    EXPECT_EQ(d.state, "random");
    EXPECT_NEAR(d.command.motion.beta, left ? 10 * kDeg : -10 * kDeg, 1e-15);
    EXPECT_DOUBLE_EQ(d.command.motion.step, kVe);
  }
}

TEST(RandomEvader, TurnsRightWhenTheRandomStepIsUnsafe) {
  const SectorScan s = scan_of_discs({{0.5, 0.0}});  // ±10° ahead is infeasible
  RandomEvader ev(defaults());
  Rng rng(9, kEvaderStream);
  for (int tick = 0; tick < 20; ++tick) {
    const EvaderDecision d = ev.decide(view_of(s), rng);
    EXPECT_EQ(d.state, "turn");
    EXPECT_DOUBLE_EQ(d.command.motion.beta, -kPi / 2);
    EXPECT_DOUBLE_EQ(d.command.motion.step, 0.0);
    EXPECT_FALSE(d.command.motion.feasible);
  }
}

TEST(StaticEvader, NeverMovesButIsCaptured) {
  StaticEvader ev({{"Q", 24}, {"L_safe", 0.39}});
  Rng rng(9, kEvaderStream);
  const SectorScan s = scan_of_discs(ring(4, 0.5, 0.3));
  const EvaderDecision d = ev.decide(view_of(s), rng);
  EXPECT_EQ(d.state, "static");
  EXPECT_DOUBLE_EQ(d.command.motion.beta, 0.0);
  EXPECT_DOUBLE_EQ(d.command.motion.step, 0.0);
  EXPECT_TRUE(d.directions.empty());
  EXPECT_TRUE(ev.captured(view_of(s)));
  EXPECT_FALSE(ev.captured(view_of(empty_scan(3.0))));
}

TEST(EvaderFactory, BuildsEveryCataloguedEvader) {
  for (const std::string& name : strategy_catalog().names(StrategyInfo::Kind::Evader)) {
    WorldSpec w;
    w.evader_strategy.name = name;
    const StrategyInfo* info = strategy_catalog().find(StrategyInfo::Kind::Evader, name);
    ASSERT_NE(info, nullptr);
    for (const auto& p : info->params) w.evader_strategy.params[p.name] = p.default_value;
    EXPECT_NE(make_evader_strategy(w), nullptr) << name;
  }
  WorldSpec w;
  w.evader_strategy.name = "safety-motion";
  EXPECT_NE(dynamic_cast<SafetyMotionEvader*>(make_evader_strategy(w).get()), nullptr);
  w.evader_strategy.name = "random";
  EXPECT_NE(dynamic_cast<RandomEvader*>(make_evader_strategy(w).get()), nullptr);
  w.evader_strategy.name = "static";
  EXPECT_NE(dynamic_cast<StaticEvader*>(make_evader_strategy(w).get()), nullptr);
  w.evader_strategy.name = "safety_motion";
  EXPECT_THROW(make_evader_strategy(w), std::invalid_argument);
}

TEST(EvaderCatalog, ParametersAndDefaultsOfTheSeedPaper) {
  const StrategyCatalog& c = strategy_catalog();
  for (const char* name : {"safety-motion", "random", "static"}) {
    const StrategyInfo* s = c.find(StrategyInfo::Kind::Evader, name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_FALSE(s->summary.empty());
    const ParamInfo* q = s->param("Q");
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->default_value, 24);
    EXPECT_EQ(q->type, ParamInfo::Type::Integer);
    EXPECT_EQ(q->multiple_of, 4);
    EXPECT_EQ(q->lo, 4);
    const ParamInfo* l = s->param("L_safe");
    ASSERT_NE(l, nullptr);
    EXPECT_DOUBLE_EQ(l->default_value, 0.39);
    EXPECT_EQ(l->lo, 0.0);
    EXPECT_TRUE(l->lo_open);
    for (const auto& p : s->params) EXPECT_NE(p.help.find("Table I"), std::string::npos) << p.name;
  }
  EXPECT_NE(c.find(StrategyInfo::Kind::Evader, "safety-motion")->param("tau_deg"), nullptr);
  EXPECT_NE(c.find(StrategyInfo::Kind::Evader, "random")->param("tau_deg"), nullptr);
  EXPECT_EQ(c.find(StrategyInfo::Kind::Evader, "static")->param("tau_deg"), nullptr);
  EXPECT_DOUBLE_EQ(c.find(StrategyInfo::Kind::Evader, "random")->param("tau_deg")->default_value,
                   10.0);
}

}  // namespace
}  // namespace hunt
