// Labels such as (A6) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/bcsla_team.h"

#include <algorithm>
#include <utility>

#include "strategies/bcsla/dispersion_search.h"
#include "strategies/bcsla/leader_selection.h"
#include "strategies/bcsla/shrink_condition.h"

namespace hunt::bcsla {

const schema::ParamTable<BcslaParams>& BcslaParams::table() {
  using namespace schema;
  using P = BcslaParams;
  static const ParamTable<P> t = {
      field(&P::tau_deg, schema::tau_deg()),
      field(&P::r_s, number("r_s", 0.0, true, kInf, false,
                            "besieging circle radius r_s (outflank; bcsla Table I: 2.0)")),
      field(&P::r_c, number("r_c", 0.0, true, kInf, false,
                            "shrunk (catch) circle radius r_c (bcsla Table I: 0.5)")),
      field(&P::k_d, number("k_d", 0.0, true, kInf, false,
                            "distance constraint: every robot within k_d(s_max - 3r) of its r_c "
                            "point (Table I: 0.75)")),
      field(&P::k_as, number("k_as", 0.0, true, 1.0, true,
                             "leader selection: the current leader's d_lm is multiplied by k_as < "
                             "1 (Table I: 0.9)")),
      field(&P::n_prediction, integer("n_prediction", 0, 1e9,
                                      "N_prediction: steps the team predicts the lost evader "
                                      "before searching again (Table I: 20)")),
      field(&P::catch_exit,
            boolean("catch_exit",
                    "not from the paper: leave catch for prediction when the evader is "
                    "lost; 0 = the paper's model, catch lasts until capture")),
  };
  return t;
}

BcslaTeam::BcslaTeam(const Params& params, Variant variant)
    : p_(BcslaParams::from(params)), variant_(variant) {}

TeamDecision BcslaTeam::decide(const TeamView& view, RngStreams& rng) {
  const int n = static_cast<int>(view.robots.size());
  const int tick = view.tick;
  min_normal_ = min_normal_ < 0 ? n : std::min(min_normal_, n);
  if (n < 3 && !below_three_at_) below_three_at_ = tick;

  // Step 2: the normal-robot set. A failed leader drops out and is replaced below.
  std::vector<Member> team;
  team.reserve(view.robots.size());
  for (const RobotObs& r : view.robots) team.push_back({r.id, r.pose.p});
  if (leader_ != 0 && !index_of(team, leader_)) {
    leader_ = 0;
    leader_failed_ = true;
  }
  TeamDecision out;
  if (n == 0) {  // nobody left to decide for
    out.team_state = state_name(state_);
    return out;
  }

  // With fewer than three normal robots no besieging circle exists (the paper assumes
  // N ≥ 3): the remaining robots seize directly, as DS does (catch points at r_c, no
  // shrink test). This is reported in the summary block (below_three_at).
  const bool direct = !variant_.besiege || n < 3;

  // Step 1: the shared sighting. Every sighting is recorded for prediction (§4.5 records
  // in q2; recording at every sighting is a superset, and q4 is entered only from q2 or,
  // with catch_exit, q3, whose last sighting is then the one recorded).
  const bool seen = view.evader.has_value();
  if (seen) {
    if (!first_seen_at_) first_seen_at_ = tick;
    unseen_ = 0;
    if (const auto ref = reference_robot(view.robots, view.evader_seen_by, *view.evader))
      prediction_.record(*view.evader, view.robots[*ref].pose.p, view.robots[*ref].max_step);
  } else {
    ++unseen_;
  }

  // Step 3's evader position: seen, or supposed (A6) when the track is lost in a pursuit
  // state. k_next is q4's counter for this step (0 on entering q4 from q2).
  std::optional<Vec2> centre;
  int k_next = 0;
  if (seen) {
    centre = *view.evader;
  } else if (prediction_.has_record()) {
    if (state_ == GroupState::Surround) {
      centre = prediction_.supposed(0);
    } else if (state_ == GroupState::Predict) {
      k_next = k_ + 1;
      centre = prediction_.supposed(k_next);
    } else if (state_ == GroupState::Catch) {
      ++catch_unseen_steps_;
      // q3 has no exit (A1). Not in the paper: while unseen in q3 the catch points are
      // placed around the supposed position, extrapolated as in q4 (k = 0 on the first
      // unseen step) and held after N_prediction steps. With catch_exit, σ leaves for q4.
      centre = prediction_.supposed(p_.catch_exit ? 0 : std::min(unseen_ - 1, p_.n_prediction));
    }
  }

  // Step 3: leader selection (§4.2.3). The radius is r_s where the targets are on r_s (A5a),
  // r_c in q3 and for direct seizing.
  if (centre) {
    const double r_sel = direct || state_ == GroupState::Catch ? p_.r_c : p_.r_s;
    if (leader_ == 0) {
      // First detection (A5b), or the failed leader is replaced — in every state, q3 too.
      const LeaderChoice c = select_leader(team, *centre, r_sel, p_.k_as, std::nullopt);
      leader_ = team[c.leader].id;
      if (leader_failed_) ++leader_replacements_;
      leader_failed_ = false;
    } else if (variant_.adjust_leader && (state_ != GroupState::Catch || direct)) {
      const LeaderChoice c = select_leader(team, *centre, r_sel, p_.k_as, leader_);
      if (team[c.leader].id != leader_) ++leader_changes_;
      leader_ = team[c.leader].id;
    }
  }

  // Step 4: events and σ. esc3/esc4 are evaluated for the current leader; they matter only
  // with a sighting (every σ entry that reads them also needs esc2 or esc5).
  bool shrink = false;
  if (seen && leader_ != 0) {
    const std::size_t li = *index_of(team, leader_);
    double s_max = view.robots.front().sensing_range, r = view.robots.front().radius;
    for (const RobotObs& o : view.robots) {
      s_max = std::min(s_max, o.sensing_range);  // the team's shortest range, largest radius
      r = std::max(r, o.radius);
    }
    shrink =
        direct || shrink_condition(team, li, *centre, p_.r_c, distance_threshold(p_.k_d, s_max, r));
  }
  const Events events = make_events(state_, seen, shrink, k_next, p_.n_prediction);
  GroupState next = sigma(state_, events, p_.catch_exit);
  if (next != GroupState::Search && !centre) next = GroupState::Search;  // defensive: no position

  if (next != state_) {
    switch (next) {
      case GroupState::Surround:
        ++surround_entries_;
        if (!first_surround_at_) first_surround_at_ = tick;
        break;
      case GroupState::Catch:
        ++catch_entries_;
        if (!first_catch_at_) first_catch_at_ = tick;
        break;
      case GroupState::Predict:
        ++predict_entries_;
        break;
      case GroupState::Search:
        ++search_returns_;
        // The leader is meaningless in q1 (§4.2): an adjusting team chooses afresh at the
        // next detection; a fixed-leader team keeps its leader.
        if (variant_.adjust_leader) leader_ = 0;
        break;
    }
  }
  k_ = next == GroupState::Predict ? (state_ == GroupState::Predict ? k_next : 0) : 0;
  state_ = next;

  // Step 5: the new state's ideal positions.
  out.team_state = state_name(state_);
  out.leader = state_ == GroupState::Search ? 0 : leader_;
  Matching m;
  if (state_ != GroupState::Search) {
    const double r_sc = state_ == GroupState::Catch ? p_.r_c : p_.r_s;  // §4.3–§4.5
    m = angular_matching(team, *index_of(team, leader_), *centre, r_sc);
    out.circles.push_back({*centre, p_.r_s, "r_s"});
    out.circles.push_back({*centre, p_.r_c, "r_c"});
  }
  // Search: one id index per tick, so each robot's nearest seen robot costs what it sees.
  const IdIndex ids = state_ == GroupState::Search ? robot_index(view.robots) : IdIndex();
  for (std::size_t k = 0; k < view.robots.size(); ++k) {
    const RobotObs& r = view.robots[k];
    AgentDecision d;
    d.id = r.id;
    d.state = state_name(state_);
    if (state_ == GroupState::Search) {
      // Eq. 1: an ideal direction with the full step; the trace's ideal is p + v_max·dir.
      const Vec2 dir =
          dispersion_direction(r.pose.p, r.pose.heading, nearest_seen_robot(r, view.robots, ids),
                               p_.tau(), rng.robot(r.id));
      d.command = Command::direction(dir, r.max_step);
      d.ideal = r.pose.p + r.max_step * dir;
      d.extra = {static_cast<double>(n), -1.0};
    } else {
      d.command = Command::position(m.ideal[k]);  // outflank (q2, q4) / catch (q3)
      d.ideal = m.ideal[k];
      d.extra = {static_cast<double>(n), static_cast<double>(m.slot[k])};
    }
    out.robots.push_back(std::move(d));
  }
  return out;
}

std::optional<SummaryBlock> BcslaTeam::summary_block() const {
  SummaryBlock b;
  b.name = "bcsla";
  auto integer = [&b](const char* key, int v) {
    b.values.push_back({key, double(v), true, false});
  };
  auto maybe = [&b](const char* key, const std::optional<int>& v) {
    b.values.push_back({key, v ? double(*v) : 0.0, true, !v.has_value()});
  };
  integer("min_normal_robots", std::max(min_normal_, 0));
  maybe("below_three_at", below_three_at_);
  integer("leader_changes", leader_changes_);
  integer("leader_replacements", leader_replacements_);
  maybe("first_seen_at", first_seen_at_);
  maybe("first_surround_at", first_surround_at_);
  maybe("first_catch_at", first_catch_at_);
  integer("surround_entries", surround_entries_);
  integer("catch_entries", catch_entries_);
  integer("predict_entries", predict_entries_);
  integer("search_returns", search_returns_);
  integer("catch_unseen_steps", catch_unseen_steps_);
  return b;
}

}  // namespace hunt::bcsla
