// The compiled half of hunt.VectorEnv (python/hunt/env_vector.py): K episodes of one
// environment setup (python/src/env_episode.h) stepped together in C++, spread over a pool of
// threads with the GIL released, answering in numpy arrays (K, agents, ...). Each episode is
// independent and deterministic, so the results do not depend on the number of threads.
//
// Autoreset (Gymnasium 1.x): an episode is over when none of its learners is left. With
// next-step autoreset the step after that resets it (zero rewards, no termination); with
// same-step autoreset it is reset at once and what it ended with is returned as final_*.
// The seeds of those resets come from the caller (next_seeds), one per episode.
#pragma once

#include <pybind11/pybind11.h>

namespace hunt::python {

void bind_vector_env(pybind11::module_& m);

}  // namespace hunt::python
