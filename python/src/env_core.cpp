#include "python/src/env_core.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hunt/geometry.h"
#include "python/src/render_frame.h"
#include "python/src/state_arrays.h"

namespace py = pybind11;

namespace hunt::python {

// The team of an environment: each normal robot turns and steps as its action says.
class ActionTeam final : public TeamStrategy {
 public:
  explicit ActionTeam(const WorldSpec& spec) {
    for (size_t i = 0; i < spec.robots.size(); ++i) {
      index_[spec.robots[i].id] = static_cast<int>(i);
      max_step_.push_back(spec.robots[i].max_step);
    }
    actions_.assign(spec.robots.size(), Motion{0.0, 0.0, true});
  }
  void set(int i, double turn, double step) {
    actions_[i] = Motion{std::clamp(turn, -kPi, kPi), std::clamp(step, 0.0, max_step_[i]), true};
  }
  TeamDecision decide(const TeamView& view, RngStreams& /*rng*/) override {
    TeamDecision d;
    d.robots.reserve(view.robots.size());
    for (const RobotObs& r : view.robots) {
      AgentDecision a;
      a.id = r.id;
      const Motion& m = actions_[index_.at(r.id)];
      a.command = Command::turn_and_step(m.beta, m.step);
      a.state = "act";
      d.robots.push_back(std::move(a));
    }
    return d;
  }

 private:
  std::unordered_map<int, int> index_;
  std::vector<double> max_step_;
  std::vector<Motion> actions_;
};

EnvCore::EnvCore(WorldHandle world) : world_(std::move(world)) {
  for (const auto& r : world_.base->robots) {
    if (r.kinematics != Kinematics::Step)
      throw py::value_error("ParallelEnv: robot " + std::to_string(r.id) +
                            " is not a step robot (actions are a turn and a step)");
    ids_.push_back(r.id);
  }
}

EnvCore::~EnvCore() = default;

const Episode& EnvCore::episode() const {
  if (!episode_) throw py::value_error("ParallelEnv: reset() first");
  return *episode_;
}

py::array_t<float> EnvCore::reset(std::optional<uint64_t> seed) {
  episode_.reset();
  spec_ = world_.spec_for(seed);
  auto team = std::make_unique<ActionTeam>(*spec_);
  team_ = team.get();
  episode_ = std::make_unique<Episode>(*spec_, std::move(team));
  return observe();
}

py::array_t<float> EnvCore::step(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
  if (!episode_) throw py::value_error("ParallelEnv: reset() before step()");
  if (episode_->done()) throw py::value_error("ParallelEnv: the episode has ended; reset() first");
  const auto n = static_cast<py::ssize_t>(ids_.size());
  if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 2)
    throw py::value_error("actions: expected shape (" + std::to_string(n) + ", 2)");
  const auto a = actions.unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(a(i, 0)) || !std::isfinite(a(i, 1)))
      throw py::value_error("actions: robot_" + std::to_string(ids_[i]) +
                            ": turn and step must be finite");
    team_->set(static_cast<int>(i), a(i, 0), a(i, 1));
  }
  episode_->step(1);
  return observe();
}

py::array_t<float> EnvCore::observe() const {
  const SimState& s = episode_->state();
  const auto n = static_cast<py::ssize_t>(ids_.size());
  py::array_t<float> out({n, py::ssize_t{kObsSize}});
  auto o = out.mutable_unchecked<2>();
  const AgentState& ev = s.evader();
  for (py::ssize_t i = 0; i < n; ++i) {
    const SectorScan scan = episode_->scan(static_cast<int>(i));
    bool seen = false;
    for (int t = 0; t < kSectors; ++t) {
      o(i, t) = static_cast<float>(scan.sectors[t].distance);
      seen = seen || (scan.sectors[t].hit && scan.sectors[t].what == HitKind::Evader);
    }
    const Pose& p = s.agents[i].pose;
    const Vec2 d = ev.pose.p - p.p;
    o(i, kSectors) = seen ? 1.0f : 0.0f;
    o(i, kSectors + 1) = seen ? static_cast<float>(d.norm()) : 0.0f;
    o(i, kSectors + 2) =
        seen ? static_cast<float>(wrap_pi(std::atan2(d.y(), d.x()) - p.heading)) : 0.0f;
  }
  return out;
}

void bind_env(pybind11::module_& m) {
  py::class_<EnvCore>(m, "EnvCore", "The compiled half of hunt.ParallelEnv.")
      .def(py::init<WorldHandle>(), py::arg("world"))
      .def("reset", &EnvCore::reset, py::arg("seed") = py::none())
      .def("step", &EnvCore::step, py::arg("actions"))
      .def_property_readonly("robot_ids", &EnvCore::robot_ids)
      .def_property_readonly("robot_max_step",
                             [](const EnvCore& e) {
                               std::vector<double> v;
                               for (const auto& r : e.world().base->robots) v.push_back(r.max_step);
                               return v;
                             })
      .def_property_readonly("sensing_range",
                             [](const EnvCore& e) {
                               std::vector<double> v;
                               for (const auto& r : e.world().base->robots)
                                 v.push_back(r.sensing_range);
                               return v;
                             })
      .def_property_readonly("done", [](const EnvCore& e) { return e.episode().done(); })
      .def_property_readonly(
          "outcome", [](const EnvCore& e) { return std::string(to_string(e.episode().outcome())); })
      .def(
          "render",
          [](const EnvCore& e, std::pair<int, int> size, const std::vector<std::string>& overlays) {
            if (!e.started()) throw py::value_error("ParallelEnv: reset() before render()");
            return render_frame(e.spec(), e.episode(), nullptr, size.first, size.second, overlays);
          },
          py::arg("size") = std::pair<int, int>{800, 800},
          py::arg("overlays") = std::vector<std::string>{})
      .def("positions", [](const EnvCore& e) { return positions_array(e.episode().state()); })
      .def("headings",
           [](const EnvCore& e) {
             std::vector<double> h;
             for (const auto& a : e.episode().state().agents) h.push_back(a.pose.heading);
             return h;
           })
      .def_property_readonly("tick", [](const EnvCore& e) { return e.episode().state().tick; });
}

}  // namespace hunt::python
