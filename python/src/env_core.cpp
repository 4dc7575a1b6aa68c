#include "python/src/env_core.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "python/src/action_reader.h"
#include "python/src/env_episode.h"
#include "python/src/render_frame.h"
#include "python/src/state_arrays.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

using SetupPtr = std::shared_ptr<EnvSetup>;

py::array_t<float> float_array(const std::vector<float>& v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// One episode answering in PettingZoo's dicts, keyed by the learners' names.
class EnvCore {
 public:
  explicit EnvCore(SetupPtr setup) : episode_(setup) {
    for (size_t i = 0; i < setup->learners.size(); ++i) {
      const std::string& name = setup->agent_names[setup->learners[i]];
      names_.emplace_back(name);
      index_[name] = static_cast<int>(i);
    }
    actions_.assign(2 * names_.size(), 0.0);
    given_.assign(names_.size(), 0);
  }

  // (observations, infos, agents) of a new episode.
  py::tuple reset(uint64_t seed, int max_cycles) {
    {
      py::gil_scoped_release nogil;  // other Python threads run meanwhile (their own environments)
      episode_.reset(seed, max_cycles);
    }
    py::dict obs, infos;
    for (size_t i = 0; i < names_.size(); ++i) {
      if (!episode_.active()[i]) continue;
      obs[names_[i]] = observation(i);
      infos[names_[i]] = info(i);
    }
    return py::make_tuple(obs, infos, agents());
  }

  // (observations, rewards, terminations, truncations, infos, agents) of one tick.
  py::tuple step(const py::dict& actions) {
    if (!episode_.started()) throw py::value_error("reset() before step()");
    if (episode_.over()) throw py::value_error("the episode has ended; reset() first");
    std::fill(given_.begin(), given_.end(), 0);
    for (const auto& [key, value] : actions) {
      const auto it =
          PyUnicode_Check(key.ptr()) ? index_.find(key.cast<std::string>()) : index_.end();
      if (it == index_.end())
        throw py::value_error("actions: " + std::string(py::repr(key)) +
                              " is not an agent of this environment");
      const int i = it->second;
      if (!episode_.active()[i])
        throw py::value_error("actions: " + names_[i].cast<std::string>() +
                              " is not an agent any more (its episode has ended)");
      std::string why;
      if (!read_action(value, &actions_[2 * i], why))
        throw py::value_error("actions: " + names_[i].cast<std::string>() + ": " + why);
      given_[i] = 1;
    }
    {
      py::gil_scoped_release nogil;
      episode_.step(actions_.data(), given_.data());
    }
    py::dict obs, rewards, terminations, truncations, infos;
    for (size_t i = 0; i < names_.size(); ++i) {
      if (!episode_.stepped()[i]) continue;
      const py::str& a = names_[i];
      obs[a] = observation(i);
      rewards[a] = episode_.rewards()[i];
      terminations[a] = py::bool_(episode_.terminated()[i] != 0);
      truncations[a] = py::bool_(episode_.truncated()[i] != 0);
      infos[a] = info(i);
    }
    return py::make_tuple(obs, rewards, terminations, truncations, infos, agents());
  }

  py::list agents() const {
    py::list out;
    for (size_t i = 0; i < names_.size(); ++i)
      if (episode_.active()[i]) out.append(names_[i]);
    return out;
  }

  py::array_t<float> observation(size_t i) const {
    py::array_t<float> a(episode_.setup().layouts[i].size());
    episode_.observe(static_cast<int>(i), a.mutable_data());
    return a;
  }

  py::dict info(size_t i) const {
    py::dict d;
    d[k_tick_] = episode_.tick();
    d[k_seen_] = py::bool_(episode_.seen(static_cast<int>(i)));
    d[k_captured_] = py::bool_(episode_.captured());
    d[k_failed_] = py::bool_(episode_.failed(static_cast<int>(i)));
    return d;
  }

  py::array_t<float> state() const {
    py::array_t<float> a(episode_.setup().state.size());
    episode_.fill_state(a.mutable_data());
    return a;
  }

  // (actions T × L × 2, given T × L) since the reset.
  py::tuple history() const {
    const auto L = static_cast<py::ssize_t>(names_.size());
    const auto T =
        static_cast<py::ssize_t>(episode_.history_given().size()) / std::max<py::ssize_t>(L, 1);
    py::array_t<double> a({T, L, py::ssize_t{2}});
    py::array_t<bool> g({T, L});
    std::copy(episode_.history().begin(), episode_.history().end(), a.mutable_data());
    std::copy(episode_.history_given().begin(), episode_.history_given().end(), g.mutable_data());
    return py::make_tuple(a, g);
  }

  // The episode of `seed` with these actions replayed: where a pickled environment was.
  void replay(uint64_t seed, int max_cycles,
              const py::array_t<double, py::array::c_style | py::array::forcecast>& actions,
              const py::array_t<bool, py::array::c_style | py::array::forcecast>& given) {
    const auto L = static_cast<py::ssize_t>(names_.size());
    if (actions.ndim() != 3 || actions.shape(1) != L || actions.shape(2) != 2 ||
        given.ndim() != 2 || given.shape(0) != actions.shape(0) || given.shape(1) != L)
      throw py::value_error("replay: the actions do not fit this environment's agents");
    episode_.reset(seed, max_cycles);
    std::vector<uint8_t> g(static_cast<size_t>(L));
    for (py::ssize_t t = 0; t < actions.shape(0); ++t) {
      for (py::ssize_t i = 0; i < L; ++i) g[i] = given.at(t, i) ? 1 : 0;
      episode_.step(actions.data(t, 0, 0), g.data());
    }
  }

  const EnvEpisode& episode() const { return episode_; }

 private:
  EnvEpisode episode_;
  std::vector<py::str> names_;
  std::unordered_map<std::string, int> index_;
  std::vector<double> actions_;
  std::vector<uint8_t> given_;
  py::str k_tick_{"tick"}, k_seen_{"seen"}, k_captured_{"captured"}, k_failed_{"failed"};
};

const EnvEpisode& started(const EnvCore& e) {
  if (!e.episode().started()) throw py::value_error("reset() first");
  return e.episode();
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<EnvSetup, SetupPtr>(m, "EnvSetup",
                                 "What an environment chose (python/src/env_setup.h).")
      .def(py::init([](const WorldHandle& world, std::vector<std::string> agents,
                       std::vector<std::string> robot_features,
                       std::vector<std::string> evader_features, int k_robots, bool normalize,
                       std::string action_mode, bool normalize_actions, double step_reward,
                       double capture_reward) {
             EnvOptions o;
             o.agents = std::move(agents);
             o.robot_features = std::move(robot_features);
             o.evader_features = std::move(evader_features);
             o.k_robots = k_robots;
             o.normalize = normalize;
             o.action_mode = std::move(action_mode);
             o.normalize_actions = normalize_actions;
             o.step_reward = step_reward;
             o.capture_reward = capture_reward;
             return EnvSetup::make(world, o);
           }),
           py::arg("world"), py::arg("agents"), py::arg("robot_features"),
           py::arg("evader_features"), py::arg("k_robots"), py::arg("normalize"),
           py::arg("action_mode"), py::arg("normalize_actions"), py::arg("step_reward"),
           py::arg("capture_reward"))
      .def_property_readonly("agent_names", [](const EnvSetup& s) { return s.agent_names; })
      .def_property_readonly("learners",
                             [](const EnvSetup& s) {
                               std::vector<std::string> out;
                               for (int i : s.learners) out.push_back(s.agent_names[i]);
                               return out;
                             })
      .def_property_readonly("obs_size", [](const EnvSetup& s) { return s.obs_size; })
      .def("obs_low", [](const EnvSetup& s, int i) { return float_array(s.layouts.at(i).low()); })
      .def("obs_high", [](const EnvSetup& s, int i) { return float_array(s.layouts.at(i).high()); })
      .def("obs_labels", [](const EnvSetup& s, int i) { return s.layouts.at(i).labels(); })
      .def("action_low",
           [](const EnvSetup& s, int i) {
             const auto& b = s.bounds.at(i);
             return float_array({b.low[0], b.low[1]});
           })
      .def("action_high",
           [](const EnvSetup& s, int i) {
             const auto& b = s.bounds.at(i);
             return float_array({b.high[0], b.high[1]});
           })
      .def_property_readonly("state_low",
                             [](const EnvSetup& s) { return float_array(s.state.low()); })
      .def_property_readonly("state_high",
                             [](const EnvSetup& s) { return float_array(s.state.high()); })
      .def_property_readonly("state_labels", [](const EnvSetup& s) { return s.state.labels(); });

  py::class_<EnvCore>(m, "EnvCore",
                      "One episode of an environment (the compiled half of hunt.ParallelEnv).")
      .def(py::init<SetupPtr>(), py::arg("setup"))
      .def("reset", &EnvCore::reset, py::arg("seed"), py::arg("max_cycles"))
      .def("step", &EnvCore::step, py::arg("actions"))
      .def("state",
           [](const EnvCore& e) {
             started(e);
             return e.state();
           })
      .def("history", &EnvCore::history)
      .def_property_readonly("agents",
                             [](const EnvCore& e) {
                               started(e);
                               return e.agents();
                             })
      .def(
          "observe",
          [](const EnvCore& e, int i) {
            started(e);
            if (i < 0 || i >= static_cast<int>(e.episode().setup().learners.size()))
              throw py::index_error("no such learner");
            return e.observation(static_cast<size_t>(i));
          },
          py::arg("i"))
      .def(
          "info",
          [](const EnvCore& e, int i) {
            started(e);
            if (i < 0 || i >= static_cast<int>(e.episode().setup().learners.size()))
              throw py::index_error("no such learner");
            return e.info(static_cast<size_t>(i));
          },
          py::arg("i"))
      .def("replay", &EnvCore::replay, py::arg("seed"), py::arg("max_cycles"), py::arg("actions"),
           py::arg("given"))
      .def_property_readonly("started", [](const EnvCore& e) { return e.episode().started(); })
      .def_property_readonly("seed", [](const EnvCore& e) { return started(e).seed(); })
      .def_property_readonly("horizon", [](const EnvCore& e) { return started(e).horizon(); })
      .def_property_readonly("tick", [](const EnvCore& e) { return started(e).tick(); })
      .def_property_readonly(
          "outcome",
          [](const EnvCore& e) { return std::string(to_string(started(e).episode().outcome())); })
      .def("positions",
           [](const EnvCore& e) { return positions_array(started(e).episode().state()); })
      .def("headings",
           [](const EnvCore& e) { return headings_array(started(e).episode().state()); })
      .def(
          "render",
          [](const EnvCore& e, std::pair<int, int> size, const std::vector<std::string>& overlays) {
            const EnvEpisode& ep = started(e);
            return render_frame(ep.spec(), ep.episode(), nullptr, size.first, size.second,
                                overlays);
          },
          py::arg("size"), py::arg("overlays") = std::vector<std::string>{});
}

}  // namespace hunt::python
