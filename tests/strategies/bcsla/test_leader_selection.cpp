// Leader selection: candidates for N = 3..6, d_lm, the k_as hysteresis, a
// failed leader replaced, the fallbacks of A5.
// Labels such as (A5) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/leader_selection.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "bcsla_test_helpers.h"

namespace hunt::bcsla {
namespace {

using test::ring;

// R_i at 0° and N − 1 others: n_left at 20°, 40°, ... (φ ∈ (0, π)), the rest at −20°,
// −40°, ... (φ ∈ (π, 2π)).
std::vector<Member> split(int n_left, int n_right) {
  std::vector<int> ids{1};
  std::vector<double> deg{0};
  for (int k = 1; k <= n_left; ++k) {
    ids.push_back(static_cast<int>(ids.size()) + 1);
    deg.push_back(20.0 * k);
  }
  for (int k = 1; k <= n_right; ++k) {
    ids.push_back(static_cast<int>(ids.size()) + 1);
    deg.push_back(-20.0 * k);
  }
  return ring(ids, deg, 2.0);
}

TEST(LeaderCandidates, TheSpecTableForThreeToSix) {
  // bcsla §4.2.3: N=3 → (1,1); N=4 → (1,2), (2,1); N=5 → (2,2); N=6 → (2,3), (3,2).
  const std::set<std::pair<int, int>> allowed[7] = {
      {}, {}, {}, {{1, 1}}, {{1, 2}, {2, 1}}, {{2, 2}}, {{2, 3}, {3, 2}}};
  for (int n = 3; n <= 6; ++n)
    for (int left = 0; left <= n - 1; ++left) {
      const auto team = split(left, n - 1 - left);
      const SideCounts s = side_counts(team, 0, Vec2::Zero());
      EXPECT_EQ(s.n_rl, left);
      EXPECT_EQ(s.n_rr, n - 1 - left);
      EXPECT_EQ(is_candidate(team, 0, Vec2::Zero()), allowed[n].count({left, n - 1 - left}) == 1)
          << "N=" << n << " n_rl=" << left;
    }
}

TEST(LeaderCandidates, PhiEqualToPiCountsOnTheRightSide) {
  // φ ∈ [0, π) is left, [π, 2π) right: a robot exactly opposite (atan2(0, −2) = π) is on
  // the right.
  const std::vector<Member> team{{1, Vec2(2, 0)}, {2, Vec2(0, 2)}, {3, Vec2(-2, 0)}};
  const SideCounts s = side_counts(team, 0, Vec2::Zero());
  EXPECT_EQ(s.n_rl, 1);
  EXPECT_EQ(s.n_rr, 1);
}

TEST(LeaderCandidates, OnlyTheMiddleRobotOfFigureTwo) {
  const auto team = ring({1, 3, 2, 5, 4}, {0, 30, 60, 90, 120}, 3.0);
  EXPECT_EQ(candidates(team, Vec2::Zero()), (std::vector<std::size_t>{2}));
  const LeaderChoice c = select_leader(team, Vec2::Zero(), 2.0, 0.9, 1);
  EXPECT_EQ(team[c.leader].id, 2);  // robot 2 replaces robot 1, as in the paper
  EXPECT_TRUE(c.from_candidates);
}

TEST(LeaderSelection, MinimumDlmAmongCandidates) {
  // Three candidates with d_lm 0.4237 (1), 0.5089 (2), 0.4491 (3) at r_sc = 2.
  const auto team = ring({1, 2, 3}, {0, 117, 248}, {2.1, 2.2, 2.3});
  ASSERT_EQ(candidates(team, Vec2::Zero()).size(), 3u);
  const double d1 = d_lm(team, 0, Vec2::Zero(), 2.0), d2 = d_lm(team, 1, Vec2::Zero(), 2.0),
               d3 = d_lm(team, 2, Vec2::Zero(), 2.0);
  ASSERT_LT(d1, d3);
  ASSERT_LT(d3, d2);
  const LeaderChoice c = select_leader(team, Vec2::Zero(), 2.0, 0.9, std::nullopt);
  EXPECT_EQ(team[c.leader].id, 1);
  EXPECT_DOUBLE_EQ(c.score, d1);
}

TEST(LeaderSelection, HysteresisKeepsTheLeaderOnANearTie) {
  const auto team = ring({1, 2, 3}, {0, 117, 248}, {2.1, 2.2, 2.3});
  const double d1 = d_lm(team, 0, Vec2::Zero(), 2.0), d2 = d_lm(team, 1, Vec2::Zero(), 2.0),
               d3 = d_lm(team, 2, Vec2::Zero(), 2.0);
  ASSERT_LT(0.9 * d3, d1);  // leader 3 is worse than 1 by less than the bonus
  ASSERT_GT(0.9 * d2, d1);  // leader 2 is worse by more
  EXPECT_EQ(team[select_leader(team, Vec2::Zero(), 2.0, 0.9, 3).leader].id, 3);
  EXPECT_EQ(team[select_leader(team, Vec2::Zero(), 2.0, 0.9, 2).leader].id, 1);
  // Without the bonus (k_as → 1) the better robot wins over the current leader.
  EXPECT_EQ(team[select_leader(team, Vec2::Zero(), 2.0, 0.999999, 3).leader].id, 1);
}

TEST(LeaderSelection, ExactTiesGoToTheLowestId) {
  // A regular square: every robot a candidate with the same d_lm (0).
  const auto team = ring({7, 3, 9, 5}, {0, 90, 180, 270}, 2.0);
  EXPECT_EQ(candidates(team, Vec2::Zero()).size(), 4u);
  EXPECT_EQ(team[select_leader(team, Vec2::Zero(), 2.0, 0.9, std::nullopt).leader].id, 3);
}

// With distinct bearings some robot always splits the others evenly; only robots sharing a
// bearing can leave no candidate. N = 5 at 270°, 206.6°, 180° (two robots) and 45°.
std::vector<Member> no_candidate() {
  return {{1, Vec2(0, -2)}, {2, Vec2(-2, -1)}, {3, Vec2(-2, 0)}, {4, Vec2(-3, 0)}, {5, Vec2(1, 1)}};
}

TEST(LeaderSelection, NoCandidateKeepsTheCurrentLeader) {
  const auto team = no_candidate();
  ASSERT_TRUE(candidates(team, Vec2::Zero()).empty());
  for (int current : {1, 4}) {
    const LeaderChoice c = select_leader(team, Vec2::Zero(), 2.0, 0.9, current);
    EXPECT_EQ(team[c.leader].id, current);
    EXPECT_FALSE(c.from_candidates);
  }
}

TEST(LeaderSelection, AFailedLeaderIsReplaced) {
  // Leader 4 fails: it is no longer in the team, so `current` names nobody present.
  auto team = ring({1, 2, 3, 4}, {0, 100, 200, 300}, 2.0);
  ASSERT_TRUE(is_candidate(team, 3, Vec2::Zero()));
  team.pop_back();
  const LeaderChoice c = select_leader(team, Vec2::Zero(), 2.0, 0.9, 4);
  EXPECT_NE(team[c.leader].id, 4);
  EXPECT_TRUE(c.from_candidates);
}

TEST(LeaderSelection, FailedLeaderAndNoCandidateTakesTheMinimumDlmOverEveryone) {
  // A5c: no candidate and the leader (99) gone; A5b (no leader yet) is the same rule.
  const auto team = no_candidate();
  std::size_t best = 0;
  for (std::size_t i = 1; i < team.size(); ++i)
    if (d_lm(team, i, Vec2::Zero(), 2.0) < d_lm(team, best, Vec2::Zero(), 2.0)) best = i;
  for (std::optional<int> current : {std::optional<int>(99), std::optional<int>()}) {
    const LeaderChoice c = select_leader(team, Vec2::Zero(), 2.0, 0.9, current);
    EXPECT_EQ(c.leader, best);
    EXPECT_FALSE(c.from_candidates);
    EXPECT_DOUBLE_EQ(c.score, d_lm(team, best, Vec2::Zero(), 2.0));
  }
}

}  // namespace
}  // namespace hunt::bcsla
