// Labels such as (B2) are the decisions listed in docs/decisions.md.
#include "strategies/lilcs/lilcs_robot.h"

#include "strategies/lilcs/catch_motion.h"
#include "strategies/lilcs/neighbourhood.h"
#include "strategies/lilcs/pursue.h"
#include "strategies/safety_motion.h"

namespace hunt::lilcs {

const char* state_name(State s) {
  switch (s) {
    case State::Search:
      return "search";
    case State::Pursue:
      return "pursue";
    case State::Catch:
      return "catch";
    case State::Predict:
      return "predict";
  }
  return "?";
}

RobotDecision LilcsRobot::decide(const LocalView& view, Rng& rng) {
  // Whatever it remembers was expressed in last tick's frame: follow its own motion.
  memory_.carry(view.last_beta, view.last_step);

  if (!view.evader) {
    if (state_ == State::Pursue || state_ == State::Catch) {
      state_ = State::Predict;  // B2: lost during catch predicts too
      predict_ticks_ = 1;
      ++stats_.predict_entries;
    } else if (state_ == State::Predict && ++predict_ticks_ > p_.step_predict) {
      state_ = State::Search;
      ++stats_.predict_expiries;
    }
    return state_ == State::Predict ? predict(view) : search(view, rng);
  }
  if (state_ == State::Predict) ++stats_.predict_recoveries;
  return chase(view);
}

// Search: a random turn of ±α_s (p = ½ each, B3, eq. 1's coin) and a full step, through the
// loop's direction optimization.
RobotDecision LilcsRobot::search(const LocalView& view, Rng& rng) const {
  RobotDecision d;
  d.state = State::Search;
  const double beta = random_turn(p_.alpha_s(), rng);
  d.command = Command::direction(unit(beta), view.max_step);
  return d;
}

// Predict: head for the supposed evader Ê(k) with a full step (B9).
RobotDecision LilcsRobot::predict(const LocalView& view) {
  memory_.advance(view.max_step);  // the evader is assumed as fast as the robot
  RobotDecision d;
  d.state = State::Predict;
  d.ideal = memory_.point();
  d.command = Command::direction(memory_.point(), view.max_step);
  return d;
}

RobotDecision LilcsRobot::chase(const LocalView& view) {
  const Zones zones = Zones::of(p_, view.sensing_range, view.radius);
  const Neighbourhood nb = make_neighbourhood(view, zones.s_max);
  memory_.observe(nb.evader);

  RobotDecision d;
  d.d_ce = nb.d_ce();
  d.n_gamma = nb.n_gamma();
  d.n_pi = static_cast<int>(catch_group(nb, zones.x_near).size());
  if (state_ == State::Catch && catch_ticks_ < p_.step_catch) {
    ++catch_ticks_;  // the catch decision lasts step_catch ticks without re-judging
  } else {
    const CatchJudgement j = judge_catch(nb, zones.x_near);
    if (j.may_catch) {
      state_ = State::Catch;
      catch_ticks_ = 1;
      ++stats_.catch_judgements;
    } else {
      state_ = State::Pursue;
      catch_ticks_ = 0;
    }
  }
  const IdealPosition ideal =
      state_ == State::Catch ? catch_position(nb, zones) : pursue_position(nb, zones);
  d.state = state_;
  d.ideal = ideal.p;
  d.partner = ideal.partner;
  d.command = Command::position(ideal.p);
  return d;
}

}  // namespace hunt::lilcs
