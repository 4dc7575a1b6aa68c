// What drives an episode stepped from Python: the world's own team strategy or a Python one
// (one decide() for all robots, or a controller per robot: make_controller), and the world's
// own evader or a Python one. A snapshot restores only into an episode driven by the same
// kinds (hunt.Episode.restore): across kinds it would swap in strategies of another kind.
#pragma once

#include <string>

#include "hunt/strategy.h"

namespace hunt::python {

struct StrategyKinds {
  enum class TeamKind { World, PythonGlobal, PythonLocal };
  TeamKind team = TeamKind::World;
  bool python_evader = false;
  bool operator==(const StrategyKinds&) const = default;
  // "a Python team (decide) and the world's own evader strategy", for messages.
  std::string describe() const;
};

StrategyKinds strategy_kinds(const Team* team, const EvaderStrategy* evader);

}  // namespace hunt::python
