#include "strategies/bcsla/leader_selection.h"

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

bool is_candidate(const std::vector<Member>& team, std::size_t i, const Vec2& c_T) {
  const int lo = (static_cast<int>(team.size()) - 1) / 2;  // int((N−1)/2)
  const int hi = lo + 1;
  const SideCounts s = side_counts(team, i, c_T);
  return s.n_rl >= lo && s.n_rl <= hi && s.n_rr >= lo && s.n_rr <= hi;
}

std::vector<std::size_t> candidates(const std::vector<Member>& team, const Vec2& c_T) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < team.size(); ++i)
    if (is_candidate(team, i, c_T)) out.push_back(i);
  return out;
}

double d_lm(const std::vector<Member>& team, std::size_t c, const Vec2& c_T, double r_sc) {
  return max_displacement(team, angular_matching(team, c, c_T, r_sc));
}

LeaderChoice select_leader(const std::vector<Member>& team, const Vec2& c_T, double r_sc,
                           double k_as, std::optional<int> current) {
  const std::optional<std::size_t> cur = current ? index_of(team, *current) : std::nullopt;
  const std::size_t cur_index = cur.value_or(team.size());  // team.size(): none
  std::vector<std::size_t> pool = candidates(team, c_T);
  const bool from_candidates = !pool.empty();
  if (!from_candidates) {
    if (cur) return {*cur, false, d_lm(team, *cur, c_T, r_sc) * k_as};  // step4_3: unchanged
    for (std::size_t i = 0; i < team.size(); ++i) pool.push_back(i);     // A5b / A5c
  }
  LeaderChoice best;
  bool have = false;
  for (std::size_t c : pool) {
    double score = d_lm(team, c, c_T, r_sc);
    if (c == cur_index) score *= k_as;  // step4_2: hysteresis for the current leader
    const long long key = tie_key(score), best_key = tie_key(best.score);
    if (!have || key < best_key || (key == best_key && team[c].id < team[best.leader].id)) {
      best = {c, from_candidates, score};
      have = true;
    }
  }
  return best;
}

}  // namespace hunt::bcsla
