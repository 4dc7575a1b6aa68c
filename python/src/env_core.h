// The compiled half of hunt.ParallelEnv (python/hunt/env.py): an environment's setup
// (`_hunt.EnvSetup`, python/src/env_setup.h) and one episode stepped from a dict of actions
// (`_hunt.EnvCore`, python/src/env_episode.h), answering with PettingZoo's five dicts.
#pragma once

#include <pybind11/pybind11.h>

namespace hunt::python {

void bind_env(pybind11::module_& m);

}  // namespace hunt::python
