// The task model M = (E_s, E_c, Q_st, σ) of bcsla §3: four group states,
// the events esc1..esc6 evaluated once per step, and the paper's transition map σ.
// Labels such as (A1) are the decisions listed in docs/decisions.md.
#pragma once

namespace hunt::bcsla {

// Q_st: q1 dispersion-random-search, q2 surrounding, q3 catch, q4 prediction.
enum class GroupState { Search, Surround, Catch, Predict };

// The trace.csv names: "search", "surround", "catch", "predict".
const char* state_name(GroupState q);

// E' ⊂ E = {esc1..esc6} for one step.
struct Events {
  bool esc1 = false;  // no normal robot sees the evader
  bool esc2 = false;  // at least one normal robot sees it
  bool esc3 = false;  // the shrink condition holds (angle AND distance constraint)
  bool esc4 = false;  // the shrink condition does not hold
  bool esc5 = false;  // q4: seen again within N_prediction steps of entering q4
  bool esc6 = false;  // q4: not seen within N_prediction steps
};

// Builds E' in state q. `shrink` is §4.2.2 for the current leader (only read with a sighting).
// `k` is the prediction counter of q4 for this step: reset to 0 on entering q4 and
// incremented at each later unseen step; esc6 fires when it reaches N_prediction, so q4
// lasts N_prediction steps at most (q4 stays while unseen and k < N_prediction).
Events make_events(GroupState q, bool seen, bool shrink, int k, int n_prediction);

// σ(q_s, E') = q_p, exactly the paper's transitions; every other pair is a self-loop:
//   q1 {esc2, esc4} → q2    q1 {esc2, esc3} → q3    q2 {esc2, esc3} → q3
//   q2 {esc1} → q4          q4 {esc5, esc4} → q2    q4 {esc5, esc3} → q3    q4 {esc6} → q1
// q3 has no exit (A1: it lasts until capture). `catch_exit` enables A1's optional
// robustness extension, which is not from the paper: q3 {esc1} → q4, as from q2.
GroupState sigma(GroupState q, const Events& e, bool catch_exit = false);

}  // namespace hunt::bcsla
