// The tabulated safety test (strategies/safety_test.h) against the definitions of eqs 9–10
// in safety_motion.h, value for value and bit for bit, on random scans and every Q; and its
// cache: one verdict per scan, computed again only when the scan or the step changes.
#include "strategies/safety_test.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "strategies/safety_motion.h"

namespace hunt {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

SectorScan random_scan(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SectorScan s = empty_scan(3.0);
  const double p = u(g);  // how many sectors sense something
  for (auto& r : s.sectors)
    if (u(g) < p) {
      r.hit = true;
      // Touching, overlapping (a reading of 0) and far readings.
      r.distance = u(g) < 0.05 ? 0.0 : 3.0 * u(g) * u(g);
      r.what = HitKind::Robot;
    }
  return s;
}

TEST(SafetyTest, EveryVerdictIsTheDefinitionsBitForBit) {
  std::mt19937_64 g(2828);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  size_t compared = 0;
  for (int Q : {1, 2, 3, 4, 7, 24, 25, 36, 360, 3600}) {
    SafetyTest test(Q);
    const int scans = Q > 100 ? 200 : 5000;
    for (int k = 0; k < scans; ++k) {
      const SectorScan scan = random_scan(g);
      const double V_e = k % 3 == 0 ? 0.1 : 0.5 * u(g);
      const double L_safe = k % 5 == 0 ? 0.39 : u(g);
      const SafetyVerdict& v = test.of(scan, V_e, L_safe);
      ASSERT_EQ(v.dis.size(), static_cast<size_t>(Q));
      int count = 0;
      for (int q = 0; q < Q; ++q) {
        const double zeta = candidate_direction(q, Q);
        const double want = direction_clearance(scan, V_e, zeta);
        ASSERT_TRUE(same_bits(v.dis[static_cast<size_t>(q)], want))
            << "Q " << Q << " q " << q << ": " << v.dis[static_cast<size_t>(q)] << " vs " << want;
        const bool feasible = direction_feasible(scan, V_e, L_safe, zeta);
        ASSERT_EQ(v.feasible[static_cast<size_t>(q)], feasible) << "Q " << Q << " q " << q;
        count += feasible ? 1 : 0;
        ++compared;
      }
      ASSERT_EQ(v.feasible_count, count);
      ASSERT_EQ(v.feasible_count == 0, no_feasible_direction(scan, V_e, L_safe, Q));
      ASSERT_EQ(v.feasible, feasible_directions(scan, V_e, L_safe, Q));
    }
  }
  EXPECT_GT(compared, 1'000'000u);
}

TEST(SafetyTest, TheEvadersMotionOnTheVerdictIsTheMotionOnTheScan) {
  std::mt19937_64 g(7);
  SafetyParams p;
  SafetyTest test(p.Q);
  for (int k = 0; k < 3000; ++k) {
    const SectorScan scan = random_scan(g);
    Rng a(11, static_cast<uint64_t>(k)), b(11, static_cast<uint64_t>(k));
    const EvaderStep direct = safety_motion(scan, 0.1, p, a);
    const EvaderStep shared = safety_motion(scan, 0.1, p, test.of(scan, 0.1, p.L_safe), b);
    ASSERT_TRUE(same_bits(direct.motion.beta, shared.motion.beta)) << k;
    ASSERT_TRUE(same_bits(direct.motion.step, shared.motion.step)) << k;
    ASSERT_EQ(direct.motion.feasible, shared.motion.feasible) << k;
    ASSERT_EQ(direct.state, shared.state) << k;
  }
}

TEST(SafetyTest, OneEvaluationPerScan) {
  SafetyTest test(24);
  SectorScan scan = empty_scan(3.0);
  scan.sectors[4] = {true, 0.3, HitKind::Robot, 1};
  const SafetyVerdict* first = &test.of(scan, 0.1, 0.39);
  const int count = first->feasible_count;
  EXPECT_LT(count, 24);
  // The same scan (another hit kind or id does not enter eq. 10): the same verdict.
  scan.sectors[4].id = 9;
  EXPECT_EQ(&test.of(scan, 0.1, 0.39), first);
  EXPECT_EQ(test.of(scan, 0.1, 0.39).feasible_count, count);
  // Another distance, step or L_safe: computed anew.
  scan.sectors[4].distance = 2.9;
  EXPECT_EQ(test.of(scan, 0.1, 0.39).feasible_count, 24);
  scan.sectors[4].distance = 0.3;
  EXPECT_EQ(test.of(scan, 0.1, 0.39).feasible_count, count);
  EXPECT_EQ(test.of(scan, 0.1, 0.0).feasible_count, 24);
  EXPECT_EQ(test.of(scan, 0.5, 0.39).feasible, feasible_directions(scan, 0.5, 0.39, 24));
}

}  // namespace
}  // namespace hunt
