// ddr end to end: the shipped worlds through hunt::load_world_for_run and
// hunt::run_episode (the code path of `hunt run`), compared with the reference run of
// docs/decisions.md; ddr-adversary and ddr-random from random M < 0 starts; the M ≥ 0, hold,
// timeout and lost-sight outcomes; the summary block and trace columns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "engine/run_episode.h"
#include "test_helpers.h"
#include "hunt/rng.h"
#include "strategies/catalog.h"
#include "strategies/ddr/analysis.h"

using namespace hunt;

namespace {

// Extra columns of ddr-bounded (robot rows) and of the ddr evaders (evader rows).
enum Col { kL, kDelta, kPhi, kM, kU1, kU2, kU3, kU4, kPhiDot };

struct Row {
  int step = 0;
  std::string state, evader_state;
  std::vector<double> x, ev;  // team extras, evader extras
};

class Collect final : public Recorder {
 public:
  void record(const WorldSpec&, const SimState& s, const TickRecord& t) override {
    if (!t.team) return;  // step 0: no decision
    Row r;
    r.step = s.tick;
    if (t.robot[0]) {
      r.state = t.robot[0]->state;
      r.x = t.robot[0]->extra;
    }
    if (t.evader) {
      r.evader_state = t.evader->state;
      r.ev = t.evader->extra;
    }
    rows.push_back(std::move(r));
  }
  std::vector<Row> rows;
};

struct Episode {
  WorldSpec spec;
  EpisodeResult result;
  std::vector<Row> rows;
  double get(const std::string& key) const {
    const SummaryValue* v = result.block ? result.block->find(key) : nullptr;
    if (!v) ADD_FAILURE() << "no key " << key;
    return v && !v->null ? v->value : std::nan("");
  }
};

Episode run(const std::string& world, const std::vector<std::string>& sets = {}) {
  Episode r;
  r.spec = load_world_for_run(hunt_test::world(world), sets, "", std::nullopt);
  Collect c;
  r.result = run_episode(r.spec, &c);
  r.rows = std::move(c.rows);
  EXPECT_TRUE(r.result.block.has_value());
  return r;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void expect_rhombus_and_negative_M(const Episode& r) {
  const double Vp = r.spec.robots[0].v_max, b = r.spec.robots[0].b;
  for (const auto& row : r.rows) {
    ASSERT_EQ(row.x.size(), 9u);
    ASSERT_LT(row.x[kM], 0.0) << "M >= 0 at step " << row.step;
    ASSERT_TRUE(ddr::in_control_set(row.x[kU3], row.x[kU4], Vp, b, 1e-12)) << "step " << row.step;
  }
}

// The first alignment (step i from the start): how long and how L behaved.
struct FirstAlign {
  int ticks = 0;
  double L_min = 1e9, L_max = -1e9;
};
FirstAlign first_alignment(const Episode& r) {
  FirstAlign a;
  for (const auto& row : r.rows) {
    if (row.state != "align") break;
    ++a.ticks;
    a.L_min = std::min(a.L_min, row.x[kL]);
    a.L_max = std::max(a.L_max, row.x[kL]);
  }
  return a;
}

// Theorem 1's step (ii) after the first alignment: no tick aligns again (the paper's u4 = 0
// once aligned). With positions in float, δ used to drift past the alignment tolerance every
// 2–3 sub-motions and a one-tick re-alignment fired.
void expect_aligned_once(const Episode& r) {
  EXPECT_EQ(r.get("align_time_total"), r.get("align_time"));
  const FirstAlign a = first_alignment(r);
  int after = 0;
  for (size_t k = static_cast<size_t>(a.ticks); k < r.rows.size(); ++k) {
    const Row& row = r.rows[k];
    ASSERT_NE(row.state, "align") << "re-alignment at step " << row.step;
    ASSERT_EQ(row.x[kU4], 0.0) << "u4 != 0 at step " << row.step << " (" << row.state << ")";
    ++after;
  }
  EXPECT_GT(after, 1000);
}

}  // namespace

// --- the paper's simulations against the reference run (docs/decisions.md) ---------------

TEST(DdrSimulation1, ReachesTheBandAndMatchesTheReferenceRun) {
  const Episode r = run("ddr_decrease.yaml");
  EXPECT_EQ(r.result.outcome, Outcome::GoalReached);
  const double L = r.get("L_final");
  EXPECT_LE(std::abs(L - 1.25), 0.2);             // within ε
  EXPECT_LE(std::abs(L - 1.25), 1e-3);            // and within the stop tolerance (C6)
  EXPECT_NEAR(L, 1.2508, 1e-4);                   // reference: ends L = 1.2508
  EXPECT_EQ(r.get("submotions"), 30);             // reference: 30 sub-motions
  EXPECT_NEAR(r.get("align_time"), 2.579, 1e-3);  // reference: 2.579 s
  EXPECT_NEAR(r.get("band_time"), 3.68, 5e-3);    // reference: t ≈ 3.68 s at L = 1.45
  EXPECT_NEAR(r.get("L_band_entry"), 1.45, 1e-3);
  EXPECT_NEAR(r.get("goal_time"), 4.08, 5e-3);  // reference: t = 4.08 s
  EXPECT_LT(r.get("max_M"), 0.0);
  EXPECT_NEAR(r.get("M_initial"), -0.078151, 5e-7);
  EXPECT_EQ(r.get("overshoot"), 0.0);  // C6: radial evader, L never crosses L_G
  EXPECT_EQ(r.get("left_band"), 0);
  EXPECT_EQ(r.get("hypotheses"), 0);            // C5: not with Remark 1's clamp...
  EXPECT_EQ(r.get("hypotheses_unclamped"), 1);  // ...only with L_o* unclamped
  EXPECT_NEAR(r.get("T_star"), 0.1, 1e-15);
  expect_rhombus_and_negative_M(r);
  expect_aligned_once(r);

  // Alignment at constant L, with the trends of Figs 12–15 and the reference's ranges.
  const FirstAlign a = first_alignment(r);
  ASSERT_GT(a.ticks, 1000);
  EXPECT_LT(a.L_max - a.L_min, 2e-4);
  const Row& first = r.rows.front();
  const Row& last = r.rows[a.ticks - 1];
  EXPECT_NEAR(first.x[kU2], 163.835, 5e-3);  // u2*: 163.84° → 123.90°
  EXPECT_NEAR(last.x[kU2], 123.90, 0.05);
  EXPECT_NEAR(first.x[kU3], -0.626899, 1e-6);  // u3*: −0.627 → −0.447
  EXPECT_NEAR(last.x[kU3], -0.447, 1e-3);
  EXPECT_NEAR(first.x[kU4], -0.373101, 1e-6);      // u4 starts at −max|θ_p'|
  EXPECT_LT(last.x[kU4], first.x[kU4]);            // |u4| grows as |u3| falls (Fig. 14)
  EXPECT_NEAR(first.x[kPhiDot], -0.271082, 1e-6);  // φ': −0.271 → −0.112 (Fig. 15)
  EXPECT_NEAR(last.x[kPhiDot], -0.112, 1e-3);

  // Step (ii): the DDR moves backwards at full speed (u3 = −V_p, C3), straight (u4 = 0),
  // and the evader flees radially (u2 = φ + π) at full speed throughout (Fig. 11).
  int moving = 0;
  for (const auto& row : r.rows) {
    EXPECT_DOUBLE_EQ(row.ev[0], 0.5);
    if (row.state == "approach") {
      ++moving;
      ASSERT_EQ(row.x[kU3], -1.0);
      ASSERT_EQ(row.x[kU4], 0.0);
      ASSERT_EQ(row.evader_state, "flee");
      ASSERT_NEAR(std::remainder(row.ev[1] - (row.x[kPhi] + 180.0), 360.0), 0.0, 1e-9);
    }
  }
  EXPECT_GT(moving, 14000);                           // 1.5 s of sub-motions at dt = 1e-4
  EXPECT_EQ(r.get("u2_align_end_deg"), last.x[kU2]);  // Fig. 12's end value, as a fact
  // The first alignment's facts are its first and last trace rows, and the range of L in them.
  EXPECT_EQ(r.get("u2_align_start_deg"), first.x[kU2]);
  EXPECT_EQ(r.get("u3_align_start"), first.x[kU3]);
  EXPECT_EQ(r.get("u3_align_end"), last.x[kU3]);
  EXPECT_EQ(r.get("u4_align_start"), first.x[kU4]);
  EXPECT_EQ(r.get("u4_align_end"), last.x[kU4]);
  EXPECT_EQ(r.get("phi_dot_align_start"), first.x[kPhiDot]);
  EXPECT_EQ(r.get("phi_dot_align_end"), last.x[kPhiDot]);
  EXPECT_EQ(r.get("L_align_min"), a.L_min);
  EXPECT_EQ(r.get("L_align_max"), a.L_max);
  EXPECT_EQ(r.get("L_align_spread"), a.L_max - a.L_min);
  EXPECT_EQ(r.get("realign_ticks"), 0.0);  // no step (i) after the first alignment
  // u4 ends at its bound −(V_p − |u3*|)/b (C4 saturates to the last tick).
  EXPECT_NEAR(last.x[kU4], -(r.spec.robots[0].v_max - std::abs(last.x[kU3])) / r.spec.robots[0].b,
              1e-12);
}

// Fig. 12's "u2 close to π/2": a slower turn law (a fraction of eq. 14's bound) ends the
// alignment at a smaller u2 (0.78 gives 92.1°, 0.75 gives 75.0°) but takes longer (6.2 s at
// 0.75 against 2.58 s at 1); at 0.7 and below the DDR cannot hold L and
// the evader escapes before any alignment.
TEST(DdrSimulation1, TurnRateFractionBoundsTheAlignmentTurn) {
  const Episode r = run("ddr_decrease.yaml", {"team.params.turn_rate=0.75"});
  EXPECT_EQ(r.result.outcome, Outcome::GoalReached);
  const double Vp = r.spec.robots[0].v_max, b = r.spec.robots[0].b;
  const FirstAlign a = first_alignment(r);
  ASSERT_GT(a.ticks, 1000);
  for (int k = 0; k < a.ticks; ++k) {
    const Row& row = r.rows[static_cast<size_t>(k)];
    ASSERT_LE(std::abs(row.x[kU4]), 0.75 * (Vp - std::abs(row.x[kU3])) / b + 1e-12)
        << "step " << row.step;
  }
  EXPECT_NEAR(r.get("align_time"), 6.2105, 1e-3);
  EXPECT_NEAR(r.get("u2_align_end_deg"), 75.017, 0.01);
  const Episode slow = run("ddr_decrease.yaml", {"team.params.turn_rate=0.6"});
  EXPECT_EQ(slow.result.outcome, Outcome::Escaped);
  EXPECT_TRUE(std::isnan(slow.get("u2_align_end_deg")));  // never aligned: no end value
}

TEST(DdrSimulation2, ReachesTheBandAndMatchesTheReferenceRun) {
  const Episode r = run("ddr_increase.yaml");
  EXPECT_EQ(r.result.outcome, Outcome::GoalReached);
  const double L = r.get("L_final");
  EXPECT_LE(std::abs(L - 3.0), 1e-3);
  EXPECT_NEAR(L, 2.9992, 1e-4);        // reference: ends L = 2.9992
  EXPECT_EQ(r.get("submotions"), 35);  // reference: 35 sub-motions
  EXPECT_NEAR(r.get("align_time"), 2.579, 1e-3);
  EXPECT_NEAR(r.get("band_time"), 4.18, 5e-3);  // reference: t ≈ 4.18 s at L = 2.80
  EXPECT_NEAR(r.get("L_band_entry"), 2.80, 1e-3);
  EXPECT_NEAR(r.get("goal_time"), 4.58, 5e-3);  // reference: t = 4.58 s
  EXPECT_EQ(r.get("overshoot"), 0.0);
  EXPECT_EQ(r.get("hypotheses"), 1);
  expect_rhombus_and_negative_M(r);
  expect_aligned_once(r);
  const FirstAlign a = first_alignment(r);
  EXPECT_LT(a.L_max - a.L_min, 2e-4);
  // C8: the DDR moves away (u3 = +V_p at δ = 0) while the evader approaches (u2 = φ).
  int moving = 0;
  for (const auto& row : r.rows)
    if (row.state == "retreat") {
      ++moving;
      ASSERT_EQ(row.x[kU3], 1.0);
      ASSERT_EQ(row.evader_state, "approach");
      ASSERT_NEAR(std::remainder(row.ev[1] - row.x[kPhi], 360.0), 0.0, 1e-9);
    }
  EXPECT_GT(moving, 19000);
}

TEST(DdrSimulation1, ConvergesAsDtShrinks) {
  // dt, dt/2, dt/4: the alignment time converges (first order, from above) to the
  // reference's 2.579 s; the sub-motion count and the final L do not depend on dt.
  double a[3];
  int i = 0;
  for (const char* dt : {"0.001", "0.0005", "0.00025"}) {
    const Episode r = run("ddr_decrease.yaml", {std::string("dt=") + dt});
    EXPECT_EQ(r.result.outcome, Outcome::GoalReached) << dt;
    EXPECT_EQ(r.get("submotions"), 30) << dt;
    EXPECT_NEAR(r.get("L_final"), 1.2508, 2e-4) << dt;
    a[i++] = r.get("align_time");
  }
  EXPECT_GT(a[0], a[1]);
  EXPECT_GT(a[1], a[2]);
  EXPECT_LT(a[1] - a[2], a[0] - a[1]);
  EXPECT_NEAR(a[2], 2.579, 5e-4);
}

TEST(DdrSimulation1, StopAtTheBandEdgeWithStopToleranceEpsilon) {
  // C6: with stop = ε the loop ends as soon as L enters the band, near 1.45.
  const Episode r = run("ddr_decrease.yaml", {"team.params.stop_tolerance=0.2"});
  EXPECT_EQ(r.result.outcome, Outcome::GoalReached);
  EXPECT_NEAR(r.get("L_final"), 1.45, 1e-3);
  EXPECT_EQ(r.get("submotions"), 11);
}

// --- the guarantee against other evaders -------------------------------------------------

namespace {

// A random start with M < 0 inside Theorem 1's range (Remark 1's L_B*): ρ and b from the
// sweep's sets, L_I and L_G above L_B* + ε, δ_I anywhere with M(L_I, δ_I) < 0.
std::vector<std::string> random_start(Rng& rng, const std::string& evader, double dt) {
  const double rhos[] = {0.3, 0.5, 0.7}, bs[] = {0.5, 1.0, 2.0};
  const double rho = rhos[rng.next_u64() % 3], b = bs[rng.next_u64() % 3];
  const ddr::Bounds k{1.0, rho, b};
  const double eps = 0.2, lo = ddr::L_B_star(k, eps) + eps;
  const double LI = rng.uniform(lo + 0.01, lo + 2.0), LG = rng.uniform(lo + 0.01, lo + 2.0);
  double delta;
  do delta = rng.uniform(-kPi, kPi);
  while (!(ddr::M(LI, delta, k) < 0.0));
  const double phi = rng.uniform(-kPi, kPi);
  const Vec2 xe(rng.uniform(-5, 5), rng.uniform(-5, 5));
  const Vec2 xp = xe + LI * unit(phi);
  return {
      "evader.strategy=" + evader,
      "evader.params={}",
      "dt=" + num(dt),
      "max_steps=" + std::to_string(static_cast<int>(60.0 / dt)),
      "evader.v_max=" + num(rho),
      "robots[0].b=" + num(b),
      "robots[0].pose=[" + num(xp.x()) + "," + num(xp.y()) + "," + num(rad2deg(phi + delta)) + "]",
      "evader.pose=[" + num(xe.x()) + "," + num(xe.y()) + ",0]",
      "team.params.L_goal=" + num(LG)};
}

void expect_guarantee(const std::string& evader, uint64_t seed) {
  Rng rng(seed, 1);
  for (int i = 0; i < 12; ++i) {
    const std::vector<std::string> sets = random_start(rng, evader, 1e-3);
    std::string where;
    for (const auto& s : sets) where += " --set " + s;
    const Episode r = run("ddr_decrease.yaml", sets);
    EXPECT_LT(r.get("M_initial"), 0.0) << where;
    EXPECT_EQ(r.result.outcome, Outcome::GoalReached) << where;
    EXPECT_LT(r.get("max_M"), 0.0) << where;  // M < 0 at every tick
    EXPECT_LT(r.get("overshoot"), 0.2) << where;
    EXPECT_EQ(r.get("left_band"), 0) << where;
    for (const auto& row : r.rows) ASSERT_LT(row.x[kM], 0.0) << where << " step " << row.step;
  }
}

}  // namespace

TEST(DdrGuarantee, AdversaryFromADozenRandomStartsWithNegativeM) {
  expect_guarantee("ddr-adversary", 11);
}

TEST(DdrGuarantee, RandomEvaderFromADozenRandomStartsWithNegativeM) {
  expect_guarantee("ddr-random", 12);
}

TEST(DdrGuarantee, AdversaryMaximisesThePredictedM) {
  // Its choice is the best of its 360 headings: no other heading predicts a larger M.
  const Episode r = run("ddr_decrease.yaml",
                        {"evader.strategy=ddr-adversary", "evader.params={}", "max_steps=200"});
  ASSERT_EQ(r.rows.size(), 200u);
  // At the first tick the DDR has not moved yet: the prediction is M after the evader's move.
  const ddr::Bounds k{1.0, 0.5, 1.0};
  const double step = 0.5 * r.spec.dt;
  const Vec2 xp(3, 0), xe(1, 0);
  double best = -1e300;
  for (int q = 0; q < 360; ++q) {
    const Vec2 e = xe + step * unit(kTwoPi * q / 360);
    best = std::max(best, ddr::M((xp - e).norm(), deg2rad(40) - ddr::rod_angle(e, xp), k));
  }
  const Vec2 chosen = xe + step * unit(deg2rad(r.rows[0].ev[1]));
  const double m = ddr::M((xp - chosen).norm(), deg2rad(40) - ddr::rod_angle(chosen, xp), k);
  EXPECT_NEAR(m, best, 1e-12);
  EXPECT_NEAR(r.rows[0].ev[2], best, 1e-12);
  EXPECT_GT(m, ddr::M(2.0, deg2rad(40), k));  // it does push M up
  EXPECT_EQ(r.rows[0].ev[0], 0.5);            // at full speed
}

// --- the other outcomes ------------------------------------------------------------------

TEST(DdrOutcomes, StartWithPositiveMIsReportedAndTheOptimalEvaderEscapes) {
  // δ_I = 80° at L = 2: M > 0, so constant-distance tracking is already impossible.
  const Episode r = run("ddr_decrease.yaml", {"robots[0].pose=[3,0,80]"});
  EXPECT_GT(r.get("M_initial"), 0.0);
  EXPECT_EQ(r.get("hypotheses"), 0);
  EXPECT_EQ(r.result.outcome, Outcome::Escaped);
  EXPECT_EQ(r.get("tracking_lost"), 1);
  EXPECT_EQ(r.result.steps, 1);  // ended by the first observed evader motion, not assumed
  // M ≥ 0 is reported, not treated as an escape: an evader that does not exploit it (here a
  // slow random walk, seed 3) is still tracked.
  const Episode s =
      run("ddr_decrease.yaml", {"robots[0].pose=[3,0,80]", "evader.strategy=ddr-random",
                                "evader.params={full_speed: false, mean_hold: 1000}", "seed=3"});
  EXPECT_GT(s.get("M_initial"), 0.0);
  EXPECT_NE(s.result.outcome, Outcome::Escaped);
}

TEST(DdrOutcomes, HoldUntilMaxStepsIsGoalReachedInsideTheBand) {
  const Episode r = run("ddr_decrease.yaml", {"team.params.hold=true", "max_steps=50000"});
  EXPECT_EQ(r.result.outcome, Outcome::GoalReached);
  EXPECT_EQ(r.result.steps, 50000);
  EXPECT_NEAR(r.get("L_final"), 1.25, 1e-3);
  EXPECT_EQ(r.rows.back().state, "hold");
  // Holding is step (i): L stays put while the evader keeps fleeing.
  double lo = 1e9, hi = -1e9;
  for (const auto& row : r.rows)
    if (row.state == "hold") {
      lo = std::min(lo, row.x[kL]);
      hi = std::max(hi, row.x[kL]);
    }
  EXPECT_LT(hi - lo, 1e-4);
}

TEST(DdrOutcomes, MaxStepsOutsideTheBandIsATimeout) {
  const Episode r = run("ddr_decrease.yaml", {"max_steps=30000"});  // 3 s: still outside
  EXPECT_EQ(r.result.outcome, Outcome::Timeout);
  EXPECT_TRUE(std::isnan(r.get("band_time")));
}

TEST(DdrOutcomes, LosingSightIsAnEscape) {
  // An obstacle between the DDR and the evader hides it (a goal band beyond the sensing
  // range is refused at load, so sight is lost this way).
  const Episode r =
      run("ddr_increase.yaml", {"obstacles=[{circle: {center: [2, 0], radius: 0.3}}]"});
  EXPECT_EQ(r.result.outcome, Outcome::Escaped);
  EXPECT_EQ(r.get("lost_sight"), 1);
}

// --- catalog, summary.json, trace.csv ------------------------------------------------------

TEST(DdrCatalog, StrategiesAreRegisteredWithTheirKinematics) {
  const auto& c = strategy_catalog();
  const StrategyInfo* team = c.find(StrategyInfo::Kind::Team, "ddr-bounded");
  ASSERT_NE(team, nullptr);
  EXPECT_FALSE(team->capture_applies);
  EXPECT_EQ(team->kinematics, std::vector<Kinematics>{Kinematics::Differential});
  EXPECT_EQ(team->max_robots, 1);
  for (const char* name : {"ddr-optimal", "ddr-adversary", "ddr-random"}) {
    const StrategyInfo* e = c.find(StrategyInfo::Kind::Evader, name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->kinematics, std::vector<Kinematics>{Kinematics::Omni}) << name;
  }
  EXPECT_DOUBLE_EQ(team->param("epsilon")->default_value, 0.2);
  EXPECT_DOUBLE_EQ(team->param("stop_tolerance")->default_value, 1e-3);
  // A step evader cannot play ddr-optimal, and ddr-bounded drives one differential robot.
  EXPECT_ANY_THROW(load_world_for_run(hunt_test::world("ddr_decrease.yaml"),
                                      {"evader.kinematics=step"}, "", std::nullopt));
  EXPECT_ANY_THROW(load_world_for_run(hunt_test::world("ddr_decrease.yaml"),
                                      {"robots[0].kinematics=step"}, "", std::nullopt));
}

TEST(DdrOutputs, HuntRunWritesTheDdrBlockAndTheTraceColumns) {
  hunt_test::TempDir tmp;
  const auto p = hunt_test::run_hunt("run " + hunt_test::world("ddr_decrease.yaml") +
                                     " --quiet --out " + tmp.path().string());
  ASSERT_EQ(p.status, 0) << p.out;
  const auto j = nlohmann::json::parse(hunt_test::slurp(tmp / "summary.json"));
  EXPECT_EQ(j["outcome"], "goal_reached");
  EXPECT_EQ(j["captured"], false);
  for (const char* key : {"L_final", "L_goal", "epsilon", "max_M", "M_initial", "L_o_star",
                          "L_o_eff", "submotions", "align_time"})
    EXPECT_TRUE(j["ddr"].contains(key)) << key;
  EXPECT_EQ(j["ddr"]["submotions"], 30);
  EXPECT_NEAR(j["ddr"]["L_o_star"].get<double>(), 0.577350, 5e-7);
  EXPECT_EQ(j["ddr"]["L_o_eff"].get<double>(), 1.0);
  const std::string trace = hunt_test::slurp(tmp / "trace.csv");
  const std::string header = trace.substr(0, trace.find('\n'));
  EXPECT_EQ(header,
            "step,time,agent,role,x,y,heading,state,leader,ideal_x,ideal_y,failed,"
            "L,delta,phi,M,u1,u2,u3,u4,phi_dot,oa_u1,oa_u2");
}
