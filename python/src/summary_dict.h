// summary.json's text as a Python dict (json.loads: the same values the file holds).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace hunt::python {

inline pybind11::dict summary_dict(const std::string& json_text) {
  return pybind11::module_::import("json").attr("loads")(json_text);
}

}  // namespace hunt::python
