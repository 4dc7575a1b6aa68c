// `hunt stats`: Kaplan–Meier medians with censoring, RMST, the exact sign and McNemar tests,
// distinct-episode counting and its warning, paired.csv, the Markdown tables, and the
// command end to end. Every expected number below is worked out by hand in its comment.
#include <gtest/gtest.h>

#include <sstream>

#include "experiments/batch.h"
#include "apps/commands.h"
#include "experiments/paired_comparison.h"
#include "experiments/paired_tests.h"
#include "experiments/point_aggregate.h"
#include "hunt/results_table.h"
#include "experiments/survival_stats.h"
#include "test_helpers.h"

using namespace hunt_test;
namespace fs = std::filesystem;
using hunt::TimedRun;

namespace {

TimedRun ok(double steps) { return {steps, true}; }
TimedRun cens(double steps) { return {steps, false}; }

// A results.csv the way `hunt batch` lays it out, plus the columns other features add: a
// per-episode draw (random:…) among the keys, a fingerprint and a recorded fact at the end.
const char* kHeader =
    "point,team.strategy,evader.pose[0],random:heading,seed,outcome,steps,capture_step,collisions,"
    "min_clearance,wall_seconds,fingerprint,bcsla.first_seen_at\n";

struct Ep {
  int point;
  std::string strategy;
  int d, seed;
  std::string outcome;
  int steps;
  std::string fingerprint;
};

std::string row(const Ep& e) {
  const std::string capture = e.outcome == "captured" ? std::to_string(e.steps) : "";
  return std::to_string(e.point) + "," + e.strategy + "," + std::to_string(e.d) + ",12.5," +
         std::to_string(e.seed) + "," + e.outcome + "," + std::to_string(e.steps) + "," + capture +
         ",0,0.5,0.25," + e.fingerprint + ",7\n";
}

// Grid points 0 (bcsla, d 3) and 2 (dsla, d 3): the case worked through in the tests below.
std::string small_results() {
  std::string s = kHeader;
  for (const Ep& e : std::vector<Ep>{{0, "bcsla", 3, 1, "captured", 100, "a"},
                                     {0, "bcsla", 3, 2, "captured", 200, "b"},
                                     {0, "bcsla", 3, 3, "captured", 120, "c"},
                                     {0, "bcsla", 3, 4, "timeout", 1000, "d"},
                                     {0, "bcsla", 3, 5, "captured", 90, "e"},
                                     {2, "dsla", 3, 1, "captured", 150, "f"},
                                     {2, "dsla", 3, 2, "captured", 200, "f"},
                                     {2, "dsla", 3, 3, "timeout", 1000, "f"},
                                     {2, "dsla", 3, 4, "timeout", 1000, "f"}})
    s += row(e);
  return s + "3,dsla,5,12.5,1,capt";  // a torn last row: skipped
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

// The field of an aggregate.csv row under a header name.
std::string field(const std::string& csv, size_t row_index, const std::string& name) {
  const auto lines = lines_of(csv);
  const auto head = hunt::csv_split(lines.at(0));
  const auto f = hunt::csv_split(lines.at(1 + row_index));
  for (size_t i = 0; i < head.size(); ++i)
    if (head[i] == name) return f.at(i);
  ADD_FAILURE() << "no column " << name;
  return "?";
}

struct Split {
  int status = -1;
  std::string out, err;
};

Split run_split(const std::string& args) {
  TempDir tmp;
  const fs::path err = tmp / "stderr";
  const Proc q = run_command(std::string(HUNT_EXE) + " " + args + " 2>" + err.string());
  return {q.status, q.out, slurp(err)};
}

}  // namespace

// 10, 20c, 30, 40c, 50: S drops at 10 to 4/5, at 30 (3 at risk) to 0.8·2/3 = 0.533, at 50
// (1 at risk) to 0, so the median is 50. Band at 10: Greenwood 1/(5·4) = 0.05, se of
// log(−log S) = √0.05/|ln 0.8| = 1.0021, lower = 0.8^exp(1.96·1.0021) = 0.204 ≤ 0.5 → low 10.
// Upper band: 0.969 at 10, 0.863 at 30, none at 50 (S = 0: no variance) → high not reached.
TEST(SurvivalStats, KmMedianWithCensoring) {
  const hunt::KmMedian m = hunt::km_median({ok(10), cens(20), ok(30), cens(40), ok(50)});
  ASSERT_TRUE(m.median.has_value());
  EXPECT_EQ(*m.median, 50);
  ASSERT_TRUE(m.lo.has_value());
  EXPECT_EQ(*m.lo, 10);
  EXPECT_FALSE(m.hi.has_value());
  // Order does not matter.
  const hunt::KmMedian r = hunt::km_median({ok(50), cens(40), ok(30), cens(20), ok(10)});
  EXPECT_EQ(r.median, m.median);
  EXPECT_EQ(r.lo, m.lo);
}

// Successes at 10, 20, …, 100 and two timeouts at 1000: S(t) = (12 − k)/12 after the k-th,
// so S(60) = 6/12 = 0.5 exactly → median 60. Lower band at 10: 0.539; at 20 (Greenwood
// 1/132 + 1/110 = 0.01667, se = 0.1291/0.1823 = 0.708): 0.833^exp(1.388) = 0.482 → low 20.
// Upper band at 90 (S = 1/4): 0.505; at 100 (S = 1/6): 0.413 → high 100.
TEST(SurvivalStats, KmMedianAndBothBoundsReached) {
  std::vector<TimedRun> runs;
  for (int i = 1; i <= 10; ++i) runs.push_back(ok(10.0 * i));
  runs.push_back(cens(1000));
  runs.push_back(cens(1000));
  const hunt::KmMedian m = hunt::km_median(runs);
  EXPECT_EQ(m.median, std::optional<double>(60));
  EXPECT_EQ(m.lo, std::optional<double>(20));
  EXPECT_EQ(m.hi, std::optional<double>(100));
}

// 10, 20c, 30c, 40c: S(10) = 3/4 and never drops again: no median, no upper bound; the lower
// band at 10 (Greenwood 1/12, se = 0.2887/0.2877 = 1.0035): 0.75^7.148 = 0.128 → low 10.
TEST(SurvivalStats, KmMedianNotReached) {
  const hunt::KmMedian m = hunt::km_median({ok(10), cens(20), cens(30), cens(40)});
  EXPECT_FALSE(m.median.has_value());
  EXPECT_EQ(m.lo, std::optional<double>(10));
  EXPECT_FALSE(m.hi.has_value());
}

// 24 successes at 1, 2, …, 24: S(12) = 12/24 is exactly 1/2, but the product
// (23/24)(22/23)…(12/13) rounds to 0.5000000000000001 in doubles; the median is still 12.
TEST(SurvivalStats, KmMedianAtExactlyOneHalfDespiteRounding) {
  std::vector<TimedRun> runs;
  for (int i = 1; i <= 24; ++i) runs.push_back(ok(i));
  EXPECT_EQ(hunt::km_median(runs).median, std::optional<double>(12));
}

// A run censored at an event time is still at risk there: 10, 10, 10c, 20, 30c gives
// S(10) = 1 − 2/5 = 0.6 and S(20) = 0.6·(1 − 1/2) = 0.3 → median 20 (removing the
// censored run first would give S(10) = 2/4 = 0.5 → 10).
TEST(SurvivalStats, CensoredAtAnEventTimeIsStillAtRisk) {
  const hunt::KmMedian m = hunt::km_median({ok(10), ok(10), cens(10), ok(20), cens(30)});
  EXPECT_EQ(m.median, std::optional<double>(20));
}

TEST(SurvivalStats, NoSuccessGivesNoMedian) {
  const hunt::KmMedian m = hunt::km_median({cens(300), cens(300), cens(120)});
  EXPECT_FALSE(m.median.has_value());
  EXPECT_FALSE(m.lo.has_value());
  EXPECT_FALSE(m.hi.has_value());
  EXPECT_FALSE(hunt::km_median({}).median.has_value());
}

// (10 + 20 + 30 + 40 + 50)/5 = 30: the censored 20 and 40 count at their steps.
TEST(SurvivalStats, RestrictedMeanCountsCensoredRunsAtTheirSteps) {
  EXPECT_DOUBLE_EQ(hunt::restricted_mean_steps({ok(10), cens(20), ok(30), cens(40), ok(50)}), 30);
  EXPECT_DOUBLE_EQ(hunt::restricted_mean_steps({cens(300), cens(300)}), 300);
  EXPECT_DOUBLE_EQ(hunt::restricted_mean_steps({}), 0);
}

// 9 of 10: 2·(C(10,0) + C(10,1))/2^10 = 22/1024 = 0.021484375, either way round.
TEST(PairedTests, SignTestIsExactAndTwoSided) {
  EXPECT_EQ(hunt::sign_test_p(9, 1), 0.021484375);
  EXPECT_EQ(hunt::sign_test_p(1, 9), 0.021484375);
  EXPECT_EQ(hunt::sign_test_p(10, 0), 2.0 / 1024);
  EXPECT_EQ(hunt::sign_test_p(5, 5), 1.0);  // 2·638/1024 > 1: capped
  EXPECT_EQ(hunt::sign_test_p(1, 0), 1.0);  // 2·1/2
  EXPECT_EQ(hunt::sign_test_p(0, 0), 1.0);  // nothing to test
}

// 6 pairs where only A succeeded, 1 where only B: 2·(1 + 7)/2^7 = 0.125; 0 and 5: 2/32.
TEST(PairedTests, McNemarIsTheBinomialTestOfTheDiscordantPairs) {
  EXPECT_EQ(hunt::mcnemar_p(6, 1), 0.125);
  EXPECT_EQ(hunt::mcnemar_p(1, 6), 0.125);
  EXPECT_EQ(hunt::mcnemar_p(0, 5), 0.0625);
  EXPECT_EQ(hunt::mcnemar_p(0, 0), 1.0);
}

// Beyond the exact-coefficient range the sum runs in logs; the references are the exact
// rational sums 2·Σ_{i≤k} C(n,i)/2^n (Python fractions).
TEST(PairedTests, LargeCountsStayAccurate) {
  EXPECT_NEAR(hunt::binomial_two_sided_p(20, 60), 0.01348929373119186, 1e-15);
  EXPECT_NEAR(hunt::binomial_two_sided_p(540, 1200) / 0.0005864176734893937, 1.0, 1e-9);
  EXPECT_EQ(hunt::binomial_two_sided_p(600, 1201), 1.0);
}

// The keys are the columns between point and seed minus random:…; the fixed columns are
// found by name wherever they are; the torn last row is skipped; rows come out sorted.
TEST(ResultsTable, ColumnsByNameNotPosition) {
  std::string text =
      "point,random:x,team.strategy,seed,fingerprint,steps,bcsla.first_seen_at,outcome,"
      "wall_seconds,capture_step\n"
      "1,0.5,dsla,2,f2,300,,timeout,1.5,\n"
      "0,0.25,bcsla,9,f1,120,4,captured,,120\n"
      "0,0.75,bcsla,3,f0,80,2,goal_reached,0.5,\n"
      "1,0.5,dsla,3,f3";
  const hunt::ResultsTable t = hunt::read_results_table(text, "r.csv");
  EXPECT_EQ(t.key_names, (std::vector<std::string>{"team.strategy"}));
  EXPECT_TRUE(t.has_fingerprint);
  ASSERT_EQ(t.episodes.size(), 3u);
  EXPECT_EQ(t.episodes[0].seed, 3u);
  EXPECT_EQ(t.episodes[0].outcome, "goal_reached");
  EXPECT_EQ(t.episodes[0].steps, 80);
  EXPECT_EQ(t.episodes[0].fingerprint, "f0");
  EXPECT_EQ(t.episodes[0].wall_seconds, std::optional<double>(0.5));
  EXPECT_EQ(t.episodes[1].seed, 9u);
  EXPECT_FALSE(t.episodes[1].wall_seconds.has_value());
  EXPECT_EQ(t.episodes[2].keys, (std::vector<std::string>{"dsla"}));
  EXPECT_FALSE(
      hunt::read_results_table("point,k,seed,outcome,steps,wall_seconds\n", "r").has_fingerprint);
  EXPECT_THROW(hunt::read_results_table("point,k,seed,outcome,wall_seconds\n", "r"),
               hunt::UsageError);
  EXPECT_THROW(
      hunt::read_results_table("point,k,seed,outcome,steps,wall_seconds\n0,a,1,captured,x,\n", "r"),
      hunt::UsageError);
}

// Grid point 0 (bcsla): 90, 100, 120, 200, 1000c → S 0.8, 0.6, 0.4 → KM median 120; lower band
// at 90 is 0.204 (as 10 in KmMedianWithCensoring) → 90; upper band 0.753 at 120, 0.582 at 200,
// then only censoring → empty. RMST (90 + 100 + 120 + 200 + 1000)/5 = 302; five fingerprints.
// Grid point 2 (dsla): 150, 200, 1000c, 1000c → S 0.75, 0.5 → median 200, low 150 (0.128 as in
// KmMedianNotReached), upper band 0.845 at 200 → empty; RMST 2350/4 = 587.5; one fingerprint.
TEST(StatsAggregate, CensoringAwareColumns) {
  const std::string agg = hunt::aggregate_csv(small_results());
  const auto lines = lines_of(agg);
  ASSERT_EQ(lines.size(), 3u) << agg;
  EXPECT_EQ(
      lines[0],
      "point,team.strategy,evader.pose[0],runs,captured,goal_reached,timeout,escaped,capture_rate,"
      "capture_ci95_low,capture_ci95_high,success_rate,mean_steps,median_steps,p90_steps,"
      "mean_wall_seconds,distinct,km_median_steps,km_median_ci95_low,km_median_ci95_high,rmst_"
      "steps,rmst_ci95_low,rmst_ci95_high,never_found,never_found_share");
  // No first_seen column in this (older) layout: the never-found count is unknown, not 0.
  EXPECT_EQ(field(agg, 0, "never_found"), "");
  EXPECT_EQ(field(agg, 0, "runs"), "5");
  EXPECT_EQ(field(agg, 0, "mean_steps"), "127.5");  // successes only: 510/4
  EXPECT_EQ(field(agg, 0, "distinct"), "5");
  EXPECT_EQ(field(agg, 0, "km_median_steps"), "120");
  EXPECT_EQ(field(agg, 0, "km_median_ci95_low"), "90");
  EXPECT_EQ(field(agg, 0, "km_median_ci95_high"), "");
  EXPECT_EQ(field(agg, 0, "rmst_steps"), "302");
  EXPECT_EQ(field(agg, 1, "point"), "2");
  EXPECT_EQ(field(agg, 1, "distinct"), "1");
  EXPECT_EQ(field(agg, 1, "km_median_steps"), "200");
  EXPECT_EQ(field(agg, 1, "km_median_ci95_low"), "150");
  EXPECT_EQ(field(agg, 1, "km_median_ci95_high"), "");
  EXPECT_EQ(field(agg, 1, "rmst_steps"), "587.5");
}

TEST(StatsAggregate, PointWithNoCaptureHasEmptyKmMedian) {
  const std::string agg = hunt::aggregate_csv(
      "point,k,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds\n"
      "0,a,1,timeout,400,,0,0.1,\n0,a,2,escaped,100,,0,0.1,\n");
  EXPECT_EQ(field(agg, 0, "captured"), "0");
  EXPECT_EQ(field(agg, 0, "km_median_steps"), "");
  EXPECT_EQ(field(agg, 0, "km_median_ci95_low"), "");
  EXPECT_EQ(field(agg, 0, "km_median_ci95_high"), "");
  EXPECT_EQ(field(agg, 0, "rmst_steps"), "250");  // (400 + 100)/2
  EXPECT_EQ(field(agg, 0, "distinct"), "");       // no fingerprint column
}

TEST(StatsAggregate, CollapseWarnings) {
  EXPECT_EQ(hunt::collapse_warnings(small_results()),
            (std::vector<std::string>{
                "team.strategy=dsla, evader.pose[0]=3: 4 seeds gave 1 distinct episode"}));
  EXPECT_EQ(hunt::collapse_warnings("point,seed,outcome,steps,wall_seconds,fingerprint\n"
                                    "0,1,timeout,9,,x\n0,2,timeout,9,,y\n0,3,timeout,9,,x\n"
                                    "1,1,timeout,9,,x\n1,2,timeout,9,,x\n2,1,timeout,9,,z\n"),
            (std::vector<std::string>{"point 0: 3 seeds gave 2 distinct episodes",
                                      "point 1: 2 seeds gave 1 distinct episode"}));
  EXPECT_TRUE(hunt::collapse_warnings(
                  "point,seed,outcome,steps,wall_seconds\n0,1,timeout,9,\n0,2,timeout,9,\n")
                  .empty());  // without fingerprints nothing is known
}

namespace {

// Points: bcsla d 3 (0), bcsla d 5 (1), dsla d 3 (2), dsla d 5 (3), dslf d 5 (5, ignored).
// d 5, seeds 1–10: A 100 steps, B 200 (A faster) but B 50 on seed 10; seeds 11–13 tie at 300;
// seeds 14–19 only A captures, seed 20 only B.
std::string paired_results() {
  std::string s = small_results();
  s = s.substr(0, s.rfind('\n') + 1);  // without the torn row
  for (int seed = 1; seed <= 20; ++seed) {
    const bool tie = seed >= 11 && seed <= 13;
    const int a = tie ? 300 : 100, b = tie ? 300 : seed == 10 ? 50 : 200;
    s += row({1, "bcsla", 5, seed, seed == 20 ? "timeout" : "captured", seed == 20 ? 1000 : a,
              "p" + std::to_string(seed)});
    s += row({3, "dsla", 5, seed, seed >= 14 && seed <= 19 ? "escaped" : "captured",
              seed >= 14 && seed <= 19 ? 700 : b, "q" + std::to_string(seed)});
  }
  for (int seed = 1; seed <= 3; ++seed) s += row({5, "dslf", 5, seed, "captured", 1, "r"});
  return s;
}

}  // namespace

// d 3: seeds 1–4 are in both (seed 5 only in A): both captured on 1 (100 vs 150: A faster) and
// 2 (200 vs 200: tie), median of −50 and 0 = −25; seed 3 only A; sign p for 1 of 1 = 1.
// d 5: both captured on 13 pairs, 9 A faster, 1 B faster, 3 ties (dropped) → 0.021484375;
// median A − B: nine −100, three 0, one +50 → −100; McNemar 6 vs 1 → 0.125.
TEST(Paired, HandMadePairs) {
  const hunt::ResultsTable t = hunt::read_results_table(paired_results(), "r");
  const hunt::PairedComparison c =
      hunt::compare_paired(t, hunt::parse_paired("team.strategy=bcsla,dsla"));
  EXPECT_EQ(c.key_names, (std::vector<std::string>{"evader.pose[0]"}));
  EXPECT_EQ(hunt::paired_csv(c),
            "evader.pose[0],pairs,both_captured,median_diff_steps,a_faster,b_faster,ties,sign_p,a_"
            "only,b_only,"
            "mcnemar_p\n"
            "3,4,2,-25,1,0,1,1,1,0,1\n"
            "5,20,13,-100,9,1,3,0.021484375,6,1,0.125\n");
  // Swapping A and B flips the signs and the sides, not the p-values.
  const hunt::PairedComparison s =
      hunt::compare_paired(t, hunt::parse_paired("team.strategy=dsla,bcsla"));
  EXPECT_EQ(hunt::paired_csv(s).substr(hunt::paired_csv(s).find("\n5,")),
            "\n5,20,13,100,1,9,3,0.021484375,1,6,0.125\n");
}

TEST(Paired, SpecKeepsBracketedValuesWhole) {
  const hunt::PairedSpec p = hunt::parse_paired("evader.pose=[4, 0, 180],[8, 0, 180]");
  EXPECT_EQ(p.key, "evader.pose");
  EXPECT_EQ(p.a, "[4, 0, 180]");
  EXPECT_EQ(p.b, "[8, 0, 180]");
  for (const char* bad :
       {"team.strategy", "team.strategy=bcsla", "=a,b", "k=a,b,c", "k=a,", "k=a,a"})
    EXPECT_THROW(hunt::parse_paired(bad), hunt::UsageError) << bad;
}

// Each error names its problem and leaves the directory as it was.
TEST(Paired, ErrorsAreUsageErrorsAndWriteNothing) {
  TempDir d;
  spit(d / "results.csv", paired_results());
  spit(d / "aggregate.csv", "old\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"team.strategi=bcsla,dsla",
       "'team.strategi' is not a swept key of results.csv (swept: team.strategy, "
       "evader.pose[0]); did you mean 'team.strategy'?"},
      {"random:heading=1,2", "'random:heading' is not a swept key"},
      {"team.strategy=bcsla,lilcs",
       "team.strategy has no value 'lilcs' in results.csv (values: bcsla, dsla, dslf)"},
      {"team.strategy=bcsla", "expected KEY=A,B"},
  };
  for (const auto& [spec, message] : cases) {
    hunt::StatsOptions o;
    o.dir = d.path().string();
    o.paired = spec;
    std::ostringstream out, err;
    try {
      hunt::stats_command(o, out, err);
      ADD_FAILURE() << spec << ": no error";
    } catch (const hunt::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
    EXPECT_EQ(out.str(), "") << spec;
    EXPECT_EQ(slurp(d / "aggregate.csv"), "old\n") << spec;
    EXPECT_FALSE(fs::exists(d / "paired.csv")) << spec;
  }
}

// Rates and intervals to 3 decimals, RMST to 1, p to 3 significant digits (the CSVs keep every
// digit); Wilson 95% for 4/5 is [0.376, 0.964], for 2/4 [0.150, 0.850].
TEST(StatsCommand, MarkdownTables) {
  TempDir d;
  spit(d / "results.csv", small_results());
  hunt::StatsOptions o;
  o.dir = d.path().string();
  o.paired = "team.strategy=bcsla,dsla";
  o.table = "md";
  std::ostringstream out, err;
  ASSERT_EQ(hunt::stats_command(o, out, err), 0);
  EXPECT_EQ(out.str(),
            "| team.strategy | evader.pose[0] | n | captured | capture rate [95% CI] | KM median "
            "steps [95% CI] | "
            "RMST steps [95% CI] | distinct |\n"
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n"
            // RMST 302 ± 1.96 s/√5 (s = 392.6) is −42.1..646.1, clipped to the runs' 90..1000;
            // 587.5 ± 1.96 · 476.8/2 runs past 1000, clipped there.
            "| bcsla | 3 | 5 | 4 | 0.8 [0.376, 0.964] | 120 [90, -] | 302 [90, 646.1] | 5 |\n"
            "| dsla | 3 | 4 | 2 | 0.5 [0.15, 0.85] | 200 [150, -] | 587.5 [150, 1000] | 1 |\n"
            "\n"
            "Paired on seed: team.strategy = bcsla (A) against dsla (B).\n\n"
            "| evader.pose[0] | pairs | both succeeded | median A-B steps | A faster | B faster | "
            "ties | sign p | "
            "A only | B only | McNemar p |\n"
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n"
            "| 3 | 4 | 2 | -25 | 1 | 0 | 1 | 1 | 1 | 0 | 1 |\n");
  EXPECT_NE(
      err.str().find(
          "hunt stats: team.strategy=dsla, evader.pose[0]=3: 4 seeds gave 1 distinct episode\n"),
      std::string::npos)
      << err.str();
  // --facts: each recorded fact's mean per point (bcsla.first_seen_at is 7 in every row).
  o.facts = true;
  std::ostringstream facts_out, facts_err;
  ASSERT_EQ(hunt::stats_command(o, facts_out, facts_err), 0);
  EXPECT_NE(facts_out.str().find("| distinct | mean bcsla.first_seen_at |\n"), std::string::npos)
      << facts_out.str();
  EXPECT_NE(facts_out.str().find("| 302 [90, 646.1] | 5 | 7 |\n"), std::string::npos)
      << facts_out.str();
  // --facts-max, and --by pooling points: d is 3 in both points, so --by evader.pose[0] is one
  // row of all 9 runs (6 captured; 9 distinct fingerprints among a..f: 6).
  o.facts = false;
  o.facts_max = true;
  o.by = {"evader.pose[0]"};
  o.paired.clear();
  std::ostringstream by_out, by_err;
  ASSERT_EQ(hunt::stats_command(o, by_out, by_err), 0);
  EXPECT_NE(by_out.str().find("| evader.pose[0] | n | captured |"), std::string::npos)
      << by_out.str();
  EXPECT_NE(by_out.str().find("| 3 | 9 | 6 | 0.667 ["), std::string::npos) << by_out.str();
  EXPECT_NE(by_out.str().find("| 6 | 7 |\n"), std::string::npos)
      << by_out.str();  // distinct, max fact
  o.by = {"no.such.key"};
  std::ostringstream bad_out, bad_err;
  EXPECT_THROW(hunt::stats_command(o, bad_out, bad_err), hunt::UsageError);
  o.by.clear();
  o.facts_max = false;
  o.paired = "team.strategy=bcsla,dsla";
  // md-paired: the paired table alone.
  o.table = "md-paired";
  std::ostringstream paired_out, paired_err;
  ASSERT_EQ(hunt::stats_command(o, paired_out, paired_err), 0);
  EXPECT_EQ(
      paired_out.str().rfind("Paired on seed: team.strategy = bcsla (A) against dsla (B).\n\n", 0),
      0u)
      << paired_out.str();
  o.table = "md";
  // The p-values in the table: 3 significant digits.
  spit(d / "results.csv", paired_results());
  std::ostringstream out2, err2;
  ASSERT_EQ(hunt::stats_command(o, out2, err2), 0);
  EXPECT_NE(out2.str().find("| 5 | 20 | 13 | -100 | 9 | 1 | 3 | 0.0215 | 6 | 1 | 0.125 |\n"),
            std::string::npos)
      << out2.str();
}

// md-facts: a row per fact, a column per point. Two facts, one of them missing in two of
// bcsla's runs: ddr.x means (1 + 2 + 4) / 3 = 2.333... over the three that have it, shown
// to --digits significant digits with "(3 of 5)"; ddr.y is 0.125 everywhere.
TEST(StatsCommand, FactsTableTurnsTheFactsIntoRows) {
  TempDir d;
  std::string s =
      "point,team.strategy,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds,"
      "fingerprint,"
      "ddr.x,ddr.y\n";
  const std::vector<std::string> rows = {
      "0,bcsla,1,goal_reached,10,,0,1,0,a,1,0.125", "0,bcsla,2,goal_reached,11,,0,1,0,b,2,0.125",
      "0,bcsla,3,timeout,50,,0,1,0,c,,0.125",       "0,bcsla,4,goal_reached,12,,0,1,0,d,4,0.125",
      "0,bcsla,5,escaped,7,,0,1,0,e,,0.125",        "1,dsla,1,goal_reached,9,,0,1,0,f,8,0.125"};
  for (const auto& r : rows) s += r + "\n";
  spit(d / "results.csv", s);
  hunt::StatsOptions o;
  o.dir = d.path().string();
  o.table = "md-facts";
  o.digits = 3;
  std::ostringstream out, err;
  ASSERT_EQ(hunt::stats_command(o, out, err), 0);
  EXPECT_EQ(out.str(),
            "| fact | team.strategy = bcsla | team.strategy = dsla |\n"
            "| --- | ---: | ---: |\n"
            "| n | 5 | 1 |\n"
            "| goal reached | 3 | 1 |\n"
            "| distinct | 5 | 1 |\n"
            "| ddr.x | 2.33 (3 of 5) | 8 |\n"
            "| ddr.y | 0.125 | 0.125 |\n");
  // Both statistics: each fact twice, named.
  o.facts = o.facts_max = true;
  std::ostringstream both, both_err;
  ASSERT_EQ(hunt::stats_command(o, both, both_err), 0);
  EXPECT_NE(both.str().find("| mean ddr.x | 2.33 (3 of 5) | 8 |\n| max ddr.x | 4 (3 of 5) | 8 |\n"),
            std::string::npos)
      << both.str();
  // --digits out of range, and a table of facts from results that record none: exit 2, nothing
  // written.
  o.digits = 0;
  std::ostringstream e1, e1_err;
  EXPECT_THROW(hunt::stats_command(o, e1, e1_err), hunt::UsageError);
  o.digits = 4;
  fs::remove(d / "aggregate.csv");
  std::string no_facts;  // small_results() without its fact column
  std::istringstream lines(small_results());
  for (std::string line; std::getline(lines, line);)
    no_facts += line.substr(0, line.rfind(',')) + "\n";
  no_facts.pop_back();  // the torn last row stays torn (a complete short row is an error)
  spit(d / "results.csv", no_facts);
  o.table = "md";
  std::ostringstream fine, fine_err;
  ASSERT_EQ(hunt::stats_command(o, fine, fine_err), 0);  // the results themselves are good
  fs::remove(d / "aggregate.csv");
  o.table = "md-facts";
  std::ostringstream e2, e2_err;
  EXPECT_THROW(hunt::stats_command(o, e2, e2_err), hunt::UsageError);
  EXPECT_FALSE(fs::exists(d / "aggregate.csv"));
}

// --below FACT=X counts the runs whose fact is below X, "k of m" over the m runs that have
// it: a share where a mean of a two-humped fact misleads. ddr.x is 1, 2, 4 (two runs without)
// for bcsla and 8 for dsla; below 3: 2 of 3 and 0 of 1; below 1 (strictly): 0 of 3.
TEST(StatsCommand, BelowCountsTheRunsUnderAThreshold) {
  TempDir d;
  std::string s =
      "point,team.strategy,seed,outcome,steps,capture_step,collisions,min_clearance,wall_seconds,"
      "fingerprint,ddr.x,ddr.y\n";
  for (const auto& r : std::vector<std::string>{
           "0,bcsla,1,goal_reached,10,,0,1,0,a,1,0.125",
           "0,bcsla,2,goal_reached,11,,0,1,0,b,2,0.125", "0,bcsla,3,timeout,50,,0,1,0,c,,0.125",
           "0,bcsla,4,goal_reached,12,,0,1,0,d,4,0.125", "0,bcsla,5,escaped,7,,0,1,0,e,,0.125",
           "1,dsla,1,goal_reached,9,,0,1,0,f,8,0.125"})
    s += r + "\n";
  spit(d / "results.csv", s);
  hunt::StatsOptions o;
  o.dir = d.path().string();
  o.table = "md";
  o.below = {"ddr.x=3", "ddr.x=1", "ddr.y=0.5"};
  std::ostringstream out, err;
  ASSERT_EQ(hunt::stats_command(o, out, err), 0);
  EXPECT_NE(out.str().find("| distinct | ddr.x < 3 | ddr.x < 1 | ddr.y < 0.5 |\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("| 5 | 2 of 3 | 0 of 3 | 5 of 5 |\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("| 1 | 0 of 1 | 0 of 1 | 1 of 1 |\n"), std::string::npos) << out.str();
  // md-facts: a row each, after the facts.
  o.table = "md-facts";
  o.below = {"ddr.x=3"};
  std::ostringstream facts, facts_err;
  ASSERT_EQ(hunt::stats_command(o, facts, facts_err), 0);
  EXPECT_NE(facts.str().find("| ddr.y | 0.125 | 0.125 |\n| ddr.x < 3 | 2 of 3 | 0 of 1 |\n"),
            std::string::npos)
      << facts.str();
  // Bad: not FACT=X, a fact not recorded, not a number, without a table, with md-paired.
  fs::remove(d / "aggregate.csv");
  o.table = "md";
  for (const char* bad : {"ddr.x", "=3", "ddr.x=", "ddr.z=1", "ddr.x=one", "ddr.x=nan"}) {
    o.below = {bad};
    std::ostringstream e, e_err;
    EXPECT_THROW(hunt::stats_command(o, e, e_err), hunt::UsageError) << bad;
  }
  o.below = {"ddr.x=3"};
  o.table.clear();
  std::ostringstream no_table, no_table_err;
  EXPECT_THROW(hunt::stats_command(o, no_table, no_table_err), hunt::UsageError);
  EXPECT_FALSE(fs::exists(d / "aggregate.csv"));
  const Split cli = run_split("stats " + d.path().string() + " --table md --below ddr.z=1");
  EXPECT_EQ(cli.status, 2);
  EXPECT_NE(cli.err.find("--below ddr.z=1: 'ddr.z' is not a recorded fact of this batch "
                         "(recorded: ddr.x, ddr.y)"),
            std::string::npos)
      << cli.err;
  EXPECT_FALSE(fs::exists(d / "aggregate.csv"));
  const Split ok = run_split("stats " + d.path().string() +
                             " --table md -q --below ddr.x=3,ddr.x=1 --below ddr.y=0.5");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("| ddr.x < 3 | ddr.x < 1 | ddr.y < 0.5 |"), std::string::npos) << ok.out;
}

// Through the binary: exit 0, the same stdout twice, aggregate.csv exactly what `hunt batch`
// writes for these results, paired.csv, the warning on stderr.
TEST(StatsCli, EndToEnd) {
  TempDir d;
  spit(d / "results.csv", paired_results());
  const std::string args =
      "stats " + d.path().string() + " --paired team.strategy=bcsla,dsla --table md";
  const Split a = run_split(args);
  ASSERT_EQ(a.status, 0) << a.err;
  const Split b = run_split(args);
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("Paired on seed: team.strategy = bcsla (A) against dsla (B)."),
            std::string::npos)
      << a.out;
  EXPECT_EQ(slurp(d / "aggregate.csv"), hunt::aggregate_csv(paired_results()));
  EXPECT_NE(slurp(d / "paired.csv").find("5,20,13,-100,9,1,3,0.021484375,6,1,0.125\n"),
            std::string::npos);
  EXPECT_NE(
      a.err.find(
          "hunt stats: team.strategy=dslf, evader.pose[0]=5: 3 seeds gave 1 distinct episode\n"),
      std::string::npos)
      << a.err;
  // Without --table nothing goes to stdout.
  EXPECT_EQ(run_split("stats " + d.path().string() + " -q").out, "");
}

TEST(StatsCli, BadInputIsExit2AndWritesNothing) {
  TempDir d;
  const Split none = run_split("stats " + (d / "nowhere").string());
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no such directory"), std::string::npos) << none.err;
  const Split empty = run_split("stats " + d.path().string());
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("no results.csv there"), std::string::npos) << empty.err;
  EXPECT_TRUE(fs::is_empty(d.path()));
  spit(d / "results.csv", paired_results());
  const Split bad = run_split("stats " + d.path().string() + " --paired team.strategy=bcsla,nope");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("hunt: error: --paired: team.strategy has no value 'nope'"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(run_split("stats " + d.path().string() + " --table html").status, 2);
  EXPECT_FALSE(fs::exists(d / "aggregate.csv"));
  EXPECT_FALSE(fs::exists(d / "paired.csv"));
}

// A real batch writes the new columns, and `hunt stats` on its directory rewrites the same
// bytes; distinct is filled exactly when results.csv has a fingerprint column.
TEST(StatsCli, BatchAggregateMatchesStats) {
  TempDir d;
  spit(d / "s.yaml",
       "name: t\nworld: " + world("greedy_arena.yaml") +
           "\nset: [max_steps=300]\ngrid:\n  evader.strategy: [safety-motion, static]\n"
           "seeds: {from: 1, count: 3}\n");
  ASSERT_EQ(run_hunt("batch " + (d / "s.yaml").string() + " --quiet --reproducible -j 2 --out " +
                     (d / "o").string())
                .status,
            0);
  const std::string agg = slurp(d / "o/aggregate.csv");
  EXPECT_NE(lines_of(agg).at(0).find(
                ",distinct,km_median_steps,km_median_ci95_low,km_median_ci95_high,rmst_steps"),
            std::string::npos)
      << agg;
  const bool fingerprints =
      lines_of(slurp(d / "o/results.csv")).at(0).find(",fingerprint") != std::string::npos;
  EXPECT_EQ(field(agg, 0, "distinct").empty(), !fingerprints);
  EXPECT_EQ(field(agg, 0, "runs"), "3");
  ASSERT_EQ(run_split("stats " + (d / "o").string()).status, 0);
  EXPECT_EQ(slurp(d / "o/aggregate.csv"), agg);
}
