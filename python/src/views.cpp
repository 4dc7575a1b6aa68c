#include "python/src/views.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

namespace py = pybind11;

namespace hunt::python {

namespace {

using Doubles = py::array_t<double>;
using Ints = py::array_t<int64_t>;

// A scan's nine readings as three arrays: distances, what each sector hit ("none", "robot",
// "evader", "obstacle", "wall": numpy strings) and its id (-1 for none).
struct ScanArrays {
  Doubles distance;
  py::object what;
  Ints id;
};

ScanArrays scan_arrays(const std::vector<const SectorScan*>& scans, bool one) {
  const auto n = static_cast<py::ssize_t>(scans.size());
  ScanArrays a;
  const std::vector<py::ssize_t> shape =
      one ? std::vector<py::ssize_t>{kSectors} : std::vector<py::ssize_t>{n, kSectors};
  a.distance = Doubles(shape);
  a.id = Ints(shape);
  double* d = a.distance.mutable_data();
  int64_t* id = a.id.mutable_data();
  py::list what;
  for (py::ssize_t i = 0; i < n; ++i) {
    py::list row;
    for (int t = 0; t < kSectors; ++t) {
      const SectorReading& r = scans[i]->sectors[t];
      d[i * kSectors + t] = r.distance;
      id[i * kSectors + t] = r.what == HitKind::None ? -1 : r.id;
      row.append(py::str(to_string(r.what)));
    }
    what.append(row);
  }
  // "<U8": the longest word, "obstacle"; reshaped so that no robots still give (0, 9).
  const py::object np = py::module_::import("numpy");
  a.what = np.attr("array")(what, "<U8").attr("reshape")(py::cast(shape));
  return a;
}

Doubles doubles(const std::vector<double>& v) {
  Doubles a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

Ints ints(const std::vector<int>& v) {
  Ints a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Points as k×2.
Doubles points(const std::vector<Vec2>& v) {
  Doubles a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  double* p = a.mutable_data();
  for (size_t i = 0; i < v.size(); ++i) {
    p[2 * i] = v[i].x();
    p[2 * i + 1] = v[i].y();
  }
  return a;
}

py::object pair_or_none(const std::optional<Vec2>& p) {
  return p ? py::object(py::make_tuple(p->x(), p->y())) : py::object(py::none());
}

void require(const void* rng) {
  if (!rng)
    throw py::value_error("a view's random streams can be drawn from only while its decide() runs");
}

Rng& team_stream(const PyTeamView& v, int id) {
  require(v.rng);
  const auto ids = v.ids.cast<Ints>().unchecked<1>();
  for (py::ssize_t i = 0; i < ids.shape(0); ++i)
    if (ids(i) == id) return v.rng->robot(id);
  throw py::value_error("random(" + std::to_string(id) +
                        "): not a robot of the view (its ids are view.ids)");
}

}  // namespace

py::object team_view(const TeamView& v, RngStreams& rng, const py::object& world,
                     PyTeamView** out) {
  PyTeamView t;
  t.tick = v.tick;
  t.dt = v.dt;
  const size_t n = v.robots.size();
  std::vector<int> ids;
  std::vector<Vec2> positions;
  std::vector<double> headings, radius, max_step, range, v_max, b;
  std::vector<const SectorScan*> scans;
  py::array_t<bool> sees(static_cast<py::ssize_t>(n));
  py::list sees_robots, kinematics;
  for (size_t i = 0; i < n; ++i) {
    const RobotObs& r = v.robots[i];
    ids.push_back(r.id);
    positions.push_back(r.pose.p);
    headings.push_back(r.pose.heading);
    radius.push_back(r.radius);
    max_step.push_back(r.max_step);
    range.push_back(r.sensing_range);
    v_max.push_back(r.v_max);
    b.push_back(r.b);
    scans.push_back(&r.scan);
    sees.mutable_data()[i] = r.sees_evader;
    sees_robots.append(py::cast(r.sees_robots));
    kinematics.append(py::str(to_string(r.kinematics)));
  }
  t.ids = ints(ids);
  t.positions = points(positions);
  t.headings = doubles(headings);
  ScanArrays s = scan_arrays(scans, false);
  t.scans = std::move(s.distance);
  t.scan_what = std::move(s.what);
  t.scan_ids = std::move(s.id);
  t.sees_evader = std::move(sees);
  t.sees_robots = std::move(sees_robots);
  t.radius = doubles(radius);
  t.max_step = doubles(max_step);
  t.sensing_range = doubles(range);
  t.v_max = doubles(v_max);
  t.b = doubles(b);
  t.kinematics = std::move(kinematics);
  t.failed = ints(v.failed);
  t.evader = pair_or_none(v.evader);
  t.evader_velocity = v.evader ? pair_or_none(v.evader_velocity) : py::object(py::none());
  t.evader_seen_by = ints(v.evader_seen_by);
  t.evader_heading = v.evader_heading;
  t.evader_radius = v.evader_body.radius;
  t.evader_v_max = v.evader_v_max;
  t.world = world;
  t.rng = &rng;
  py::object o = py::cast(std::move(t));
  *out = &o.cast<PyTeamView&>();
  return o;
}

py::object local_view(const LocalView& v, Rng& rng, PyLocalView** out) {
  PyLocalView l;
  l.tick = v.tick;
  l.dt = v.dt;
  l.self = v.self;
  ScanArrays s = scan_arrays({&v.scan}, true);
  l.scan = std::move(s.distance);
  l.scan_what = std::move(s.what);
  l.scan_ids = std::move(s.id);
  std::vector<int> ids;
  std::vector<Vec2> p;
  std::vector<double> h;
  for (const LocalSeen& r : v.robots) {
    ids.push_back(r.id);
    p.push_back(r.p);
    h.push_back(r.heading);
  }
  l.robot_ids = ints(ids);
  l.robot_positions = points(p);
  l.robot_headings = doubles(h);
  l.evader = v.evader ? pair_or_none(v.evader->p) : py::object(py::none());
  l.evader_heading = v.evader ? v.evader->heading : 0.0;
  l.radius = v.radius;
  l.max_step = v.max_step;
  l.sensing_range = v.sensing_range;
  l.last_beta = v.last_beta;
  l.last_step = v.last_step;
  l.rng = &rng;
  py::object o = py::cast(std::move(l));
  *out = &o.cast<PyLocalView&>();
  return o;
}

py::object evader_view(const EvaderView& v, Rng* rng, const py::object& world, PyEvaderView** out) {
  PyEvaderView e;
  e.tick = v.tick;
  e.dt = v.dt;
  e.position = py::make_tuple(v.pose.p.x(), v.pose.p.y());
  e.heading = v.pose.heading;
  ScanArrays s = scan_arrays({&v.scan}, true);
  e.scan = std::move(s.distance);
  e.scan_what = std::move(s.what);
  e.scan_ids = std::move(s.id);
  e.radius = v.radius;
  e.max_step = v.max_step;
  e.sensing_range = v.sensing_range;
  e.v_max = v.v_max;
  e.kinematics = to_string(v.kinematics);
  std::vector<int> ids;
  std::vector<Vec2> p;
  std::vector<double> h, radius, v_max, b;
  py::list kinematics;
  for (const auto& r : v.robots) {
    ids.push_back(r.id);
    p.push_back(r.pose.p);
    h.push_back(r.pose.heading);
    radius.push_back(r.radius);
    v_max.push_back(r.v_max);
    b.push_back(r.b);
    kinematics.append(py::str(to_string(r.kinematics)));
  }
  e.robot_ids = ints(ids);
  e.robot_positions = points(p);
  e.robot_headings = doubles(h);
  e.robot_radius = doubles(radius);
  e.robot_v_max = doubles(v_max);
  e.robot_b = doubles(b);
  e.robot_kinematics = std::move(kinematics);
  e.world = world;
  e.rng = rng;
  py::object o = py::cast(std::move(e));
  *out = &o.cast<PyEvaderView&>();
  return o;
}

void bind_views(py::module_& m) {
  using T = PyTeamView;
  py::class_<T>(m, "TeamView",
                "What a team strategy sees of one tick: the shared view in the world frame.")
      .def_readonly("tick", &T::tick, "the tick being decided (1-based)")
      .def_readonly("dt", &T::dt, "seconds per tick")
      .def_readonly("ids", &T::ids, "int64 (n,): the normal (not failed) robots, in file order")
      .def_readonly("positions", &T::positions, "float64 (n, 2): their positions, world frame")
      .def_readonly("headings", &T::headings, "float64 (n,): their headings, radians")
      .def_readonly("scans", &T::scans,
                    "float64 (n, 9): each robot's sector distances (sector 0 starts behind it, "
                    "anticlockwise; the sensing range where nothing is seen)")
      .def_readonly("scan_what", &T::scan_what,
                    "str (n, 9): what each sector's nearest hit is: none, robot, evader, "
                    "obstacle or wall")
      .def_readonly("scan_ids", &T::scan_ids,
                    "int64 (n, 9): its id: robot id, 0 (evader), obstacle or wall index; -1 "
                    "for none")
      .def_readonly("sees_evader", &T::sees_evader, "bool (n,): the robot sees the evader")
      .def_readonly("sees_robots", &T::sees_robots,
                    "per robot, the ids of the robots it sees (filled only for a strategy "
                    "whose needs_robot_visibility() is true; else empty lists)")
      .def_readonly("radius", &T::radius, "float64 (n,)")
      .def_readonly("max_step", &T::max_step, "float64 (n,): step length per tick")
      .def_readonly("sensing_range", &T::sensing_range, "float64 (n,)")
      .def_readonly("v_max", &T::v_max, "float64 (n,): speed bound (omni, differential)")
      .def_readonly("b", &T::b, "float64 (n,): half wheel base (differential)")
      .def_readonly("kinematics", &T::kinematics, "per robot: step, omni or differential")
      .def_readonly("failed", &T::failed, "int64: the ids of the failed robots")
      .def_readonly("evader", &T::evader, "the evader's (x, y) when some robot sees it, else None")
      .def_readonly("evader_velocity", &T::evader_velocity,
                    "its velocity (vx, vy) per second over the last tick when seen, else None")
      .def_readonly("evader_heading", &T::evader_heading, "radians (0 when unseen)")
      .def_readonly("evader_seen_by", &T::evader_seen_by, "int64: the robots that see it")
      .def_readonly("evader_radius", &T::evader_radius)
      .def_readonly("evader_v_max", &T::evader_v_max,
                    "the evader's speed bound as the team knows it (length per second)")
      .def_readonly("world", &T::world,
                    "the episode's hunt.World: bounds and obstacles (the static geometry)")
      .def(
          "random", [](const T& v, int id) { return team_stream(v, id).uniform01(); },
          py::arg("id"), "uniform in [0, 1) from robot `id`'s stream (during decide() only)")
      .def(
          "normal", [](const T& v, int id) { return team_stream(v, id).normal(); }, py::arg("id"),
          "standard normal from robot `id`'s stream (during decide() only)")
      .def("__repr__", [](const T& v) {
        return "<hunt.TeamView tick " + std::to_string(v.tick) + ", " +
               std::to_string(py::len(v.ids)) + " robots>";
      });

  using L = PyLocalView;
  py::class_<L>(m, "LocalView",
                "What one robot perceives, in its own frame (x along its heading): no world "
                "coordinate.")
      .def_readonly("tick", &L::tick)
      .def_readonly("dt", &L::dt)
      .def_readonly("self", &L::self, "its own id (an identity, not a position)")
      .def_readonly("scan", &L::scan, "float64 (9,): its sector distances")
      .def_readonly("scan_what", &L::scan_what, "str (9,): none, robot, evader, obstacle, wall")
      .def_readonly("scan_ids", &L::scan_ids, "int64 (9,): the hit's id, -1 for none")
      .def_readonly("robot_ids", &L::robot_ids, "int64 (k,): the robots it sees")
      .def_readonly("robot_positions", &L::robot_positions, "float64 (k, 2), its frame")
      .def_readonly("robot_headings", &L::robot_headings, "float64 (k,): relative to its own")
      .def_readonly("evader", &L::evader, "the evader's (x, y) in its frame, or None")
      .def_readonly("evader_heading", &L::evader_heading, "relative to its own (0 when unseen)")
      .def_readonly("radius", &L::radius)
      .def_readonly("max_step", &L::max_step)
      .def_readonly("sensing_range", &L::sensing_range)
      .def_readonly("last_beta", &L::last_beta, "the turn it commanded last tick (radians)")
      .def_readonly("last_step", &L::last_step, "the step it commanded last tick")
      .def(
          "random",
          [](const L& v) {
            require(v.rng);
            return v.rng->uniform01();
          },
          "uniform in [0, 1) from its own stream (during decide() only)")
      .def(
          "normal",
          [](const L& v) {
            require(v.rng);
            return v.rng->normal();
          },
          "standard normal from its own stream (during decide() only)")
      .def("__repr__", [](const L& v) {
        return "<hunt.LocalView tick " + std::to_string(v.tick) + ", robot " +
               std::to_string(v.self) + ">";
      });

  using E = PyEvaderView;
  py::class_<E>(m, "EvaderView", "What the evader knows of one tick (world frame).")
      .def_readonly("tick", &E::tick)
      .def_readonly("dt", &E::dt)
      .def_readonly("position", &E::position, "(x, y)")
      .def_readonly("heading", &E::heading, "radians")
      .def_readonly("scan", &E::scan, "float64 (9,): its sector distances")
      .def_readonly("scan_what", &E::scan_what, "str (9,)")
      .def_readonly("scan_ids", &E::scan_ids, "int64 (9,)")
      .def_readonly("radius", &E::radius)
      .def_readonly("max_step", &E::max_step)
      .def_readonly("sensing_range", &E::sensing_range)
      .def_readonly("v_max", &E::v_max)
      .def_readonly("kinematics", &E::kinematics)
      .def_readonly("robot_ids", &E::robot_ids, "int64 (k,): the robots it sees")
      .def_readonly("robot_positions", &E::robot_positions, "float64 (k, 2), world frame")
      .def_readonly("robot_headings", &E::robot_headings)
      .def_readonly("robot_radius", &E::robot_radius)
      .def_readonly("robot_v_max", &E::robot_v_max)
      .def_readonly("robot_b", &E::robot_b)
      .def_readonly("robot_kinematics", &E::robot_kinematics)
      .def_readonly("world", &E::world, "the episode's hunt.World")
      .def(
          "random",
          [](const E& v) {
            require(v.rng);
            return v.rng->uniform01();
          },
          "uniform in [0, 1) from the evader's stream (during decide() only)")
      .def(
          "normal",
          [](const E& v) {
            require(v.rng);
            return v.rng->normal();
          },
          "standard normal from the evader's stream (during decide() only)")
      .def("__repr__",
           [](const E& v) { return "<hunt.EvaderView tick " + std::to_string(v.tick) + ">"; });
}

}  // namespace hunt::python
