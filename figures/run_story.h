// What happens in a figure's run, as facts and as text for its caption: each robot's state
// spans (from the recorded frames), and sentences written from them ("robot 1 pursues T from
// step 1, loses T at step 65 and predicts until step 74, ..."). Captions are made of these, so
// every step number and every claim about who does what is the run's own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "figures/figure_run.h"

namespace hunt::figures {

// One stretch of consecutive recorded steps in one state (steps inclusive).
struct StateSpan {
  std::string state;
  int from = 0, to = 0;
};

// Per robot (frame.agents order, the evader left out): its states from step 1 on (step 0 is
// the initial pose, before any decision) to the last recorded step; a failed robot's state is
// "failed".
std::vector<std::vector<StateSpan>> state_spans(const FigureRun& run);

// The span of `spans` holding `step`, or null.
const StateSpan* span_at(const std::vector<StateSpan>& spans, int step);

// A state in which the robot (or its team) has the evader: pursue, surround, catch.
bool on_target(const std::string& state);

// "robot 3", "robots 1 and 2", "robots 1, 2 and 3".
std::string robots_text(const std::vector<int>& ids);
// "one" … "twelve", digits beyond.
std::string number_word(int n);
// "a", "a and b", "a, b and c".
std::string join_and(const std::vector<std::string>& parts);

struct StoryOptions {
  std::string failed_where;  // appended to "fails at step N and stops" (e.g. " at P_1")
  // Open with the state a robot is in at `from` when that span began earlier ("robot 1,
  // searching since step 1, finds T at step 87 ...").
  bool ongoing = true;
  // Say "until the end (step N)" of a last span of search or predict that lasts to the end.
  bool to_the_end = true;
};

// What the robots do in steps [from, to]: one clause per state span beginning there, robots
// with the same clauses told together ("robots 1, 2 and 3 find T at step 1149 and surround it,
// then lose T at step 1150 and predict until step 1169; robot 4 fails at step 420 and
// stops"). A robot that had the evader before `from` and never again until the end says so.
// Robots with nothing to tell are left out; empty when no robot has anything.
std::string story(const FigureRun& run, int from, int to, const StoryOptions& o = {});
// The same for the robots of the given indices only.
std::string story(const FigureRun& run, int from, int to, const std::vector<int>& robots,
                  const StoryOptions& o = {});

// Every robot's state at `step`, robots in the same state together: "robot 1 searches (since
// step 1); robots 2 and 3 pursue T (since steps 11 and 1)".
std::string states_at(const FigureRun& run, int step);
// The same for the robots of the given indices only.
std::string states_at(const FigureRun& run, int step, const std::vector<int>& robots);

// The same in a few words, for a title, the robots that have T or predict it first: "robots 2
// and 3 pursue and robot 1 searches".
std::string states_in_brief(const FigureRun& run, int step);

// The ids of the robots in `state` at `step`.
std::vector<int> robots_in(const FigureRun& run, const std::string& state, int step);

// The first failure of the run: (robot index, step), from the frames.
std::optional<std::pair<int, int>> first_failure(const FigureRun& run);

// The run's last recorded step.
int last_recorded_step(const FigureRun& run);

// "T is captured at step N" or "the run ends at step N without a capture (timeout)".
std::string ending_text(const FigureRun& run);

}  // namespace hunt::figures
