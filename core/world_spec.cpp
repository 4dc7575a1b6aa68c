#include "core/world_spec.h"

namespace hunt {

const char* to_string(Role r) { return r == Role::Robot ? "robot" : "evader"; }

const char* to_string(Kinematics k) {
  switch (k) {
    case Kinematics::Step: return "step";
    case Kinematics::Omni: return "omni";
    case Kinematics::Differential: return "differential";
  }
  return "?";
}

}  // namespace hunt

namespace hunt {
const char* to_string(SensorModel m) { return m == SensorModel::Exact ? "exact" : "rays"; }
}  // namespace hunt
