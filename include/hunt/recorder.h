// What a recorder sees each tick (the trace writer, frame sinks, a user's own logger): the
// world, the state after the tick, and what was decided in it.
#pragma once

#include <vector>

#include "hunt/decision.h"
#include "hunt/sim_state.h"
#include "hunt/world_spec.h"

namespace hunt {

// What one tick decided, for recorders and frame sinks. Pointers are valid during the
// record() call only. At step 0 (the initial state) there are no decisions.
struct TickRecord {
  const TeamDecision* team = nullptr;
  const EvaderDecision* evader = nullptr;
  std::vector<const AgentDecision*> robot;  // indexed like SimState::agents (robots); null if none
};

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) = 0;
};

}  // namespace hunt
