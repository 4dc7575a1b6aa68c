#include "hunt/decision.h"

namespace hunt {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Running:
      return "running";
    case Outcome::Captured:
      return "captured";
    case Outcome::Timeout:
      return "timeout";
    case Outcome::GoalReached:
      return "goal_reached";
    case Outcome::Escaped:
      return "escaped";
  }
  return "?";
}

}  // namespace hunt
