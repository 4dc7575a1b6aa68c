#include "python/src/python_team.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace hunt::python {

PythonTeam::PythonTeam(pybind11::object strategy, std::string state)
    : strategy_(std::make_unique<pybind11::object>(std::move(strategy))), state_(std::move(state)) {
  if (!pybind11::hasattr(*strategy_, "decide"))
    throw pybind11::type_error("a team strategy needs a decide(view) method");
}

PythonTeam::~PythonTeam() {
  pybind11::gil_scoped_acquire gil;
  strategy_.reset();
}

TeamDecision PythonTeam::decide(const TeamView& view, RngStreams& /*rng*/) {
  pybind11::gil_scoped_acquire gil;
  const auto n = static_cast<py::ssize_t>(view.robots.size());
  PyTeamView v;
  py::array_t<int64_t> ids(n);
  py::array_t<double> positions({n, py::ssize_t{2}});
  py::array_t<double> headings(n);
  {
    auto id = ids.mutable_unchecked<1>();
    auto p = positions.mutable_unchecked<2>();
    auto h = headings.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const RobotObs& r = view.robots[i];
      id(i) = r.id;
      p(i, 0) = r.pose.p.x();
      p(i, 1) = r.pose.p.y();
      h(i) = r.pose.heading;
    }
  }
  v.ids = std::move(ids);
  v.positions = std::move(positions);
  v.headings = std::move(headings);
  v.evader =
      view.evader ? py::object(py::make_tuple(view.evader->x(), view.evader->y())) : py::none();
  v.step = view.tick;

  const py::object out = strategy_->attr("decide")(v);
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
  if (!a || a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 2)
    throw py::value_error("decide(view) must return an array of shape (" + std::to_string(n) +
                          ", 2): one ideal position per robot of the view");
  const auto r = a.unchecked<2>();
  TeamDecision d;
  d.robots.reserve(view.robots.size());
  for (py::ssize_t i = 0; i < n; ++i) {
    AgentDecision ad;
    ad.id = view.robots[i].id;
    ad.state = state_;
    if (std::isinf(r(i, 0)) || std::isinf(r(i, 1)))
      throw py::value_error("decide(view): row " + std::to_string(i) + " (robot " +
                            std::to_string(ad.id) +
                            ") is infinite: give a position, or NaN to stay");
    if (std::isnan(r(i, 0)) || std::isnan(r(i, 1))) {
      ad.command = Command::stay();
    } else {
      const Vec2 p(r(i, 0), r(i, 1));
      ad.command = Command::position(p);
      ad.ideal = p;
    }
    d.robots.push_back(std::move(ad));
  }
  return d;
}

void bind_python_team(pybind11::module_& m) {
  py::class_<PyTeamView>(m, "TeamView", "What a Python team strategy sees of one tick.")
      .def_readonly("ids", &PyTeamView::ids,
                    "robot ids (int64, n): the normal robots, in file order")
      .def_readonly("positions", &PyTeamView::positions,
                    "their positions (float64, n×2), world frame")
      .def_readonly("headings", &PyTeamView::headings, "their headings (float64, n), radians")
      .def_readonly("evader", &PyTeamView::evader,
                    "the evader's (x, y) when a robot sees it, else None")
      .def_readonly("step", &PyTeamView::step, "the tick being decided (1-based)");
}

}  // namespace hunt::python
