#include "python/src/episode.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>

#include "engine/episode_parts.h"
#include "python/src/python_strategy.h"
#include "python/src/render_frame.h"
#include "python/src/state_arrays.h"
#include "python/src/strategy_kinds.h"
#include "python/src/summary_dict.h"

namespace py = pybind11;

namespace hunt::python {

void LastTick::record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) {
  const size_t n = spec.robots.size();
  // The team's facts without its robots' decisions (those are copied once, below); assigning
  // into the kept copies reuses their storage, so a step loop allocates little.
  if (tick.team) {
    if (!team) team.emplace();
    team->team_state = tick.team->team_state;
    team->leader = tick.team->leader;
    team->circles = tick.team->circles;
    team->lines = tick.team->lines;
    team->end = tick.team->end;
  } else {
    team.reset();
  }
  if (tick.evader)
    evader = *tick.evader;
  else
    evader.reset();
  robot.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (i < tick.robot.size() && tick.robot[i])
      robot[i] = *tick.robot[i];
    else
      robot[i].reset();
  }
  if (paths_.size() < state.agents.size()) paths_.resize(state.agents.size());
  for (size_t i = 0; i < state.agents.size(); ++i) paths_[i].push_back(state.agents[i].pose.p);
}

TickRecord LastTick::view() const {
  TickRecord t;
  t.team = team ? &*team : nullptr;
  t.evader = evader ? &*evader : nullptr;
  for (const auto& r : robot) t.robot.push_back(r ? &*r : nullptr);
  return t;
}

Outcome run_interruptibly(Episode& e) {
  while (!e.done()) {
    e.step(256);
    if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
  }
  return e.outcome();
}

std::vector<std::string> state_names(const WorldSpec& spec, const SimState& s,
                                     const TickRecord& t) {
  const size_t n = spec.robots.size();
  std::vector<std::string> out;
  out.reserve(n + 1);
  for (size_t i = 0; i < n; ++i) {
    const AgentDecision* d = i < t.robot.size() ? t.robot[i] : nullptr;
    out.push_back(s.agents[i].failed ? "failed" : d ? d->state : t.team ? "idle" : "start");
  }
  out.push_back(t.evader ? t.evader->state : "start");
  return out;
}

EpisodeSetup episode_setup(const WorldHandle& world, std::optional<uint64_t> seed,
                           pybind11::object team) {
  EpisodeSetup s;
  s.spec = world.spec_for(seed);
  if (team.is_none()) return s;
  auto spec = std::make_shared<WorldSpec>(*s.spec);
  spec->team.name = python_name(team);
  spec->team.params.clear();
  s.spec = spec;
  s.team = team_from_object(std::move(team), "the Python team strategy " + spec->team.name,
                            "python", py::cast(WorldHandle::of(*spec)), *spec);
  return s;
}

PyEpisode::PyEpisode(const WorldHandle& world, std::optional<uint64_t> seed,
                     pybind11::object team) {
  EpisodeSetup s = episode_setup(world, seed, std::move(team));
  spec_ = s.spec;
  episode_ = s.make();
  episode_->set_recorder(&last_);
}

void PyEpisode::require_idle(const char* what) const {
  if (broken_ && std::string(what) != "restore")
    throw std::runtime_error(std::string("Episode.") + what +
                             "(): an exception stopped this episode in the middle of a tick; "
                             "make a new one, or restore a snapshot");
  if (ticking_)
    throw std::runtime_error(std::string("Episode.") + what +
                             "() called while this episode is ticking (from one of its Python "
                             "strategies): a callback may read the view it is given, not step, "
                             "restore or snapshot the episode that calls it");
}

void PyEpisode::advance(int n, bool to_end) {
  require_idle(to_end ? "run" : "step");
  struct Ticking {
    bool& flag;
    explicit Ticking(bool& f) : flag(f) { flag = true; }
    ~Ticking() { flag = false; }
  } ticking(ticking_);
  auto ticks = [&](int k) {
    try {
      episode_->step(k);
    } catch (...) {
      broken_ = true;  // the tick it came from is half done
      throw;
    }
  };
  if (!to_end) return ticks(n);
  // As run_interruptibly: Ctrl-C between slices, at a tick boundary (the episode stays usable).
  while (!episode_->done()) {
    ticks(256);
    if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
  }
}

PySnapshot PyEpisode::snapshot() const {
  require_idle("snapshot");
  return PySnapshot{episode_->snapshot(), last_, episode_->state().tick};
}

void PyEpisode::restore(const PySnapshot& s) {
  require_idle("restore");
  // The snapshot holds copies of the strategies that drove it, which restore() puts in place
  // of this episode's: across kinds (the world's own, a Python team, per-robot controllers, a
  // Python evader) that would swap in strategies this episode was not made with.
  const SnapshotOrigin o = snapshot_origin(*s.episode);
  const EpisodeParts& mine = parts_of(*episode_);
  const StrategyKinds taken = strategy_kinds(o.team, o.evader);
  const StrategyKinds here = strategy_kinds(mine.team.get(), mine.evader.get());
  if (taken != here)
    throw std::runtime_error("Episode.restore(): the snapshot was taken of an episode driven by " +
                             taken.describe() + ", and this episode is driven by " +
                             here.describe() +
                             ": restore it into an episode made with the same kind of team and "
                             "evader");
  episode_->restore(*s.episode);
  last_ = s.last;
  broken_ = false;
}

namespace {

py::list scan_list(const SectorScan& scan) {
  py::list out;
  for (const SectorReading& r : scan.sectors) {
    py::dict d;
    d["hit"] = r.hit;
    d["distance"] = r.distance;
    d["what"] = to_string(r.what);
    d["id"] = r.id;
    out.append(std::move(d));
  }
  return out;
}

int agent_index(const PyEpisode& s, int i) {
  const int n = static_cast<int>(s.episode().state().agents.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n)
    throw py::index_error("agent index out of range (" + std::to_string(n) + " agents)");
  return i;
}

}  // namespace

void bind_episode(pybind11::module_& m) {
  py::class_<PySnapshot>(
      m, "Snapshot",
      "Everything of an episode that evolves, to continue from later (Episode.restore).")
      .def_property_readonly("tick", [](const PySnapshot& s) { return s.tick; });

  py::class_<PyEpisode>(m, "Episode", "One episode, stepped from Python.")
      .def(py::init([](py::object world, std::optional<uint64_t> seed, py::object team) {
             // A hunt.World, or a world file's path (str or os.PathLike) loaded without overrides.
             if (py::isinstance<WorldHandle>(world))
               return std::make_unique<PyEpisode>(world.cast<const WorldHandle&>(), seed,
                                                  std::move(team));
             const std::string path = py::str(py::module_::import("os").attr("fspath")(world));
             return std::make_unique<PyEpisode>(WorldHandle::load(path, {}), seed, std::move(team));
           }),
           py::arg("world"), py::arg("seed") = py::none(), py::arg("team") = py::none())
      .def(
          "step",
          [](PyEpisode& s, int n) {
            if (n < 0) throw py::value_error("n must be >= 0");
            s.advance(n, false);
          },
          py::arg("n") = 1,
          "Advances n ticks (the first call records step 0 first); no-op once done.")
      .def(
          "run",
          [](PyEpisode& s) {
            s.advance(0, true);
            return std::string(to_string(s.episode().outcome()));
          },
          "Steps until the episode ends; returns the outcome.")
      .def_property_readonly("done", [](const PyEpisode& s) { return s.episode().done(); })
      .def_property_readonly(
          "outcome",
          [](const PyEpisode& s) { return std::string(to_string(s.episode().outcome())); })
      .def_property_readonly("tick", [](const PyEpisode& s) { return s.episode().state().tick; })
      .def_property_readonly(
          "world", [](const PyEpisode& s) { return WorldHandle::of(s.spec()); },
          "the episode's world (drawn for its seed; its team as it runs)")
      .def_property_readonly(
          "ids",
          [](const PyEpisode& s) {
            std::vector<int> ids;
            for (const auto& a : s.episode().state().agents) ids.push_back(a.id);
            return ids;
          },
          "agent ids: robots in file order, then the evader (0)")
      .def(
          "positions", [](const PyEpisode& s) { return positions_array(s.episode().state()); },
          "float64 (n+1)×2: robots in file order, then the evader")
      .def(
          "headings", [](const PyEpisode& s) { return headings_array(s.episode().state()); },
          "float64 (n+1): radians")
      .def(
          "states",
          [](const PyEpisode& s) {
            return state_names(s.spec(), s.episode().state(), s.last().view());
          },
          "the state names of the last tick (robots, then the evader), as trace.csv writes them")
      .def(
          "scan",
          [](const PyEpisode& s, int i) { return scan_list(s.episode().scan(agent_index(s, i))); },
          py::arg("i"), "agent i's nine sector readings now: dicts of hit, distance, what, id")
      .def(
          "summary",
          [](const PyEpisode& s) { return summary_dict(s.episode().summary_json(false)); },
          "summary.json's content so far (wall_seconds None)")
      .def(
          "summary_json",
          [](const PyEpisode& s, bool with_timing) {
            return s.episode().summary_json(with_timing);
          },
          py::arg("with_timing") = false,
          "summary.json's text, byte-equal to `hunt run --reproducible`'s")
      .def("snapshot", &PyEpisode::snapshot)
      .def("restore", &PyEpisode::restore, py::arg("snapshot"),
           "Continues from the snapshot (taken from this episode or another of the same world)")
      .def(
          "render",
          [](const PyEpisode& s, std::pair<int, int> size,
             const std::vector<std::string>& overlays) {
            return render_frame(s.spec(), s.episode(), &s.last(), size.first, size.second,
                                overlays);
          },
          py::arg("size") = std::pair<int, int>{800, 800},
          py::arg("overlays") = std::vector<std::string>{},
          "the scene now as an H×W×3 uint8 array");
}

}  // namespace hunt::python
