#include "strategies/lilcs/lilcs_team.h"

#include <utility>

namespace hunt::lilcs {

AgentDecision LilcsController::decide(const LocalView& view, Rng& rng) {
  RobotDecision r = robot_.decide(view, rng);
  AgentDecision d;
  d.id = view.self;
  d.command = std::move(r.command);
  d.state = state_name(r.state);
  d.ideal = r.ideal;  // Σ_i; the loop converts it to the world for the trace only
  d.extra = {static_cast<double>(static_cast<int>(r.state)), static_cast<double>(r.n_gamma),
             static_cast<double>(r.n_pi), r.d_ce, static_cast<double>(r.partner)};
  return d;
}

std::unique_ptr<RobotController> LilcsTeam::make_controller(int) const {
  return std::make_unique<LilcsController>(p_);
}

std::vector<std::string> LilcsTeam::extra_columns() const {
  return {"m_state", "n_gamma", "n_pi", "d_ce", "partner"};
}

std::optional<SummaryBlock> LilcsTeam::summary_block() const {
  RobotStats sum;
  for (const auto& [id, c] : controllers()) {
    const RobotStats& s = static_cast<const LilcsController*>(c)->robot().stats();
    sum.predict_entries += s.predict_entries;
    sum.predict_recoveries += s.predict_recoveries;
    sum.predict_expiries += s.predict_expiries;
    sum.catch_judgements += s.catch_judgements;
  }
  SummaryBlock b;
  b.name = "lilcs";
  b.values = {{"predict_entries", static_cast<double>(sum.predict_entries), true, false},
              {"predict_recoveries", static_cast<double>(sum.predict_recoveries), true, false},
              {"predict_expiries", static_cast<double>(sum.predict_expiries), true, false},
              {"catch_judgements", static_cast<double>(sum.catch_judgements), true, false}};
  return b;
}

const LilcsRobot* LilcsTeam::robot(int id) const {
  const RobotController* c = find_controller(id);
  return c ? &static_cast<const LilcsController*>(c)->robot() : nullptr;
}

}  // namespace hunt::lilcs
