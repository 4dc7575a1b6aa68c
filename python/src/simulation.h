// `hunt.Simulation`: one episode stepped from Python. It keeps what the last tick decided
// (state names, ideal points, circles, the evader's candidate directions) and every agent's
// path, for states() and render().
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

// A snapshot as Python holds it: the episode's, and what the Simulation keeps beside it.
struct PySnapshot {
  std::shared_ptr<const EpisodeSnapshot> episode;
  LastTick last;
  int tick = 0;
  bool python_team = false;  // taken with a Python team in place of the world's
};

class PySimulation {
 public:
  // `team`: a Python object with decide(view) that replaces the world's team, or None.
  PySimulation(const WorldHandle& world, std::optional<uint64_t> seed, pybind11::object team);

  Episode& episode() { return *episode_; }
  const Episode& episode() const { return *episode_; }
  const WorldSpec& spec() const { return *spec_; }
  const LastTick& last() const { return last_; }
  PySnapshot snapshot() const;
  void restore(const PySnapshot& s);
  // Ticks the episode (n ticks, or to its end with `to_end`), checking Python's signals.
  // While it ticks, the team's decide() runs Python: a callback that steps, runs, restores or
  // snapshots this same simulation would change the episode under the tick that is running
  // (a use-after-free), so each of those raises RuntimeError instead (require_idle). A tick
  // that an exception cut short leaves the simulation unusable (RuntimeError) until a restore.
  void advance(int n, bool to_end);
  void require_idle(const char* what) const;

 private:
  bool python_team_ = false;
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

void bind_simulation(pybind11::module_& m);

}  // namespace hunt::python
