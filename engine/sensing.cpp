#include "hunt/sensing.h"

namespace hunt {

const char* to_string(HitKind k) {
  switch (k) {
    case HitKind::None:
      return "none";
    case HitKind::Robot:
      return "robot";
    case HitKind::Evader:
      return "evader";
    case HitKind::Obstacle:
      return "obstacle";
    case HitKind::Wall:
      return "wall";
  }
  return "?";
}

SectorScan empty_scan(double range) {
  SectorScan s;
  s.range = range;
  for (auto& r : s.sectors) r.distance = range;
  return s;
}

}  // namespace hunt
