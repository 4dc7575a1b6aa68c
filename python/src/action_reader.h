// Reading one agent's action from Python: a numpy array of shape (2,) of a real dtype (float,
// int, uint), or a tuple or list of two real numbers. Anything else — a scalar, another shape,
// booleans, complex numbers, strings, None — is refused with the reason, never guessed at
// (a scalar is not spread over both numbers).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace hunt::python {

// The two numbers of `value`, or false with `why` set. Non-finite numbers are read as they
// are (the episode refuses them).
bool read_action(pybind11::handle value, double out[2], std::string& why);

}  // namespace hunt::python
