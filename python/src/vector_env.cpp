#include "python/src/vector_env.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "python/src/env_episode.h"
#include "python/src/render_frame.h"
#include "python/src/worker_pool.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

using Actions = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Seeds = py::array_t<uint64_t, py::array::c_style | py::array::forcecast>;

// Where one call writes its answer: numpy buffers, filled by the threads without the GIL.
struct Out {
  int L = 0, D = 0;
  float* obs = nullptr;        // K × L × D
  double* rewards = nullptr;   // K × L
  bool* terminated = nullptr;  // K × L
  bool* truncated = nullptr;   // K × L
  bool* active = nullptr;      // K × L
  bool* seen = nullptr;        // K × L
  bool* failed = nullptr;      // K × L
  int64_t* tick = nullptr;     // K
  bool* captured = nullptr;    // K
  bool* stepped = nullptr;     // K × L: the agent acted in this step
  bool* reset = nullptr;       // K
  uint64_t* seed = nullptr;    // K
  // Same-step autoreset: what an episode that was reset ended with.
  float* final_obs = nullptr;
  bool* final_seen = nullptr;
  bool* final_failed = nullptr;
  int64_t* final_tick = nullptr;
  bool* final_captured = nullptr;
};

// The arrays behind an Out, allocated under the GIL.
struct Arrays {
  py::dict d;
  template <class T>
  T* add(const char* name, std::vector<py::ssize_t> shape) {
    py::array_t<T> a(shape);
    std::memset(a.mutable_data(), 0, static_cast<size_t>(a.nbytes()));
    T* p = a.mutable_data();
    d[name] = std::move(a);
    return p;
  }
};

// Observations (rows of agents that are neither acting nor just done stay zero), then the
// state facts of episode k.
void write_state(const EnvEpisode& e, int k, const Out& o, float* obs, bool* seen, bool* failed,
                 int64_t* tick, bool* captured) {
  const auto L = static_cast<size_t>(o.L);
  for (size_t i = 0; i < L; ++i) {
    const size_t row = static_cast<size_t>(k) * L + i;
    if (e.active()[i] || e.stepped()[i]) e.observe(static_cast<int>(i), obs + row * o.D);
    seen[row] = e.seen(static_cast<int>(i));
    failed[row] = e.failed(static_cast<int>(i));
  }
  tick[k] = e.tick();
  captured[k] = e.captured();
}

class VectorEnvCore {
 public:
  VectorEnvCore(std::shared_ptr<EnvSetup> setup, int num_envs, int threads)
      : setup_(std::move(setup)) {
    if (num_envs < 1) throw py::value_error("num_envs must be >= 1");
    if (threads < 1) throw py::value_error("threads must be >= 1");
    for (int k = 0; k < num_envs; ++k) episodes_.emplace_back(setup_);
    needs_reset_.assign(num_envs, 1);
    pool_ = std::make_unique<WorkerPool>(threads);
  }

  int num_envs() const { return static_cast<int>(episodes_.size()); }
  int threads() const { return pool_->threads(); }
  int learners() const { return static_cast<int>(setup_->learners.size()); }

  // Resets the episodes of `mask` (every one when it is empty) with their seeds.
  py::dict reset(const Seeds& seed_array, const std::vector<bool>& mask, int max_cycles) {
    const int K = num_envs();
    if (seed_array.ndim() != 1 || seed_array.shape(0) != K)
      throw py::value_error("reset: one seed per episode is needed");
    if (!mask.empty() && static_cast<int>(mask.size()) != K)
      throw py::value_error("reset: one mask entry per episode");
    const uint64_t* seeds = seed_array.data();
    max_cycles_ = max_cycles;
    Arrays a;
    Out o = outputs(a, false);
    {
      py::gil_scoped_release nogil;
      pool_->run(K, [&](int k) {
        EnvEpisode& e = episodes_[k];
        if (mask.empty() || mask[k]) {
          e.reset(seeds[k], max_cycles_);
          needs_reset_[k] = e.over();
          o.reset[k] = true;
        }
        if (!e.started()) return;
        write_common(e, k, o);
      });
    }
    return a.d;
  }

  py::dict step(const py::array& actions_in, const Seeds& next_seed_array, bool same_step) {
    const int K = num_envs(), L = learners();
    const char kind = actions_in.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
      throw py::value_error("actions: expected a real dtype, got " +
                            std::string(py::str(actions_in.dtype())));
    const Actions actions = Actions::ensure(actions_in);
    if (actions.ndim() != 3 || actions.shape(0) != K || actions.shape(1) != L ||
        actions.shape(2) != 2)
      throw py::value_error("actions: expected shape (" + std::to_string(K) + ", " +
                            std::to_string(L) + ", 2)");
    if (next_seed_array.ndim() != 1 || next_seed_array.shape(0) != K)
      throw py::value_error("step: one next seed per episode is needed");
    const uint64_t* next_seeds = next_seed_array.data();
    for (int k = 0; k < K; ++k) {
      const EnvEpisode& e = episodes_[k];
      if (!e.started()) throw py::value_error("reset() before step()");
      if (resets_now(k, same_step)) continue;
      for (int i = 0; i < L; ++i)
        if (e.active()[i] &&
            !(std::isfinite(actions.at(k, i, 0)) && std::isfinite(actions.at(k, i, 1))))
          throw py::value_error("actions[" + std::to_string(k) + ", " + std::to_string(i) + "] (" +
                                setup_->agent_names[setup_->learners[i]] +
                                "): both numbers must be finite");
    }
    Arrays a;
    Out o = outputs(a, same_step);
    const double* act = actions.data();
    const std::vector<uint8_t> given(L, 1);
    {
      py::gil_scoped_release nogil;
      pool_->run(K, [&](int k) {
        EnvEpisode& e = episodes_[k];
        if (resets_now(k, same_step)) {  // next-step autoreset: this step starts the next episode
          e.reset(next_seeds[k], max_cycles_);
          needs_reset_[k] = e.over();
          o.reset[k] = true;
          write_common(e, k, o);
          return;
        }
        e.step(act + static_cast<size_t>(k) * L * 2, given.data());
        for (int i = 0; i < L; ++i) {
          const size_t row = static_cast<size_t>(k) * L + i;
          o.rewards[row] = e.rewards()[i];
          o.stepped[row] = e.stepped()[i];
          o.terminated[row] = e.terminated()[i];
          o.truncated[row] = e.truncated()[i];
        }
        if (e.over() && same_step) {
          write_state(e, k, o, o.final_obs, o.final_seen, o.final_failed, o.final_tick,
                      o.final_captured);
          e.reset(next_seeds[k], max_cycles_);
          o.reset[k] = true;
        }
        needs_reset_[k] = e.over();
        write_common(e, k, o);
      });
    }
    return a.d;
  }

  EnvEpisode& episode(int k) {
    if (k < 0 || k >= num_envs()) throw py::index_error("episode index out of range");
    return episodes_[k];
  }
  bool needs_reset(int k) const { return needs_reset_.at(k) != 0; }
  void set_needs_reset(int k, bool v) { needs_reset_.at(k) = v; }
  int max_cycles() const { return max_cycles_; }
  void set_max_cycles(int m) { max_cycles_ = m; }

 private:
  bool resets_now(int k, bool same_step) const {
    const EnvEpisode& e = episodes_[k];
    return (!same_step && needs_reset_[k]) || e.over();
  }

  Out outputs(Arrays& a, bool same_step) const {
    const auto K = static_cast<py::ssize_t>(num_envs()), L = static_cast<py::ssize_t>(learners()),
               D = static_cast<py::ssize_t>(setup_->obs_size);
    Out o;
    o.L = static_cast<int>(L);
    o.D = static_cast<int>(D);
    o.obs = a.add<float>("obs", {K, L, D});
    o.rewards = a.add<double>("rewards", {K, L});
    o.terminated = a.add<bool>("terminated", {K, L});
    o.truncated = a.add<bool>("truncated", {K, L});
    o.active = a.add<bool>("active", {K, L});
    o.stepped = a.add<bool>("stepped", {K, L});
    o.seen = a.add<bool>("seen", {K, L});
    o.failed = a.add<bool>("failed", {K, L});
    o.tick = a.add<int64_t>("tick", {K});
    o.captured = a.add<bool>("captured", {K});
    o.reset = a.add<bool>("reset", {K});
    o.seed = a.add<uint64_t>("seed", {K});
    if (same_step) {
      o.final_obs = a.add<float>("final_obs", {K, L, D});
      o.final_seen = a.add<bool>("final_seen", {K, L});
      o.final_failed = a.add<bool>("final_failed", {K, L});
      o.final_tick = a.add<int64_t>("final_tick", {K});
      o.final_captured = a.add<bool>("final_captured", {K});
    }
    return o;
  }

  void write_common(const EnvEpisode& e, int k, const Out& o) const {
    write_state(e, k, o, o.obs, o.seen, o.failed, o.tick, o.captured);
    for (int i = 0; i < o.L; ++i) o.active[static_cast<size_t>(k) * o.L + i] = e.active()[i];
    o.seed[k] = e.seed();
  }

  std::shared_ptr<EnvSetup> setup_;
  std::vector<EnvEpisode> episodes_;
  std::vector<uint8_t> needs_reset_;
  int max_cycles_ = 0;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnvCore>(m, "VectorEnvCore",
                            "K episodes stepped together (the compiled half of hunt.VectorEnv).")
      .def(py::init<std::shared_ptr<EnvSetup>, int, int>(), py::arg("setup"), py::arg("num_envs"),
           py::arg("threads"))
      .def_property_readonly("num_envs", &VectorEnvCore::num_envs)
      .def_property_readonly("threads", &VectorEnvCore::threads)
      .def_property("max_cycles", &VectorEnvCore::max_cycles, &VectorEnvCore::set_max_cycles)
      .def("reset", &VectorEnvCore::reset, py::arg("seeds"), py::arg("mask"), py::arg("max_cycles"))
      .def("step", &VectorEnvCore::step, py::arg("actions"), py::arg("next_seeds"),
           py::arg("same_step"))
      .def("needs_reset", &VectorEnvCore::needs_reset, py::arg("k"))
      .def("set_needs_reset", &VectorEnvCore::set_needs_reset, py::arg("k"), py::arg("value"))
      .def(
          "history",
          [](VectorEnvCore& v, int k) {
            const EnvEpisode& e = v.episode(k);
            const auto L = static_cast<py::ssize_t>(e.setup().learners.size());
            const auto T =
                static_cast<py::ssize_t>(e.history_given().size()) / std::max<py::ssize_t>(L, 1);
            py::array_t<double> a({T, L, py::ssize_t{2}});
            py::array_t<bool> g({T, L});
            std::copy(e.history().begin(), e.history().end(), a.mutable_data());
            std::copy(e.history_given().begin(), e.history_given().end(), g.mutable_data());
            return py::make_tuple(e.started(), e.started() ? e.seed() : 0, a, g);
          },
          py::arg("k"))
      .def(
          "replay",
          [](VectorEnvCore& v, int k, uint64_t seed, const Actions& actions,
             const py::array_t<bool, py::array::c_style | py::array::forcecast>& given) {
            EnvEpisode& e = v.episode(k);
            const auto L = static_cast<py::ssize_t>(e.setup().learners.size());
            if (actions.ndim() != 3 || actions.shape(1) != L || actions.shape(2) != 2 ||
                given.ndim() != 2 || given.shape(0) != actions.shape(0) || given.shape(1) != L)
              throw py::value_error("replay: the actions do not fit this environment's agents");
            e.reset(seed, v.max_cycles());
            std::vector<uint8_t> g(static_cast<size_t>(L));
            for (py::ssize_t t = 0; t < actions.shape(0); ++t) {
              for (py::ssize_t i = 0; i < L; ++i) g[i] = given.at(t, i) ? 1 : 0;
              e.step(actions.data(t, 0, 0), g.data());
            }
          },
          py::arg("k"), py::arg("seed"), py::arg("actions"), py::arg("given"))
      .def("positions",
           [](VectorEnvCore& v) {
             const auto K = static_cast<py::ssize_t>(v.num_envs());
             const auto N = static_cast<py::ssize_t>(v.episode(0).setup().agent_names.size());
             py::array_t<double> a({K, N, py::ssize_t{2}});
             auto r = a.mutable_unchecked<3>();
             for (py::ssize_t k = 0; k < K; ++k) {
               const EnvEpisode& e = v.episode(static_cast<int>(k));
               if (!e.started()) throw py::value_error("reset() first");
               for (py::ssize_t j = 0; j < N; ++j) {
                 r(k, j, 0) = e.episode().state().agents[j].pose.p.x();
                 r(k, j, 1) = e.episode().state().agents[j].pose.p.y();
               }
             }
             return a;
           })
      .def("state",
           [](VectorEnvCore& v) {
             const auto K = static_cast<py::ssize_t>(v.num_envs());
             const EnvSetup& s = v.episode(0).setup();
             py::array_t<float> a({K, static_cast<py::ssize_t>(s.state.size())});
             for (py::ssize_t k = 0; k < K; ++k) {
               const EnvEpisode& e = v.episode(static_cast<int>(k));
               if (!e.started()) throw py::value_error("reset() first");
               e.fill_state(a.mutable_data(k, 0));
             }
             return a;
           })
      .def(
          "render",
          [](VectorEnvCore& v, int k, std::pair<int, int> size,
             const std::vector<std::string>& overlays) {
            const EnvEpisode& e = v.episode(k);
            if (!e.started()) throw py::value_error("reset() first");
            return render_frame(e.spec(), e.episode(), nullptr, size.first, size.second, overlays);
          },
          py::arg("k"), py::arg("size"), py::arg("overlays") = std::vector<std::string>{});
}

}  // namespace hunt::python
