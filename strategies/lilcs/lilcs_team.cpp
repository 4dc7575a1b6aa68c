#include "strategies/lilcs/lilcs_team.h"

#include <stdexcept>
#include <utility>

namespace hunt::lilcs {

AgentDecision LilcsTeam::decide_local(const LocalView& view, Rng& rng) {
  auto it = robots_.try_emplace(view.self, p_).first;
  RobotDecision r = it->second.decide(view, rng);
  AgentDecision d;
  d.id = view.self;
  d.command = std::move(r.command);
  d.state = state_name(r.state);
  d.ideal = r.ideal;  // Σ_i; the loop converts it to the world for the trace only
  d.extra = {static_cast<double>(static_cast<int>(r.state)), static_cast<double>(r.n_gamma),
             static_cast<double>(r.n_pi), r.d_ce, static_cast<double>(r.partner)};
  return d;
}

TeamDecision LilcsTeam::decide(const TeamView&, RngStreams&) {
  throw std::logic_error("lilcs decides per robot from local views only (ViewKind::Local)");
}

std::vector<std::string> LilcsTeam::extra_columns() const {
  return {"m_state", "n_gamma", "n_pi", "d_ce", "partner"};
}

std::optional<SummaryBlock> LilcsTeam::summary_block() const {
  RobotStats sum;
  for (const auto& [id, r] : robots_) {
    sum.predict_entries += r.stats().predict_entries;
    sum.predict_recoveries += r.stats().predict_recoveries;
    sum.predict_expiries += r.stats().predict_expiries;
    sum.catch_judgements += r.stats().catch_judgements;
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
  const auto it = robots_.find(id);
  return it == robots_.end() ? nullptr : &it->second;
}

}  // namespace hunt::lilcs
