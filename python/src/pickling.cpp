#include "python/src/pickling.h"

#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "io/world_writer.h"
#include "hunt/registry.h"
#include "hunt/world_loader.h"
#include "python/src/python_team.h"
#include "python/src/simulation.h"
#include "python/src/world_handle.h"
#include "engine/episode_parts.h"
#include "engine/narrated_episode.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

// The world a handle stands for, as text the loader reads back unchanged.
std::string world_text(const WorldHandle& w) {
  return world_to_yaml(w.tmpl ? w.tmpl->base() : *w.base, &strategy_catalog());
}

WorldHandle world_from_text(const std::string& text, const std::string& source,
                            const std::string& path, const std::vector<std::string>& overrides) {
  WorldTemplate t = WorldTemplate::from_text(text, source, {}, strategy_catalog());
  WorldHandle w;
  w.path = path;
  w.overrides = overrides;
  w.base = std::make_shared<const WorldSpec>(t.randomized() ? t.draw(t.base().seed) : t.base());
  check_world_narrative(*w.base);
  if (t.randomized()) w.tmpl = std::move(t);
  return w;
}

PySnapshot snapshot_from_text(const std::string& text, int tick, bool started) {
  const WorldSpec spec = load_world_text(text, "<snapshot>", {}, strategy_catalog());
  PySnapshot s;
  Episode e(spec);
  e.set_recorder(&s.last);
  if (started) e.step(tick);
  s.episode = e.snapshot();
  s.tick = e.state().tick;
  if (s.tick != tick)
    throw py::value_error("Snapshot: the world's episode ends before tick " + std::to_string(tick));
  return s;
}

}  // namespace

void bind_pickling(py::module_& m) {
  m.def("_world_from_state", &world_from_text, py::arg("text"), py::arg("source"), py::arg("path"),
        py::arg("overrides"));
  m.def("_snapshot_from_state", &snapshot_from_text, py::arg("text"), py::arg("tick"),
        py::arg("started"));

  py::object world = m.attr("World");
  world.attr("__reduce__") = py::cpp_function(
      [](const WorldHandle& w) {
        return py::make_tuple(py::module_::import("hunt.pickling").attr("world"),
                              py::make_tuple(world_text(w), w.base->source, w.path, w.overrides));
      },
      py::is_method(world), "pickles the world as its resolved YAML, path and overrides");

  py::object snapshot = m.attr("Snapshot");
  snapshot.attr("__reduce__") = py::cpp_function(
      [](const PySnapshot& s) {
        const SnapshotOrigin o = snapshot_origin(*s.episode);
        if (dynamic_cast<const PythonTeam*>(o.team))
          throw py::type_error(
              "a snapshot of a simulation with a Python team cannot be pickled: "
              "the team's memory is a Python object");
        return py::make_tuple(py::module_::import("hunt.pickling").attr("snapshot"),
                              py::make_tuple(world_to_yaml(*o.world), o.tick, o.started));
      },
      py::is_method(snapshot),
      "pickles the snapshot as its episode's world and tick (rebuilt by replaying it)");
}

}  // namespace hunt::python
