#include "python/src/action_team.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "hunt/geometry.h"
#include "strategies/factory.h"

namespace hunt::python {

RobotCommands::RobotCommands(const WorldSpec& spec)
    : commands_(spec.robots.size(), Command::stay()) {
  for (size_t i = 0; i < spec.robots.size(); ++i) index_[spec.robots[i].id] = static_cast<int>(i);
}

int RobotCommands::index_of(int robot_id) const {
  const auto it = index_.find(robot_id);
  return it == index_.end() ? -1 : it->second;
}

namespace {

// A learner's decision for a team with a global frame: a target given in the robot's frame is
// put in the world through the pose the team knows (RobotObs::pose, what the loop turns it
// back with).
AgentDecision learner_decision(const RobotObs& r, const Command& local) {
  AgentDecision d;
  d.id = r.id;
  d.state = kActionState;
  d.command = local;
  if (local.kind == Command::Kind::Position) {
    d.command.target = PolarFrame::of_pose(r.pose).to_world(local.target);
    d.ideal = d.command.target;
  }
  return d;
}

// A team with a global frame: the learners' commands, and the world's strategy (when some
// robots are not learning) deciding the others from the same view.
class ActionTeam final : public TeamStrategy {
 public:
  ActionTeam(const RobotCommands& commands, std::vector<bool> learner, std::unique_ptr<Team> world,
             bool sight)
      : commands_(commands), learner_(std::move(learner)), world_(std::move(world)), sight_(sight) {
    if (world_) {
      world_strategy_ = dynamic_cast<TeamStrategy*>(world_.get());
      if (!world_strategy_)
        throw std::logic_error("ActionTeam: the world's team is not a TeamStrategy");
    }
  }

  bool needs_robot_visibility() const override {
    return sight_ || (world_ && world_->needs_robot_visibility());
  }
  bool capture_applies() const override { return !world_ || world_->capture_applies(); }
  Outcome on_timeout() const override { return world_ ? world_->on_timeout() : Outcome::Timeout; }

  TeamDecision decide(const TeamView& view, RngStreams& rng) override {
    TeamDecision d;
    if (world_strategy_) {
      d = world_strategy_->decide(view, rng);
      d.robots.erase(std::remove_if(d.robots.begin(), d.robots.end(),
                                    [&](const AgentDecision& a) { return learns(a.id); }),
                     d.robots.end());
    }
    for (const RobotObs& r : view.robots)
      if (learns(r.id))
        d.robots.push_back(learner_decision(r, commands_.local(commands_.index_of(r.id))));
    return d;
  }

 private:
  bool learns(int id) const {
    const int i = commands_.index_of(id);
    return i >= 0 && learner_[i];
  }

  const RobotCommands& commands_;
  std::vector<bool> learner_;
  std::unique_ptr<Team> world_;
  TeamStrategy* world_strategy_ = nullptr;
  bool sight_ = false;
};

// A learner of a team without communication: its command as given, in its own frame.
class ActionController final : public RobotController {
 public:
  ActionController(const RobotCommands& commands, int index) : commands_(commands), index_(index) {}
  AgentDecision decide(const LocalView& view, Rng& /*rng*/) override {
    AgentDecision d;
    d.id = view.self;
    d.state = kActionState;
    d.command = commands_.local(index_);
    if (d.command.kind == Command::Kind::Position)
      d.ideal = d.command.target;  // the loop puts it in the world
    return d;
  }

 private:
  const RobotCommands& commands_;
  int index_;
};

// The world's team without communication (lilcs), some of whose robots learn: theirs are
// ActionControllers, the others' the world's own controllers.
class ActionLocalTeam final : public LocalTeam {
 public:
  ActionLocalTeam(const RobotCommands& commands, std::vector<bool> learner,
                  std::unique_ptr<Team> world)
      : commands_(commands), learner_(std::move(learner)), world_(std::move(world)) {
    world_local_ = dynamic_cast<LocalTeam*>(world_.get());
    if (!world_local_)
      throw std::logic_error("ActionLocalTeam: the world's team is not a LocalTeam");
  }
  bool capture_applies() const override { return world_->capture_applies(); }
  Outcome on_timeout() const override { return world_->on_timeout(); }
  std::unique_ptr<RobotController> make_controller(int robot_id) const override {
    const int i = commands_.index_of(robot_id);
    if (i >= 0 && learner_[i]) return std::make_unique<ActionController>(commands_, i);
    return world_local_->make_controller(robot_id);
  }

 private:
  const RobotCommands& commands_;
  std::vector<bool> learner_;
  std::unique_ptr<Team> world_;
  LocalTeam* world_local_ = nullptr;
};

}  // namespace

std::unique_ptr<Team> make_action_team(const WorldSpec& spec, const std::vector<bool>& learner,
                                       bool robot_sight, const RobotCommands& commands) {
  const bool all = std::all_of(learner.begin(), learner.end(), [](bool b) { return b; });
  if (all) return std::make_unique<ActionTeam>(commands, learner, nullptr, robot_sight);
  std::unique_ptr<Team> world = make_team_strategy(spec);
  if (dynamic_cast<LocalTeam*>(world.get()))
    return std::make_unique<ActionLocalTeam>(commands, learner, std::move(world));
  return std::make_unique<ActionTeam>(commands, learner, std::move(world), robot_sight);
}

}  // namespace hunt::python
