// A team strategy written in Python with a global view: any object with decide(view). Each
// tick it gets a hunt.TeamView (python/src/views.h) and returns a hunt.TeamDecision or an n×2
// array of ideal positions (python/src/decisions.h), which the engine moves the robots toward
// through direction optimization exactly as for the C++ strategies. The object's optional
// methods answer hunt::Team's questions (python/src/team_hooks.h); snapshot()/restore(), or a
// picklable object, let an episode it drives be snapshotted (python/src/strategy_copy.h).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "python/src/team_hooks.h"

namespace hunt::python {

class PythonTeam final : public PythonTeamBase<TeamStrategy> {
 public:
  // With the GIL held. `who` names it in messages; `state`: its robots' state name when a
  // decision names none; `world`: the hunt.World its views carry.
  PythonTeam(pybind11::object strategy, std::string who, std::string state, pybind11::object world);
  // Called with or without the GIL (a batch's worker threads): it takes it while Python runs.
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;
  std::optional<SummaryBlock> summary_block() const override;
  std::unique_ptr<Team> clone() const override;

 private:
  PyRef world_;
};

}  // namespace hunt::python
