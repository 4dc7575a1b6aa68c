// Labels such as (A3) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/angular_matching.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hunt::bcsla {

std::optional<std::size_t> index_of(const std::vector<Member>& team, int id) {
  for (std::size_t k = 0; k < team.size(); ++k)
    if (team[k].id == id) return k;
  return std::nullopt;
}

long long tie_key(double v) { return std::llround(v / kTieResolution); }

double polar_angle(const Vec2& pole, double axis, const Vec2& p) {
  return wrap_2pi(angle_of(p - pole) - axis);
}

Matching angular_matching(const std::vector<Member>& team, std::size_t leader, const Vec2& c_T,
                          double r_sc) {
  const std::size_t n = team.size();
  const double psi = angle_of(team[leader].p - c_T);  // step1_1: axis of Σ_ci
  std::vector<long long> phi(n);                      // step1_2: φ_m ∈ [0, 2π), rounded
  for (std::size_t m = 0; m < n; ++m)
    phi[m] = m == leader ? 0 : tie_key(polar_angle(c_T, psi, team[m].p));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // step1_4: larger φ_m takes larger φ_n; the leader first (n = 0), ties by id (A3).
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if ((a == leader) != (b == leader)) return a == leader;
    if (phi[a] != phi[b]) return phi[a] < phi[b];
    return team[a].id < team[b].id;
  });
  Matching out;
  out.ideal.assign(n, c_T);
  out.slot.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const double phi_n = kTwoPi * static_cast<double>(k) / static_cast<double>(n);  // step1_3
    out.slot[order[k]] = static_cast<int>(k);
    out.ideal[order[k]] = c_T + r_sc * unit(psi + phi_n);
  }
  return out;
}

double max_displacement(const std::vector<Member>& team, const Matching& m) {
  double d = 0.0;
  for (std::size_t k = 0; k < team.size(); ++k) d = std::max(d, (m.ideal[k] - team[k].p).norm());
  return d;
}

}  // namespace hunt::bcsla
