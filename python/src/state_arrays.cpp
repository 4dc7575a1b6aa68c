#include "python/src/state_arrays.h"

namespace py = pybind11;

namespace hunt::python {

py::array_t<double> positions_array(const SimState& s) {
  const auto n = static_cast<py::ssize_t>(s.agents.size());
  py::array_t<double> a({n, py::ssize_t{2}});
  auto r = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    r(i, 0) = s.agents[i].pose.p.x();
    r(i, 1) = s.agents[i].pose.p.y();
  }
  return a;
}

py::array_t<double> headings_array(const SimState& s) {
  const auto n = static_cast<py::ssize_t>(s.agents.size());
  py::array_t<double> a(n);
  auto r = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) r(i) = s.agents[i].pose.heading;
  return a;
}

}  // namespace hunt::python
