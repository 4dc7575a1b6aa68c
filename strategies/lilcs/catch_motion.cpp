#include "strategies/lilcs/catch_motion.h"

namespace hunt::lilcs {

IdealPosition catch_position(const Neighbourhood& n, const Zones& zones) {
  if (n.gamma.empty()) {
    IdealPosition out;
    out.p = n.evader;  // direction optimization stops it at D_safe from the evader's surface
    return out;
  }
  if (n.gamma.size() == 1) return cooperative_position(n, zones.r_c);
  IdealPosition out;
  out.p = n.evader + zones.r_c * (n.self - n.evader).normalized();
  return out;
}

}  // namespace hunt::lilcs
