#include "strategies/lilcs/neighbourhood.h"

#include <stdexcept>

namespace hunt::lilcs {

Neighbourhood make_neighbourhood(const Vec2& self, const Vec2& evader,
                                 const std::vector<Neighbour>& seen, double s_max) {
  Neighbourhood n;
  n.self = self;
  n.evader = evader;
  for (const Neighbour& r : seen)
    if ((r.p - evader).norm() <= s_max) n.gamma.push_back(r);
  return n;
}

Neighbourhood make_neighbourhood(const LocalView& view, double s_max) {
  if (!view.evader) throw std::logic_error("make_neighbourhood: the evader is not seen");
  std::vector<Neighbour> seen;
  seen.reserve(view.robots.size());
  for (const LocalSeen& r : view.robots) seen.push_back({r.id, r.p});
  // In Σ_i the robot itself is the pole.
  return make_neighbourhood(Vec2::Zero(), view.evader->p, seen, s_max);
}

}  // namespace hunt::lilcs
