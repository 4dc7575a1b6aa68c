#include "python/src/strategy_kinds.h"

#include "python/src/python_evader.h"
#include "python/src/python_local_team.h"
#include "python/src/python_team.h"

namespace hunt::python {

std::string StrategyKinds::describe() const {
  const char* t = team == TeamKind::PythonGlobal  ? "a Python team (decide)"
                  : team == TeamKind::PythonLocal ? "a Python team of per-robot controllers"
                                                  : "the world's own team strategy";
  return std::string(t) + " and " +
         (python_evader ? "a Python evader" : "the world's own evader strategy");
}

StrategyKinds strategy_kinds(const Team* team, const EvaderStrategy* evader) {
  StrategyKinds k;
  if (dynamic_cast<const PythonTeam*>(team))
    k.team = StrategyKinds::TeamKind::PythonGlobal;
  else if (dynamic_cast<const PythonLocalTeam*>(team))
    k.team = StrategyKinds::TeamKind::PythonLocal;
  k.python_evader = dynamic_cast<const PythonEvader*>(evader) != nullptr;
  return k;
}

}  // namespace hunt::python
