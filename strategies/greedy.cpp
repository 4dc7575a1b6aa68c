#include "strategies/greedy.h"

#include <utility>

#include "strategies/safety_motion.h"

namespace hunt {

const schema::ParamTable<GreedyParams>& GreedyParams::table() {
  static const schema::ParamTable<GreedyParams> t = {
      schema::field(&GreedyParams::tau_deg, schema::tau_deg())};
  return t;
}

TeamDecision GreedyTeam::decide(const TeamView& view, RngStreams& rng) {
  TeamDecision out;
  out.team_state = view.evader ? "pursue" : "search";
  for (const RobotObs& r : view.robots) {
    AgentDecision d;
    d.id = r.id;
    if (view.evader) {
      d.command = Command::position(*view.evader);
      d.state = "pursue";
      d.ideal = *view.evader;
    } else {
      // Eq. 1 with b1 = 0: turn the heading by ±τ and take a full step along it.
      const double beta = random_turn(p_.tau(), rng.robot(r.id));
      d.command = Command::direction(unit(r.pose.heading + beta), r.max_step);
      d.state = "search";
    }
    out.robots.push_back(std::move(d));
  }
  return out;
}

}  // namespace hunt
