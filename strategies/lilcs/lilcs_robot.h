// One LILCS robot (lilcs §II): its own state machine over what it alone perceives.
//
// Structural locality: decide() receives a LocalView — its own scan and the robots and
// evader it sees, in its own polar frame Σ_i (include/hunt/observation.h holds no world coordinate)
// — and its own random stream (the coin of the search turn, which carries no information).
// The object is built from numbers only (LilcsParams) and keeps nothing but what it derived
// from its own past views, carried through its own motion. It returns a command in Σ_i.
// There is no channel to another robot's object: no message, no shared state, no global frame.
//
// States (m_state): 1 search, 2 pursue, 3 catch, 4 predict. Per tick:
//   evader not seen:  pursue/catch → predict (k = 1);  predict: k++, k > step_predict → search;
//                     search stays search
//   evader seen:      catch held while fewer than step_catch catch ticks have passed (no
//                     re-judging, B2/B8b); otherwise the catch judgement → catch or pursue.
//                     This also covers search → pursue on sighting and predict → pursue/catch.
// Labels such as (B2) are the decisions listed in docs/decisions.md.
#pragma once

#include <optional>
#include <string>

#include "hunt/decision.h"
#include "hunt/observation.h"
#include "hunt/rng.h"
#include "strategies/lilcs/catch_condition.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/local_prediction.h"

namespace hunt::lilcs {

enum class State { Search = 1, Pursue = 2, Catch = 3, Predict = 4 };
const char* state_name(State s);  // "search", "pursue", "catch", "predict"

struct RobotDecision {
  Command command;  // Position or Direction, in Σ_i
  State state = State::Search;
  std::optional<Vec2> ideal;  // ideal position in Σ_i (none while searching)
  int n_gamma = 0;            // N_Γi (0 when the evader is not seen)
  int n_pi = 0;               // n_Πi (0 when the evader is not seen)
  double d_ce = -1.0;         // distance to the evader, −1 when not seen
  int partner = 0;            // R_min's id when cooperating (pursue Step 3, catch N_Γi = 1)
};

// How often the robot went through the prediction branches (summary.json).
struct RobotStats {
  int predict_entries = 0;     // pursue/catch → predict
  int predict_recoveries = 0;  // predict → pursue/catch (found again by prediction)
  int predict_expiries = 0;    // predict → search (prediction of no use)
  int catch_judgements = 0;    // judgements that answered "catch"
};

class LilcsRobot {
 public:
  explicit LilcsRobot(const LilcsParams& params) : p_(params) {}

  RobotDecision decide(const LocalView& view, Rng& rng);

  State state() const { return state_; }
  const LocalPrediction& memory() const { return memory_; }
  const RobotStats& stats() const { return stats_; }

 private:
  RobotDecision search(const LocalView& view, Rng& rng) const;
  RobotDecision predict(const LocalView& view);
  RobotDecision chase(const LocalView& view);

  LilcsParams p_;
  State state_ = State::Search;
  int catch_ticks_ = 0;     // ticks spent in catch since the last judgement
  int predict_ticks_ = 0;   // k: ticks of the current prediction
  LocalPrediction memory_;  // the last sighting, or the supposed position, in Σ_i
  RobotStats stats_;
};

}  // namespace hunt::lilcs
