// Labels such as (A3) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/leader_selection.h"

#include <algorithm>
#include <numeric>

namespace hunt::bcsla {

SideCounts side_counts(const std::vector<Member>& team, std::size_t i, const Vec2& c_T) {
  const double psi = angle_of(team[i].p - c_T);
  SideCounts s;
  for (std::size_t m = 0; m < team.size(); ++m) {
    if (m == i) continue;
    (polar_angle(c_T, psi, team[m].p) < kPi ? s.n_rl : s.n_rr) += 1;
  }
  return s;
}

namespace {

bool candidate_counts(const SideCounts& s, std::size_t n) {
  const int lo = (static_cast<int>(n) - 1) / 2;  // int((N−1)/2)
  const int hi = lo + 1;
  return s.n_rl >= lo && s.n_rl <= hi && s.n_rr >= lo && s.n_rr <= hi;
}

// The class (see PolarIndex) of θ against the axis ψ: what wrap_2pi(θ − ψ) computes, split
// where its value jumps. Left of the axis (φ < π): classes 0, 2, 3, 5.
int side_class(double theta, double psi) {
  const double d = theta - psi;
  if (d < 0.0) {
    const double r = d + kTwoPi;  // wrap_2pi: fmod(d, 2π) = d exactly, then + 2π
    if (r >= kTwoPi) return 2;    // rounds up to 2π: wrap_2pi subtracts it again → 0
    return r < kPi ? 0 : 1;
  }
  if (d >= kTwoPi) return 5;  // fmod(2π, 2π) = 0
  return d < kPi ? 3 : 4;
}

}  // namespace

bool is_candidate(const std::vector<Member>& team, std::size_t i, const Vec2& c_T) {
  return candidate_counts(side_counts(team, i, c_T), team.size());
}

std::vector<std::size_t> candidates(const std::vector<Member>& team, const Vec2& c_T) {
  return PolarIndex(team, c_T).candidates();
}

double d_lm(const std::vector<Member>& team, std::size_t c, const Vec2& c_T, double r_sc) {
  return max_displacement(team, angular_matching(team, c, c_T, r_sc));
}

PolarIndex::PolarIndex(const std::vector<Member>& team, const Vec2& c_T)
    : team_(team),
      c_T_(c_T),
      theta_(team.size()),
      sorted_(team.size()),
      sorted_theta_(team.size()) {
  for (std::size_t m = 0; m < team.size(); ++m) theta_[m] = angle_of(team[m].p - c_T);
  std::iota(sorted_.begin(), sorted_.end(), std::size_t{0});
  std::sort(sorted_.begin(), sorted_.end(), [&](std::size_t a, std::size_t b) {
    return theta_[a] != theta_[b] ? theta_[a] < theta_[b] : a < b;
  });
  for (std::size_t j = 0; j < sorted_.size(); ++j) sorted_theta_[j] = theta_[sorted_[j]];
}

PolarIndex::Runs PolarIndex::runs(double psi) const {
  Runs r;
  r.b[0] = 0;
  for (int k = 1; k < 6; ++k)
    r.b[k] = static_cast<std::size_t>(
        std::partition_point(sorted_theta_.begin(), sorted_theta_.end(),
                             [&](double t) { return side_class(t, psi) < k; }) -
        sorted_theta_.begin());
  return r;
}

SideCounts PolarIndex::side_counts(std::size_t i) const {
  const std::size_t n = team_.size();
  const Runs r = runs(theta_[i]);
  // Left: classes 0, 2, 3, 5; robot i itself is class 3 (d = 0) and is not counted.
  const std::size_t left = (r.b[1] - r.b[0]) + (r.b[4] - r.b[2]) + (n - r.b[5]);
  SideCounts s;
  s.n_rl = static_cast<int>(left) - 1;
  s.n_rr = static_cast<int>(n - left);
  return s;
}

bool PolarIndex::is_candidate(std::size_t i) const {
  return candidate_counts(side_counts(i), team_.size());
}

std::vector<std::size_t> PolarIndex::candidates() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < team_.size(); ++i)
    if (is_candidate(i)) out.push_back(i);
  return out;
}

double PolarIndex::d_lm(std::size_t c, double r_sc, std::optional<long long> stop_above) const {
  const std::size_t n = team_.size();
  const double psi = theta_[c];  // step1_1, as angular_matching computes it
  const Runs r = runs(psi);
  // AM's order by ascending rounded φ: φ = 0 first (classes 2 and 5), then the merge of
  // run A (classes 0–1, φ = (θ − ψ) + 2π) and run B (classes 3–4, φ = θ − ψ), both
  // ascending. The leader (class 3, φ = 0) is moved to the front of the first tie group.
  std::size_t z1 = r.b[2], z1_end = r.b[3], z2 = r.b[5];
  std::size_t a = 0, a_end = r.b[2], b = r.b[3], b_end = r.b[5];
  auto key_a = [&](std::size_t j) { return tie_key((sorted_theta_[j] - psi) + kTwoPi); };
  auto key_b = [&](std::size_t j) { return tie_key(sorted_theta_[j] - psi); };
  long long ka = a < a_end ? key_a(a) : 0, kb = b < b_end ? key_b(b) : 0;
  // The next member in order of rounded φ (ties in any order), false when none is left.
  auto next = [&](std::size_t& m, long long& key) {
    if (z1 < z1_end) {
      m = sorted_[z1++];
      key = 0;
    } else if (z2 < n) {
      m = sorted_[z2++];
      key = 0;
    } else if (a < a_end && (b >= b_end || ka <= kb)) {
      m = sorted_[a];
      key = ka;
      if (++a < a_end) ka = key_a(a);
    } else if (b < b_end) {
      m = sorted_[b];
      key = kb;
      if (++b < b_end) kb = key_b(b);
    } else {
      return false;
    }
    return true;
  };

  double d = 0.0;
  std::size_t slot = 0;
  std::vector<std::size_t> group;
  std::size_t m = 0;
  long long key = 0;
  bool more = next(m, key);
  while (more) {
    // One run of equal rounded φ, ranked by id (A3), the leader first.
    group.clear();
    const long long group_key = key;
    while (more && key == group_key) {
      group.push_back(m);
      more = next(m, key);
    }
    if (group.size() > 1)
      std::sort(group.begin(), group.end(), [&](std::size_t x, std::size_t y) {
        if ((x == c) != (y == c)) return x == c;
        return team_[x].id < team_[y].id;
      });
    for (const std::size_t g : group) {
      const double phi_n = kTwoPi * static_cast<double>(slot) / static_cast<double>(n);  // step1_3
      const Vec2 ideal = c_T_ + r_sc * unit(psi + phi_n);
      const double e = (ideal - team_[g].p).norm();
      if (e > d) {
        d = e;
        if (stop_above && tie_key(d) > *stop_above) return d;  // it already loses
      }
      ++slot;
    }
  }
  return d;
}

LeaderChoice select_leader(const std::vector<Member>& team, const Vec2& c_T, double r_sc,
                           double k_as, std::optional<int> current) {
  const std::optional<std::size_t> cur = current ? index_of(team, *current) : std::nullopt;
  const std::size_t cur_index = cur.value_or(team.size());  // team.size(): none
  const PolarIndex polar(team, c_T);
  std::vector<std::size_t> pool = polar.candidates();
  const bool from_candidates = !pool.empty();
  if (!from_candidates) {
    if (cur) return {*cur, false, polar.d_lm(*cur, r_sc) * k_as};     // step4_3: unchanged
    for (std::size_t i = 0; i < team.size(); ++i) pool.push_back(i);  // A5b / A5c
  }
  // The winner is the least (tie_key(score), id, position in pool), whatever the order the
  // pool is scored in: the current leader first (with its k_as bonus it is the likely
  // winner), then the others, each abandoned once its partial d_lm rounds above the best.
  LeaderChoice best;
  long long best_key = 0;
  bool have = false;
  auto consider = [&](std::size_t c, double score) {
    const long long key = tie_key(score);
    if (!have || key < best_key ||
        (key == best_key && (team[c].id < team[best.leader].id ||
                             (team[c].id == team[best.leader].id && c < best.leader)))) {
      best = {c, from_candidates, score};
      best_key = key;
      have = true;
    }
  };
  if (std::binary_search(pool.begin(), pool.end(), cur_index))
    consider(cur_index, polar.d_lm(cur_index, r_sc) * k_as);  // step4_2: hysteresis
  for (const std::size_t c : pool) {
    if (c == cur_index) continue;
    consider(c, polar.d_lm(c, r_sc, have ? std::optional<long long>(best_key) : std::nullopt));
  }
  return best;
}

}  // namespace hunt::bcsla
