// The task model M: every transition of σ, from driven sequences of events.
// Labels such as (A1) are the decisions listed in docs/decisions.md.
#include "strategies/bcsla/task_model.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hunt::bcsla {
namespace {

using Q = GroupState;

TEST(TaskModel, StateNamesAreTheTraceNames) {
  EXPECT_STREQ(state_name(Q::Search), "search");
  EXPECT_STREQ(state_name(Q::Surround), "surround");
  EXPECT_STREQ(state_name(Q::Catch), "catch");
  EXPECT_STREQ(state_name(Q::Predict), "predict");
}

TEST(TaskModel, EventsAreComplementaryPairs) {
  for (Q q : {Q::Search, Q::Surround, Q::Catch, Q::Predict})
    for (bool seen : {false, true})
      for (bool shrink : {false, true}) {
        const Events e = make_events(q, seen, shrink, 0, 20);
        EXPECT_NE(e.esc1, e.esc2);
        EXPECT_NE(e.esc3, e.esc4);
        EXPECT_EQ(e.esc2, seen);
        EXPECT_EQ(e.esc3, shrink);
        if (q != Q::Predict) {
          EXPECT_FALSE(e.esc5 || e.esc6);
        }
      }
  // q4: esc5 when seen; esc6 when unseen and k reached N_prediction.
  EXPECT_TRUE(make_events(Q::Predict, true, false, 5, 20).esc5);
  EXPECT_FALSE(make_events(Q::Predict, false, false, 19, 20).esc6);
  EXPECT_TRUE(make_events(Q::Predict, false, false, 20, 20).esc6);
  EXPECT_FALSE(make_events(Q::Predict, true, false, 20, 20).esc6);
}

// Each row: the state, the events (seen, shrink, k) and the state σ gives.
struct Row {
  Q from;
  bool seen, shrink;
  int k;
  Q to;
};

TEST(TaskModel, EveryTransitionOfThePaper) {
  const int np = 20;
  const std::vector<Row> rows = {
      // σ(q1, {esc2, esc4}) = q2, σ(q1, {esc2, esc3}) = q3; q1 stays on esc1.
      {Q::Search, true, false, 0, Q::Surround},
      {Q::Search, true, true, 0, Q::Catch},
      {Q::Search, false, false, 0, Q::Search},
      {Q::Search, false, true, 0, Q::Search},
      // σ(q2, {esc2, esc3}) = q3, σ(q2, {esc1}) = q4; q2 stays on {esc2, esc4}.
      {Q::Surround, true, true, 0, Q::Catch},
      {Q::Surround, false, false, 0, Q::Predict},
      {Q::Surround, false, true, 0, Q::Predict},
      {Q::Surround, true, false, 0, Q::Surround},
      // q3 has no exit (A1).
      {Q::Catch, false, false, 0, Q::Catch},
      {Q::Catch, true, false, 0, Q::Catch},
      {Q::Catch, true, true, 0, Q::Catch},
      // σ(q4, {esc5, esc4}) = q2, σ(q4, {esc5, esc3}) = q3, σ(q4, {esc6}) = q1; q4 stays
      // while unseen and k < N_prediction.
      {Q::Predict, true, false, 3, Q::Surround},
      {Q::Predict, true, true, 3, Q::Catch},
      {Q::Predict, true, false, np, Q::Surround},
      {Q::Predict, false, false, np, Q::Search},
      {Q::Predict, false, false, np - 1, Q::Predict},
      {Q::Predict, false, true, 0, Q::Predict},
  };
  for (const Row& r : rows)
    EXPECT_EQ(sigma(r.from, make_events(r.from, r.seen, r.shrink, r.k, np)), r.to)
        << state_name(r.from) << " seen=" << r.seen << " shrink=" << r.shrink << " k=" << r.k;
}

TEST(TaskModel, CatchExitIsTheOptionalExtensionOnly) {
  EXPECT_EQ(sigma(Q::Catch, make_events(Q::Catch, false, false, 0, 20), true), Q::Predict);
  EXPECT_EQ(sigma(Q::Catch, make_events(Q::Catch, true, false, 0, 20), true), Q::Catch);
  // It changes nothing else.
  EXPECT_EQ(sigma(Q::Surround, make_events(Q::Surround, true, false, 0, 20), true), Q::Surround);
  EXPECT_EQ(sigma(Q::Search, make_events(Q::Search, false, false, 0, 20), true), Q::Search);
}

TEST(TaskModel, ADrivenSequenceVisitsEveryState) {
  // One hunt: search, detection, lost, predicted, found again, shrink, lost in catch.
  // Per step: seen, shrink. The counter k follows the team's rule (0 on entering q4,
  // +1 per unseen step in q4).
  const int np = 3;
  struct Step {
    bool seen, shrink;
  };
  const std::vector<Step> steps = {
      {false, false}, {false, false},                                  // q1, q1
      {true, false},  {true, false},                                   // → q2, q2
      {false, false}, {false, false},                                  // → q4 (k 0), q4 (k 1)
      {true, false},                                                   // → q2 (esc5, esc4)
      {false, false}, {false, false}, {false, false}, {false, false},  // → q4 k 0, 1, 2, → q1 (k 3)
      {true, true},                   // → q3 directly (esc2, esc3)
      {false, false}, {true, false},  // q3, q3 (no exit)
  };
  const std::vector<Q> want = {Q::Search,  Q::Search,   Q::Surround, Q::Surround, Q::Predict,
                               Q::Predict, Q::Surround, Q::Predict,  Q::Predict,  Q::Predict,
                               Q::Search,  Q::Catch,    Q::Catch,    Q::Catch};
  Q q = Q::Search;
  int k = 0;
  std::vector<Q> got;
  for (const Step& s : steps) {
    const int k_next = q == Q::Predict ? k + 1 : 0;
    const Q next = sigma(q, make_events(q, s.seen, s.shrink, k_next, np));
    k = next == Q::Predict ? (q == Q::Predict ? k_next : 0) : 0;
    q = next;
    got.push_back(q);
  }
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace hunt::bcsla
