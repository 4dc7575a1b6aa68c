// The `lilcs` team strategy: the loop's Local adapter over one independent LilcsRobot per
// robot id. The loop calls decide_local() once per normal robot with that robot's own
// LocalView and random stream; the adapter only routes the view to the robot object of
// view.self and relabels its answer for the trace. It never receives a TeamView (decide()
// refuses one), and nothing flows from one robot object to another.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/lilcs_robot.h"

namespace hunt::lilcs {

class LilcsTeam final : public TeamStrategy {
 public:
  explicit LilcsTeam(const Params& params) : p_(LilcsParams::from(params)) {}

  ViewKind view_kind() const override { return ViewKind::Local; }
  AgentDecision decide_local(const LocalView& view, Rng& rng) override;
  // LILCS has no global frame: a TeamView is refused (std::logic_error).
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;

  // trace.csv: m_state (1..4), N_Γi, n_Πi, d_ce (−1 when unseen), partner id (0: none).
  std::vector<std::string> extra_columns() const override;
  // summary.json "lilcs": prediction entries / recoveries / expiries and catch judgements,
  // summed over the robots.
  std::optional<SummaryBlock> summary_block() const override;
  std::unique_ptr<TeamStrategy> clone() const override { return std::make_unique<LilcsTeam>(*this); }

  const LilcsParams& params() const { return p_; }
  // The robot object of an id, or null before its first decision.
  const LilcsRobot* robot(int id) const;

 private:
  LilcsParams p_;
  std::map<int, LilcsRobot> robots_;
};

}  // namespace hunt::lilcs
