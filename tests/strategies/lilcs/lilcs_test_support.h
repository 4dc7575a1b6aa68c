// Helpers shared by the LILCS loop tests: a recording wrapper around a Local team strategy,
// a rig that runs a world through the real loop, and trace state sequences.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "engine/run_episode.h"
#include "engine/episode_parts.h"
#include "hunt/episode.h"
#include "strategies/factory.h"

namespace lilcs_test {

// One decision as the strategy returned it, before the loop converts anything: in Σ_i.
struct Logged {
  int tick = 0;
  int id = 0;
  std::string state;
  hunt::Command command;
  hunt::Vec2 ideal = hunt::Vec2::Zero();
  bool has_ideal = false;
};

// A local team that logs what the wrapped team's controllers decide.
class RecordingTeam final : public hunt::LocalTeam {
 public:
  explicit RecordingTeam(std::unique_ptr<hunt::Team> inner)
      : inner_(dynamic_cast<hunt::LocalTeam*>(inner.release())) {}
  std::unique_ptr<hunt::RobotController> make_controller(int id) const override {
    return std::make_unique<LoggingController>(inner_->make_controller(id), log);
  }
  mutable std::vector<Logged> log;

 private:
  class LoggingController final : public hunt::RobotController {
   public:
    LoggingController(std::unique_ptr<hunt::RobotController> inner, std::vector<Logged>& log)
        : inner_(std::move(inner)), log_(log) {}
    hunt::AgentDecision decide(const hunt::LocalView& v, hunt::Rng& rng) override {
      hunt::AgentDecision d = inner_->decide(v, rng);
      log_.push_back({v.tick, v.self, d.state, d.command, d.ideal.value_or(hunt::Vec2::Zero()),
                      d.ideal.has_value()});
      return d;
    }

   private:
    std::unique_ptr<hunt::RobotController> inner_;
    std::vector<Logged>& log_;
  };
  std::unique_ptr<hunt::LocalTeam> inner_;
};

// A world run through the real loop (Box2D, the world's evader, the direction optimizer).
struct Rig {
  explicit Rig(const hunt::WorldSpec& s)
      : episode(s, std::make_unique<RecordingTeam>(hunt::make_team_strategy(s))),
        team(static_cast<RecordingTeam&>(*hunt::parts_of(episode).team)),
        sim(hunt::parts_of(episode).sim.get()) {}
  hunt::Episode episode;
  RecordingTeam& team;
  hunt::Simulation* sim;
};

// Per robot id, the run-length encoded state names of a run: {"search", 1, 12}, ...
struct Span {
  std::string state;
  int from = 0, to = 0;
};
using Sequences = std::map<int, std::vector<Span>>;

inline Sequences sequences(const std::vector<Logged>& log) {
  Sequences s;
  for (const Logged& l : log) {
    auto& v = s[l.id];
    if (!v.empty() && v.back().state == l.state && v.back().to == l.tick - 1)
      v.back().to = l.tick;
    else
      v.push_back({l.state, l.tick, l.tick});
  }
  return s;
}

inline std::string describe(const Sequences& s) {
  std::string out;
  for (const auto& [id, spans] : s) {
    out += "  robot " + std::to_string(id) + ":";
    for (const Span& p : spans)
      out += " " + p.state + "[" + std::to_string(p.from) + "-" + std::to_string(p.to) + "]";
    out += "\n";
  }
  return out;
}

}  // namespace lilcs_test
