// The per-tick fast paths (no O(N²) work where §4.2.3 does not need it) give exactly what the
// all-pairs code gave: PolarIndex's side counts, candidates and d_lm against side_counts /
// is_candidate / d_lm, select_leader against the scoring loop it replaced, and the id-index
// lookups of dispersion search and the reference robot against their linear scans — on
// random teams of 1..200 robots, degenerate ones included (robots at identical angles,
// exactly opposite, one ulp apart, on the ±π cut, the centre on a robot, signed zeros).
// Labels such as (A3) are the decisions listed in docs/decisions.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

#include "bcsla_test_helpers.h"
#include "hunt/rng.h"
#include "strategies/bcsla/dispersion_search.h"
#include "strategies/bcsla/leader_selection.h"
#include "strategies/bcsla/prediction.h"

namespace hunt::bcsla {
namespace {

// ---- The replaced code, verbatim in substance (the references). ----

std::vector<std::size_t> candidates_all_pairs(const std::vector<Member>& team, const Vec2& c_T) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < team.size(); ++i)
    if (is_candidate(team, i, c_T)) out.push_back(i);
  return out;
}

LeaderChoice select_leader_all_pairs(const std::vector<Member>& team, const Vec2& c_T, double r_sc,
                                     double k_as, std::optional<int> current) {
  const std::optional<std::size_t> cur = current ? index_of(team, *current) : std::nullopt;
  const std::size_t cur_index = cur.value_or(team.size());
  std::vector<std::size_t> pool = candidates_all_pairs(team, c_T);
  const bool from_candidates = !pool.empty();
  if (!from_candidates) {
    if (cur) return {*cur, false, d_lm(team, *cur, c_T, r_sc) * k_as};
    for (std::size_t i = 0; i < team.size(); ++i) pool.push_back(i);
  }
  LeaderChoice best;
  bool have = false;
  for (std::size_t c : pool) {
    double score = d_lm(team, c, c_T, r_sc);
    if (c == cur_index) score *= k_as;
    const long long key = tie_key(score), best_key = tie_key(best.score);
    if (!have || key < best_key || (key == best_key && team[c].id < team[best.leader].id)) {
      best = {c, from_candidates, score};
      have = true;
    }
  }
  return best;
}

std::optional<Vec2> nearest_seen_robot_all_pairs(const RobotObs& self,
                                                 const std::vector<RobotObs>& normal) {
  std::optional<Vec2> best;
  double best_d = 0.0;
  for (const RobotObs& o : normal) {
    if (o.id == self.id) continue;
    if (std::find(self.sees_robots.begin(), self.sees_robots.end(), o.id) == self.sees_robots.end())
      continue;
    const double d = (o.pose.p - self.pose.p).norm();
    if (!best || d < best_d) {
      best = o.pose.p;
      best_d = d;
    }
  }
  return best;
}

std::optional<std::size_t> reference_robot_all_pairs(const std::vector<RobotObs>& robots,
                                                     const std::vector<int>& seen_by,
                                                     const Vec2& p_T) {
  std::optional<std::size_t> best;
  double best_d = 0.0;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    if (std::find(seen_by.begin(), seen_by.end(), robots[k].id) == seen_by.end()) continue;
    const double d = (robots[k].pose.p - p_T).norm();
    if (!best || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

// ---- Random teams. ----

// How wrap_2pi(θ_m − ψ) treats a pair: 2 = a tiny negative difference wrapped to 0, 5 = a
// difference of 2π wrapped to 0 (the two cases where φ is not what the raw angles say), to
// check that the generator reaches them.
int wrap_case(double theta, double psi) {
  const double d = theta - psi;
  if (d < 0.0 && d + kTwoPi >= kTwoPi) return 2;
  if (d >= kTwoPi) return 5;
  return 0;
}

struct Scene {
  Vec2 c = Vec2::Zero();
  std::vector<Member> team;
};

double pick(Rng& rng, std::initializer_list<double> v) {
  return *(v.begin() + static_cast<std::size_t>(rng.uniform01() * static_cast<double>(v.size())));
}

// One random scene of `n` robots. Positions come from a mix of layouts, chosen per robot, so
// that one team combines several degeneracies.
Scene random_scene(Rng& rng, int n) {
  Scene s;
  const int centre_kind = static_cast<int>(rng.uniform01() * 4);
  if (centre_kind == 1) s.c = Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
  if (centre_kind == 2) s.c = Vec2(std::round(rng.uniform(-3, 3)), std::round(rng.uniform(-3, 3)));
  std::vector<Vec2> p;
  while (static_cast<int>(p.size()) < n) {
    const int kind = static_cast<int>(rng.uniform01() * 10);
    Vec2 q;
    switch (kind) {
      case 0:  // anywhere
        q = s.c + Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
        break;
      case 1:  // on a circle around the centre, evenly with a little jitter (a besieging ring)
        q = s.c + rng.uniform(1.8, 2.2) *
                      unit(kTwoPi * std::floor(rng.uniform(0, 24)) / 24 + rng.uniform(-0.01, 0.01));
        break;
      case 2:  // on integer offsets from the centre: exact axes, diagonals, opposite pairs
        q = s.c + Vec2(std::round(rng.uniform(-3, 3)), std::round(rng.uniform(-3, 3)));
        break;
      case 3:  // exactly opposite (through the centre) or identical to an earlier robot
        if (!p.empty()) {
          const Vec2 o =
              p[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(p.size()))];
          q = rng.uniform01() < 0.5 ? Vec2(s.c - (o - s.c)) : o;
        } else {
          q = s.c;
        }
        break;
      case 4:  // the same ray as an earlier robot at a power-of-two multiple (identical angle)
        if (!p.empty()) {
          const Vec2 o =
              p[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(p.size()))];
          q = s.c + pick(rng, {0.5, 2.0, 4.0, -1.0}) * (o - s.c);
        } else {
          q = s.c + Vec2(1, 0);
        }
        break;
      case 5:  // a few ulps from an earlier robot (angles one ulp apart: tiny negative wraps)
        if (!p.empty()) {
          q = p[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(p.size()))];
          const int steps = static_cast<int>(rng.uniform(-3, 4));
          for (int k = 0; k < std::abs(steps); ++k)
            q.y() = std::nextafter(q.y(), steps > 0 ? 1e300 : -1e300);
        } else {
          q = s.c + Vec2(0, 1);
        }
        break;
      case 6:  // on the ±π cut (behind the centre along −x), signed zeros and tiny offsets
        q = Vec2(s.c.x() - rng.uniform(0.5, 3),
                 s.c.y() + pick(rng, {0.0, -0.0, 1e-17, -1e-17, 3e-16, -3e-16, 1e-300, -1e-300}));
        if (s.c.y() == 0.0 && rng.uniform01() < 0.5) q.y() = pick(rng, {0.0, -0.0});
        break;
      case 7:  // along +x with tiny offsets (θ ≈ 0, where ulps are tiniest)
        q = Vec2(s.c.x() + rng.uniform(0.5, 3),
                 s.c.y() + pick(rng, {0.0, -0.0, 1e-17, -2e-17, 5e-17}));
        break;
      case 8:  // the centre itself (atan2 of zeros), possibly with signed zeros
        q = s.c;
        if (s.c == Vec2::Zero()) q = Vec2(pick(rng, {0.0, -0.0}), pick(rng, {0.0, -0.0}));
        break;
      default:  // angles 1e-9-ish apart (rounded-φ ties, A3) around a random ray
      {
        const double a = rng.uniform(-kPi, kPi);
        q = s.c + 2.0 * unit(a + 4e-10 * std::floor(rng.uniform(-3, 4)));
        break;
      }
    }
    p.push_back(q);
  }
  // Unique ids, shuffled against team order (so id ties and team order disagree), with gaps.
  std::vector<int> ids(static_cast<std::size_t>(n));
  std::iota(ids.begin(), ids.end(), 1);
  for (int& id : ids) id = id * 3 - static_cast<int>(rng.uniform01() * 2);  // still unique
  for (std::size_t k = ids.size(); k > 1; --k)
    std::swap(ids[k - 1], ids[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(k))]);
  for (int k = 0; k < n; ++k)
    s.team.push_back({ids[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k)]});
  return s;
}

void expect_same(const LeaderChoice& fast, const LeaderChoice& ref, const char* what, int trial) {
  EXPECT_EQ(fast.leader, ref.leader) << what << " trial " << trial;
  EXPECT_EQ(fast.from_candidates, ref.from_candidates) << what << " trial " << trial;
  // Bit for bit: the same doubles from the same operations.
  EXPECT_EQ(fast.score, ref.score) << what << " trial " << trial;
}

TEST(ScaleEquivalence, PolarIndexEqualsTheAllPairsLeaderSelection) {
  Rng rng(2024, 1);
  int wraps[6] = {0, 0, 0, 0, 0, 0};
  int trials = 0, candidate_total = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = 1 + static_cast<int>(std::pow(rng.uniform01(), 2.0) * 200);  // more small teams
    const Scene s = random_scene(rng, n);
    ++trials;
    const PolarIndex polar(s.team, s.c);

    for (std::size_t i = 0; i < s.team.size(); ++i) {
      const SideCounts a = polar.side_counts(i), b = side_counts(s.team, i, s.c);
      ASSERT_EQ(a.n_rl, b.n_rl) << "trial " << trial << " robot " << i;
      ASSERT_EQ(a.n_rr, b.n_rr) << "trial " << trial << " robot " << i;
      const double psi = angle_of(s.team[i].p - s.c);
      for (const Member& m : s.team) ++wraps[wrap_case(angle_of(m.p - s.c), psi)];
    }
    const std::vector<std::size_t> cand = candidates(s.team, s.c);
    ASSERT_EQ(cand, candidates_all_pairs(s.team, s.c)) << "trial " << trial;
    candidate_total += static_cast<int>(cand.size());

    const double r_sc = pick(rng, {2.0, 0.5, 0.0});
    // Every candidate's d_lm on small teams, a sample on large ones (select_leader below
    // compares all of them through its result anyway).
    for (std::size_t c = 0; c < s.team.size(); ++c) {
      if (n <= 60 || rng.uniform01() < 0.2) {
        ASSERT_EQ(polar.d_lm(c, r_sc), d_lm(s.team, c, s.c, r_sc))
            << "trial " << trial << " c " << c;
      }
    }

    const double k_as = pick(rng, {0.9, 1.0, 0.5});
    const int some = s.team[static_cast<std::size_t>(rng.uniform01() * n)].id;
    expect_same(select_leader(s.team, s.c, r_sc, k_as, std::nullopt),
                select_leader_all_pairs(s.team, s.c, r_sc, k_as, std::nullopt), "first", trial);
    expect_same(select_leader(s.team, s.c, r_sc, k_as, some),
                select_leader_all_pairs(s.team, s.c, r_sc, k_as, some), "current", trial);
    expect_same(select_leader(s.team, s.c, r_sc, k_as, 1000000),  // a failed (absent) leader
                select_leader_all_pairs(s.team, s.c, r_sc, k_as, 1000000), "absent", trial);
    if (HasFailure()) return;
  }
  // The generator reached the two wrap-arounds the class analysis has to get right.
  EXPECT_GT(wraps[2], 0);
  EXPECT_GT(wraps[5], 0);
  EXPECT_GT(candidate_total, trials);
}

TEST(ScaleEquivalence, PolarIndexOnAnEvenRingAndOnOneRay) {
  // Every robot a candidate (a besieging circle): the leader is the all-pairs one.
  for (int n : {3, 4, 10, 64, 200}) {
    std::vector<Member> ring;
    for (int k = 0; k < n; ++k) ring.push_back({n - k, 2.0 * unit(kTwoPi * k / n)});
    for (std::optional<int> cur :
         {std::optional<int>(), std::optional<int>(1), std::optional<int>(n)})
      expect_same(select_leader(ring, Vec2::Zero(), 2.0, 0.9, cur),
                  select_leader_all_pairs(ring, Vec2::Zero(), 2.0, 0.9, cur), "ring", n);
    // Everyone on one ray from the centre: all φ tie, ranked by id.
    std::vector<Member> ray;
    for (int k = 0; k < n; ++k) ray.push_back({(k * 7) % n + 1, Vec2(1.0 + k, 0.0)});
    const PolarIndex polar(ray, Vec2::Zero());
    for (std::size_t c = 0; c < ray.size(); ++c)
      ASSERT_EQ(polar.d_lm(c, 2.0), d_lm(ray, c, Vec2::Zero(), 2.0));
    expect_same(select_leader(ray, Vec2::Zero(), 2.0, 0.9, 2),
                select_leader_all_pairs(ray, Vec2::Zero(), 2.0, 0.9, 2), "ray", n);
  }
}

TEST(ScaleEquivalence, NearestSeenRobotAndReferenceRobotEqualTheLinearScans) {
  Rng rng(77, 3);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform01() * 120);
    std::vector<RobotObs> robots;
    std::vector<int> ids(static_cast<std::size_t>(n));
    std::iota(ids.begin(), ids.end(), 1);
    if (trial % 3 == 0)  // sparse ids: the hash-map path of IdIndex
      for (int& id : ids) id = id * 100003 + 7;
    for (std::size_t k = ids.size(); k > 1; --k)
      std::swap(ids[k - 1],
                ids[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(k))]);
    for (int k = 0; k < n; ++k) {
      // Integer coordinates: many exactly equal distances, so ties are decided by order.
      const Vec2 p(std::round(rng.uniform(-4, 4)), std::round(rng.uniform(-4, 4)));
      robots.push_back(test::robot_obs(ids[static_cast<std::size_t>(k)], p));
    }
    // Each robot sees a random subset, in random order, with failed (absent) ids and
    // sometimes itself and duplicates.
    for (RobotObs& r : robots) {
      for (const RobotObs& o : robots)
        if (rng.uniform01() < 0.4) r.sees_robots.push_back(o.id);
      if (rng.uniform01() < 0.3) r.sees_robots.push_back(-5);
      if (rng.uniform01() < 0.3) r.sees_robots.push_back(999999999);
      if (!r.sees_robots.empty() && rng.uniform01() < 0.3)
        r.sees_robots.push_back(r.sees_robots.front());
      for (std::size_t k = r.sees_robots.size(); k > 1; --k)
        std::swap(
            r.sees_robots[k - 1],
            r.sees_robots[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(k))]);
    }
    const IdIndex index = robot_index(robots);
    for (const RobotObs& r : robots) {
      const auto fast = nearest_seen_robot(r, robots, index),
                 ref = nearest_seen_robot_all_pairs(r, robots);
      ASSERT_EQ(fast.has_value(), ref.has_value()) << "trial " << trial;
      if (fast) {
        ASSERT_EQ(*fast, *ref) << "trial " << trial;
      }
      const auto own = nearest_seen_robot(r, robots);  // the one-off overload
      ASSERT_EQ(own.has_value(), ref.has_value());
      if (own) {
        ASSERT_EQ(*own, *ref);
      }
    }
    std::vector<int> seen_by;
    for (const RobotObs& r : robots)
      if (rng.uniform01() < 0.5) seen_by.push_back(r.id);
    seen_by.push_back(424242);  // not a normal robot
    std::reverse(seen_by.begin(), seen_by.end());
    const Vec2 p_T(std::round(rng.uniform(-4, 4)), std::round(rng.uniform(-4, 4)));
    ASSERT_EQ(reference_robot(robots, seen_by, p_T),
              reference_robot_all_pairs(robots, seen_by, p_T))
        << "trial " << trial;
  }
}

TEST(ScaleEquivalence, IdIndexFindsTheFirstPosition) {
  const std::vector<Member> team{{5, {}}, {2, {}}, {5, {}}, {-3, {}}};
  const IdIndex dense(team, [](const Member& m) { return m.id; });
  EXPECT_EQ(dense.find(5), std::optional<std::size_t>(0));
  EXPECT_EQ(dense.find(2), std::optional<std::size_t>(1));
  EXPECT_EQ(dense.find(-3), std::optional<std::size_t>(3));
  EXPECT_FALSE(dense.find(4));
  EXPECT_FALSE(dense.find(6));
  EXPECT_FALSE(dense.find(-4));
  const std::vector<Member> sparse{{2000000000, {}}, {-2000000000, {}}, {2000000000, {}}};
  const IdIndex hashed(sparse, [](const Member& m) { return m.id; });
  EXPECT_EQ(hashed.find(2000000000), std::optional<std::size_t>(0));
  EXPECT_EQ(hashed.find(-2000000000), std::optional<std::size_t>(1));
  EXPECT_FALSE(hashed.find(0));
  EXPECT_FALSE(IdIndex().find(1));
}

}  // namespace
}  // namespace hunt::bcsla
