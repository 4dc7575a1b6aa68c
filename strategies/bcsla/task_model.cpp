#include "strategies/bcsla/task_model.h"

namespace hunt::bcsla {

const char* state_name(GroupState q) {
  switch (q) {
    case GroupState::Search:
      return "search";
    case GroupState::Surround:
      return "surround";
    case GroupState::Catch:
      return "catch";
    case GroupState::Predict:
      return "predict";
  }
  return "search";
}

Events make_events(GroupState q, bool seen, bool shrink, int k, int n_prediction) {
  Events e;
  e.esc1 = !seen;
  e.esc2 = seen;
  e.esc3 = shrink;
  e.esc4 = !shrink;
  if (q == GroupState::Predict) {
    e.esc5 = seen;
    e.esc6 = !seen && k >= n_prediction;
  }
  return e;
}

GroupState sigma(GroupState q, const Events& e, bool catch_exit) {
  switch (q) {
    case GroupState::Search:
      if (e.esc2 && e.esc4) return GroupState::Surround;
      if (e.esc2 && e.esc3) return GroupState::Catch;
      return q;
    case GroupState::Surround:
      if (e.esc2 && e.esc3) return GroupState::Catch;
      if (e.esc1) return GroupState::Predict;
      return q;
    case GroupState::Catch:
      if (catch_exit && e.esc1) return GroupState::Predict;
      return q;
    case GroupState::Predict:
      if (e.esc5 && e.esc4) return GroupState::Surround;
      if (e.esc5 && e.esc3) return GroupState::Catch;
      if (e.esc6) return GroupState::Search;
      return q;
  }
  return q;
}

}  // namespace hunt::bcsla
