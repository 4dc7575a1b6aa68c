#include "python/src/strategy_copy.h"

namespace py = pybind11;

namespace hunt::python {

py::object copy_strategy_object(const py::object& obj, const std::string& what) {
  const py::module_ copy = py::module_::import("copy");
  if (py::hasattr(obj, "snapshot") && py::hasattr(obj, "restore")) {
    // The state first: a snapshot() that raises is the strategy's own error.
    py::object state = obj.attr("snapshot")();
    py::object c = copy.attr("copy")(obj);
    c.attr("restore")(state);
    return c;
  }
  try {
    return copy.attr("deepcopy")(obj);
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_AttributeError) &&
        !py::isinstance(e.value(), py::module_::import("pickle").attr("PicklingError")))
      throw;
    throw py::type_error(what +
                         " cannot be snapshotted: give it snapshot() and restore(state) "
                         "methods, or make it picklable (copy.deepcopy failed: " +
                         std::string(py::str(e.value())) + ")");
  }
}

}  // namespace hunt::python
