#include "python/src/action_evader.h"

#include "python/src/action_team.h"

namespace hunt::python {

EvaderDecision ActionEvader::decide(const EvaderView& /*view*/, Rng& /*rng*/) {
  EvaderDecision d;
  d.command = command_;
  d.state = kActionState;
  return d;
}

}  // namespace hunt::python
