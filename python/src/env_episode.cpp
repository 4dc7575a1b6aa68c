#include "python/src/env_episode.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "python/src/action_evader.h"
#include "engine/episode_parts.h"
#include "strategies/factory.h"

namespace hunt::python {

EnvEpisode::EnvEpisode(std::shared_ptr<const EnvSetup> setup) : setup_(std::move(setup)) {
  const size_t L = setup_->learners.size();
  stepped_.assign(L, 0);
  active_.assign(L, 0);
  terminated_.assign(L, 0);
  truncated_.assign(L, 0);
  rewards_.assign(L, 0.0);
}

EnvEpisode::~EnvEpisode() = default;
EnvEpisode::EnvEpisode(EnvEpisode&&) noexcept = default;
EnvEpisode& EnvEpisode::operator=(EnvEpisode&&) noexcept = default;

void EnvEpisode::reset(uint64_t seed, int max_cycles) {
  std::shared_ptr<const WorldSpec> spec = setup_->world.spec_for(seed);
  // The strategies refer to the commands and to the spec: the episode goes first.
  episode_.reset();
  evader_ = nullptr;
  spec_ = std::move(spec);
  commands_ = std::make_unique<RobotCommands>(*spec_);
  const EnvSetup& s = *setup_;
  const bool robots_learn =
      std::any_of(s.robot_learns.begin(), s.robot_learns.end(), [](bool b) { return b; });
  std::unique_ptr<Team> team =
      robots_learn ? make_action_team(*spec_, s.robot_learns, s.robot_sight, *commands_) : nullptr;
  std::unique_ptr<EvaderStrategy> evader;
  if (s.evader_learns) {
    auto e = std::make_unique<ActionEvader>(make_evader_strategy(*spec_));
    evader_ = e.get();
    evader = std::move(e);
  }
  episode_ = std::make_unique<Episode>(*spec_, std::move(team), std::move(evader));
  // Nobody snapshots an environment's episode (a pickle replays its actions): keep no call log.
  parts_of(*episode_).world.disable_snapshots();
  seed_ = seed;
  horizon_ = max_cycles > 0 ? std::min(max_cycles, spec_->max_steps) : spec_->max_steps;
  Simulation& sim = *parts_of(*episode_).sim;
  sim.start(nullptr);
  sim.prepare_tick();
  history_.clear();
  history_given_.clear();
  const size_t L = s.learners.size();
  for (size_t i = 0; i < L; ++i) {
    stepped_[i] = terminated_[i] = truncated_[i] = 0;
    rewards_[i] = 0.0;
    active_[i] = !sim.done() && !failed(static_cast<int>(i));
  }
}

bool EnvEpisode::over() const {
  return std::none_of(active_.begin(), active_.end(), [](uint8_t a) { return a != 0; });
}

int EnvEpisode::tick() const { return episode_->state().tick; }

bool EnvEpisode::captured() const { return episode_->outcome() == Outcome::Captured; }

bool EnvEpisode::seen(int learner) const {
  const SimState& st = episode_->state();
  const int a = setup_->learners[learner];
  const int n = setup_->robots();
  if (a < n) return !st.agents[a].failed && st.perception[a].sees_evader;
  for (int i = 0; i < n; ++i)
    if (!st.agents[i].failed && st.perception[i].sees_evader) return true;
  return false;
}

bool EnvEpisode::failed(int learner) const {
  return episode_->state().agents[setup_->learners[learner]].failed;
}

void EnvEpisode::observe(int learner, float* out) const {
  setup_->layouts[learner].fill(*spec_, episode_->state(), horizon_, out);
}

void EnvEpisode::fill_state(float* out) const {
  setup_->state.fill(episode_->state(), horizon_, out);
}

void EnvEpisode::step(const double* actions, const uint8_t* given) {
  if (!episode_) throw std::invalid_argument("reset() before step()");
  if (over()) throw std::invalid_argument("the episode has ended; reset() first");
  const EnvSetup& s = *setup_;
  const size_t L = s.learners.size();
  const int n = s.robots();
  for (size_t i = 0; i < L; ++i)
    if (active_[i] && given[i] &&
        !(std::isfinite(actions[2 * i]) && std::isfinite(actions[2 * i + 1])))
      throw std::invalid_argument("actions: " + s.agent_names[s.learners[i]] +
                                  ": both numbers must be finite");
  for (size_t i = 0; i < L; ++i) {
    const int a = s.learners[i];
    const bool acts = active_[i] && given[i];
    const AgentSpec& agent = a < n ? spec_->robots[a] : spec_->evader;
    const Command c = acts ? local_command(s.mode, s.options.normalize_actions, s.bounds[i],
                                           actions[2 * i], actions[2 * i + 1], agent, spec_->dt)
                           : Command::stay();
    if (a < n)
      commands_->set(a, c);
    else
      evader_->set(c);
    history_.push_back(acts ? actions[2 * i] : 0.0);
    history_.push_back(acts ? actions[2 * i + 1] : 0.0);
    history_given_.push_back(acts ? 1 : 0);
  }
  Simulation& sim = *parts_of(*episode_).sim;
  sim.tick(nullptr);
  sim.prepare_tick();
  const Outcome outcome = sim.state().outcome;
  const bool caught = outcome == Outcome::Captured;
  const double robot_reward = s.options.step_reward + (caught ? s.options.capture_reward : 0.0);
  for (size_t i = 0; i < L; ++i) {
    stepped_[i] = active_[i];
    terminated_[i] = truncated_[i] = 0;
    rewards_[i] = 0.0;
    if (!stepped_[i]) continue;
    // The evader's reward is the opposite of a robot's.
    rewards_[i] = s.learners[i] < n ? robot_reward : -robot_reward;
    if (outcome == Outcome::Timeout)
      truncated_[i] = 1;
    else if (outcome != Outcome::Running)
      terminated_[i] = 1;
    else if (failed(static_cast<int>(i)))
      terminated_[i] = 1;
    else if (sim.state().tick >= horizon_)
      truncated_[i] = 1;
    active_[i] = !(terminated_[i] || truncated_[i]);
  }
}

}  // namespace hunt::python
