#include "strategies/lilcs/pursue.h"

#include <algorithm>
#include <limits>

namespace hunt::lilcs {

double cooperation_angle(int n_gamma) { return kTwoPi / std::max(3, n_gamma + 1); }

int rotation_sign(const Vec2& evader, const Vec2& r_min, const Vec2& self) {
  return cross(r_min - evader, self - evader) < 0.0 ? -1 : 1;
}

IdealPosition cooperative_position(const Neighbourhood& n, double d_ie) {
  IdealPosition out;
  const Vec2 own = n.self - n.evader;
  // Step 4 unless a neighbour is close enough in angle to cooperate with.
  out.p = n.evader + d_ie * own.normalized();
  if (n.gamma.empty()) return out;
  const Neighbour* r_min = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Neighbour& r : n.gamma) {
    const double a = angle_between(own, r.p - n.evader);
    if (a < best) {  // the first of equal angles wins
      best = a;
      r_min = &r;
    }
  }
  out.phi_min = best;
  const double sigma = cooperation_angle(n.n_gamma());
  if (best >= sigma) return out;
  const double a =
      angle_of(r_min->p - n.evader) + rotation_sign(n.evader, r_min->p, n.self) * sigma;
  out.p = n.evader + d_ie * unit(a);
  out.partner = r_min->id;
  return out;
}

IdealPosition pursue_position(const Neighbourhood& n, const Zones& zones) {
  return cooperative_position(n, zones.approach_distance(n.d_ce()));
}

}  // namespace hunt::lilcs
