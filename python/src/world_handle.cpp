#include "python/src/world_handle.h"

#include <pybind11/stl.h>

#include "hunt/registry.h"
#include "hunt/world.h"

namespace py = pybind11;

namespace hunt::python {

WorldHandle WorldHandle::load(const std::string& path, const std::vector<std::string>& overrides) {
  WorldHandle w;
  w.path = path;
  w.overrides = overrides;
  w.base = std::make_shared<const WorldSpec>(load_world(path, overrides));
  // load_world draws a randomized world for its own seed; the template draws the others.
  WorldTemplate t = WorldTemplate::from_file(path, overrides, strategy_catalog());
  if (t.randomized()) w.tmpl = std::move(t);
  return w;
}

WorldHandle WorldHandle::of(const WorldSpec& spec) {
  WorldHandle w;
  w.path = spec.source;
  w.base = std::make_shared<const WorldSpec>(spec);
  return w;
}

std::shared_ptr<const WorldSpec> WorldHandle::spec_for(std::optional<uint64_t> seed) const {
  if (tmpl) return std::make_shared<const WorldSpec>(tmpl->draw(seed ? *seed : base->seed));
  if (!seed || *seed == base->seed) return base;
  auto s = std::make_shared<WorldSpec>(*base);
  s->seed = *seed;
  return s;
}

namespace {

py::tuple xy(const Vec2& p) { return py::make_tuple(p.x(), p.y()); }

// Parameters in the kinds their strategy declares (bool, int, float), as summary.json has them.
py::dict params_dict(const StrategySpec& s, StrategyInfo::Kind kind) {
  const StrategyInfo* info = strategy_catalog().find(kind, s.name);
  py::dict d;
  for (const auto& [k, v] : s.params) {
    const ParamInfo* p = info ? info->param(k) : nullptr;
    if (p && p->type == ParamInfo::Type::Bool)
      d[py::str(k)] = py::bool_(v != 0.0);
    else if (p && p->type == ParamInfo::Type::Integer)
      d[py::str(k)] = py::int_(static_cast<long long>(v));
    else
      d[py::str(k)] = py::float_(v);
  }
  return d;
}

py::dict agent_dict(const AgentSpec& a) {
  py::dict d;
  d["id"] = a.id;
  d["position"] = xy(a.pose.p);
  d["heading"] = a.pose.heading;
  d["radius"] = a.radius;
  d["max_step"] = a.max_step;
  d["sensing_range"] = a.sensing_range;
  d["kinematics"] = to_string(a.kinematics);
  d["v_max"] = a.v_max;
  d["b"] = a.b;
  d["fail_at"] = a.fail_at ? py::object(py::int_(*a.fail_at)) : py::object(py::none());
  return d;
}

py::dict obstacle_dict(const Obstacle& o) {
  py::dict d;
  py::list pts;
  for (const auto& p : o.points) pts.append(xy(p));
  switch (o.kind) {
    case Obstacle::Kind::Circle:
      d["kind"] = "circle";
      d["center"] = xy(o.center);
      d["radius"] = o.radius;
      break;
    case Obstacle::Kind::Box:
      d["kind"] = "box";
      d["center"] = xy(o.center);
      d["size"] = xy(o.size);
      d["angle"] = o.angle;
      d["points"] = pts;
      break;
    case Obstacle::Kind::Polygon:
      d["kind"] = "polygon";
      d["points"] = pts;
      break;
  }
  return d;
}

}  // namespace

void bind_world(py::module_& m) {
  using W = WorldHandle;
  py::class_<W>(m, "World", "A loaded world file with its overrides (hunt.load_world).")
      .def_property_readonly("path", [](const W& w) { return w.path; })
      .def_property_readonly("overrides", [](const W& w) { return w.overrides; })
      .def_property_readonly("name", [](const W& w) { return w.base->name; })
      .def_property_readonly("seed", [](const W& w) { return w.base->seed; })
      .def_property_readonly("max_steps", [](const W& w) { return w.base->max_steps; })
      .def_property_readonly("dt", [](const W& w) { return w.base->dt; })
      .def_property_readonly("robot_ids",
                             [](const W& w) {
                               std::vector<int> ids;
                               for (const auto& r : w.base->robots) ids.push_back(r.id);
                               return ids;
                             })
      .def_property_readonly(
          "bounds",
          [](const W& w) -> py::object {
            if (!w.base->bounds) return py::none();
            const Bounds& b = *w.base->bounds;
            return py::make_tuple(b.xmin, b.ymin, b.xmax, b.ymax);
          },
          "(xmin, ymin, xmax, ymax), or None for an unbounded world")
      .def_property_readonly(
          "obstacles",
          [](const W& w) {
            py::list l;
            for (const auto& o : w.base->obstacles) l.append(obstacle_dict(o));
            return l;
          },
          "dicts: kind (circle, box, polygon), center, radius, size, angle (radians), points "
          "(anticlockwise; a box's corners too)")
      .def_property_readonly(
          "robots",
          [](const W& w) {
            py::list l;
            for (const auto& a : w.base->robots) l.append(agent_dict(a));
            return l;
          },
          "the robots as the file gives them, in file order (initial poses: headings in "
          "radians)")
      .def_property_readonly(
          "evader", [](const W& w) { return agent_dict(w.base->evader); }, "the evader, likewise")
      .def_property_readonly("team_strategy", [](const W& w) { return w.base->team.name; })
      .def_property_readonly(
          "team_params",
          [](const W& w) { return params_dict(w.base->team, StrategyInfo::Kind::Team); },
          "the team strategy's parameters, every default filled in, in their declared kinds")
      .def_property_readonly("evader_strategy",
                             [](const W& w) { return w.base->evader_strategy.name; })
      .def_property_readonly("evader_params",
                             [](const W& w) {
                               return params_dict(w.base->evader_strategy,
                                                  StrategyInfo::Kind::Evader);
                             })
      // A world never changes: a strategy holding one is copied (snapshots) without copying it.
      .def("__copy__", [](const W& w) { return w; })
      .def(
          "__deepcopy__", [](const W& w, py::object) { return w; }, py::arg("memo"))
      .def("__repr__", [](const W& w) { return "<hunt.World '" + w.base->name + "'>"; });
  m.def("_load_world", &W::load, py::arg("path"), py::arg("overrides"));
}

}  // namespace hunt::python
