// `hunt.Episode` (also named hunt.Simulation): one episode stepped from Python. It keeps what
// the last tick decided (state names, ideal points, circles and lines, the evader's candidate
// directions) and every agent's path, for states() and render().
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/episode.h"
#include "hunt/recorder.h"
#include "python/src/world_handle.h"

namespace hunt::python {

// The last tick's decisions, copied (TickRecord's pointers live only during record()).
class LastTick final : public Recorder {
 public:
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  // A TickRecord over the copies (valid until the next record()).
  TickRecord view() const;
  const std::vector<std::vector<Vec2>>& paths() const { return paths_; }

  std::optional<TeamDecision> team;
  std::optional<EvaderDecision> evader;
  std::vector<std::optional<AgentDecision>> robot;  // indexed like SimState::agents (robots)

 private:
  std::vector<std::vector<Vec2>> paths_;  // every agent's positions so far
};

// A snapshot as Python holds it: the episode's, and what hunt.Episode keeps beside it.
struct PySnapshot {
  std::shared_ptr<const EpisodeSnapshot> episode;
  LastTick last;
  int tick = 0;
};

// The episode of `world` at `seed`, with the world's team or, when `team` is not None, a Python
// team object in its place (python/src/python_strategy.h). The spec then names the object
// (summary.json's "strategy": python:<module.qualname>) and no parameters: it was given none.
struct EpisodeSetup {
  std::shared_ptr<const WorldSpec> spec;
  std::unique_ptr<Team> team;  // null: the world's own
  std::unique_ptr<Episode> make() {
    return team ? std::make_unique<Episode>(*spec, std::move(team))
                : std::make_unique<Episode>(*spec);
  }
};
EpisodeSetup episode_setup(const WorldHandle& world, std::optional<uint64_t> seed,
                           pybind11::object team);

class PyEpisode {
 public:
  PyEpisode(const WorldHandle& world, std::optional<uint64_t> seed, pybind11::object team);

  Episode& episode() { return *episode_; }
  const Episode& episode() const { return *episode_; }
  const WorldSpec& spec() const { return *spec_; }
  const LastTick& last() const { return last_; }
  PySnapshot snapshot() const;
  void restore(const PySnapshot& s);
  // Ticks the episode (n ticks, or to its end with `to_end`), checking Python's signals.
  // While it ticks, its Python strategies run (a team's decide(), a controller's, an
  // evader's): a callback that steps, runs, restores or snapshots this same episode would
  // change the episode under the tick that is running (a use-after-free), so each of those
  // raises RuntimeError instead (require_idle). A tick that an exception cut short leaves the
  // episode unusable (RuntimeError) until a restore.
  void advance(int n, bool to_end);
  void require_idle(const char* what) const;

 private:
  bool ticking_ = false;
  bool broken_ = false;  // an exception left a tick half done: only restore() goes on
  std::shared_ptr<const WorldSpec> spec_;  // outlives the episode
  LastTick last_;
  std::unique_ptr<Episode> episode_;
};

// Episode::run() in slices, checking for Python signals between them, so Ctrl-C stops a long
// run with KeyboardInterrupt (the episode is then unfinished). The ticks are the same.
Outcome run_interruptibly(Episode& e);

// State names as trace.csv writes them: robots in file order, then the evader.
std::vector<std::string> state_names(const WorldSpec& spec, const SimState& s, const TickRecord& t);

void bind_episode(pybind11::module_& m);

}  // namespace hunt::python
