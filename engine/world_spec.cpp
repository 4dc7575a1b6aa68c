#include "hunt/world_spec.h"

#include "engine/text_rules.h"
#include "hunt/limits.h"

namespace hunt {

const char* to_string(Role r) { return r == Role::Robot ? "robot" : "evader"; }

const char* to_string(Kinematics k) {
  switch (k) {
    case Kinematics::Step:
      return "step";
    case Kinematics::Omni:
      return "omni";
    case Kinematics::Differential:
      return "differential";
  }
  return "?";
}

}  // namespace hunt

namespace hunt {
const char* to_string(SensorModel m) { return m == SensorModel::Exact ? "exact" : "rays"; }
}  // namespace hunt

namespace hunt {

std::string name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > limits::kMaxNameBytes)
    return "is " + std::to_string(name.size()) + " bytes, over the " +
           std::to_string(limits::kMaxNameBytes) + "-byte limit for a name (kMaxNameBytes)";
  if (name == "." || name == "..")
    return "'" + name + "' is not a name (a name is one folder of the output path)";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '/' || c == '\\')
      return "must not contain '" + std::string(1, ch) +
             "' (a name is one folder of the output path, not a path)";
    if (c < 0x20 || c == 0x7F) return "must not contain control characters or NUL";
  }
  // Bytes that are not UTF-8 (YAML's \N, \_) or a U+0080-U+009F control: a folder no tool shows.
  return text_problem(name, false);
}

}  // namespace hunt
