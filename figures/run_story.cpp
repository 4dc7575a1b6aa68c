#include "figures/run_story.h"

#include <algorithm>
#include <map>

namespace hunt::figures {

namespace {

// A verb for one robot (singular) or several (plural): "searches" / "search".
std::string v(const std::string& base, bool plural) {
  if (plural) return base;
  if (base == "is") return "is";
  const size_t n = base.size();
  if (n >= 2 && (base.compare(n - 2, 2, "ch") == 0 || base.compare(n - 2, 2, "sh") == 0))
    return base + "es";
  return base + "s";
}

std::string be(bool plural) { return plural ? "are" : "is"; }

std::string step_text(int s) { return "step " + std::to_string(s); }

// "searching since step 1": a robot's state as a participle, for a span under way.
std::string participle(const std::string& state) {
  if (state == "search") return "searching";
  if (state == "pursue") return "pursuing T";
  if (state == "surround") return "surrounding T";
  if (state == "catch") return "catching T";
  if (state == "predict") return "predicting where T is";
  if (state == "failed") return "failed";
  return "in state " + state;
}

// "searches", "pursues T", ...: a robot's state in the present tense.
std::string present(const std::string& state, bool plural) {
  if (state == "search") return v("search", plural);
  if (state == "pursue" || state == "surround" || state == "catch") return v(state, plural) + " T";
  if (state == "predict") return v("predict", plural) + " where T is";
  if (state == "failed") return be(plural) + " failed and stopped";
  if (state == "start") return be(plural) + " at the start";
  return be(plural) + " in state " + state;
}

// One robot's part of a story: an optional opening for a span under way at the window's
// start ("searching since step 1") and one clause per span beginning in the window.
struct Told {
  std::string lead;
  std::vector<std::string> clauses;
  bool operator==(const Told& o) const { return lead == o.lead && clauses == o.clauses; }
};

// The clauses of one robot's spans beginning in [from, to] (see story()).
Told tell(const std::vector<StateSpan>& spans, int from, int to, int last, bool plural,
          const StoryOptions& o) {
  Told t;
  bool had_target = false, target_in_window = false;
  for (size_t k = 0; k < spans.size(); ++k) {
    const StateSpan& sp = spans[k];
    if (sp.from < from) {
      had_target = had_target || on_target(sp.state);
      if (sp.to >= from && on_target(sp.state)) target_in_window = true;
      continue;
    }
    if (sp.from > to) break;
    const std::string prev = k > 0 ? spans[k - 1].state : "";
    bool seen_before = false;
    for (size_t j = 0; j < k; ++j) seen_before = seen_before || on_target(spans[j].state);
    const bool ends_run = o.to_the_end && k + 1 == spans.size() && sp.to == last;
    const std::string a = step_text(sp.from);
    std::string c;
    if (sp.state == "search") {
      if (prev.empty())
        c = v("search", plural) + " from " + a;
      else if (prev == "predict")
        c = v("return", plural) + " to search at " + a;
      else
        c = v("search", plural) + " again from " + a;
      if (ends_run && sp.to > sp.from) c += " until the end (" + step_text(sp.to) + ")";
    } else if (sp.state == "pursue" || sp.state == "surround") {
      if (prev.empty())
        c = v(sp.state, plural) + " T from " + a;
      else if (prev == "predict")
        c = v("find", plural) + " T again at " + a + " and " + v(sp.state, plural) + " it";
      else if (on_target(prev))
        c = v(sp.state, plural) + " T again from " + a;
      else
        c = v("find", plural) + " T" + (seen_before ? " again" : "") + " at " + a + " and " +
            v(sp.state, plural) + " it";
    } else if (sp.state == "catch") {
      if (prev.empty())
        c = v("catch", plural) + " T from " + a;
      else if (on_target(prev))
        c = v("catch", plural) + " from " + a;
      else
        c = v("find", plural) + " T" + (seen_before || prev == "predict" ? " again" : "") + " at " +
            a + " and " + v("catch", plural) + " from there";
    } else if (sp.state == "predict") {
      const std::string until = ends_run ? "the end (" + step_text(sp.to) + ")" : step_text(sp.to);
      if (on_target(prev))
        c = v("lose", plural) + " T at " + a + " and " + v("predict", plural) + " until " + until;
      else
        c = v("predict", plural) + " from " + a + " until " + until;
    } else if (sp.state == "failed") {
      c = v("fail", plural) + " at " + a + " and " + v("stop", plural) + o.failed_where;
    } else if (sp.state == "start") {
      continue;
    } else {
      c = be(plural) + " in state " + sp.state + " from " + a;
    }
    target_in_window = target_in_window || on_target(sp.state);
    // The span under way when the window opens, if it began before.
    if (t.clauses.empty() && o.ongoing && k > 0 && spans[k - 1].from < from &&
        spans[k - 1].state != "start")
      t.lead = participle(spans[k - 1].state) + " since " + step_text(spans[k - 1].from);
    t.clauses.push_back(c);
  }
  if (t.clauses.empty() && o.ongoing) {
    // Nothing begins in the window: the state the robot stays in.
    if (const StateSpan* sp = span_at(spans, from); sp && sp->state != "start") {
      const bool to_end = sp->to >= to && sp->to == last;
      if (sp->state == "failed")
        t.clauses.push_back(be(plural) + " failed and stopped since " + step_text(sp->from));
      else
        t.clauses.push_back(present(sp->state, plural) + " from " + step_text(sp->from) +
                            (to_end ? " until the end" : ""));
    }
  }
  if (!t.clauses.empty() && to >= last && had_target && !target_in_window &&
      (spans.empty() || spans.back().state != "failed"))
    t.clauses.back() += " and " + std::string(plural ? "never see" : "never sees") + " T again";
  return t;
}

std::string join_clauses(const std::vector<std::string>& cs) {
  std::string s;
  for (size_t i = 0; i < cs.size(); ++i) {
    if (i > 0) s += i + 1 == cs.size() ? ", then " : ", ";
    s += cs[i];
  }
  return s;
}

}  // namespace

std::vector<std::vector<StateSpan>> state_spans(const FigureRun& run) {
  const size_t n = run.spec.robots.size();
  std::vector<std::vector<StateSpan>> out(n);
  int prev_step = -1;
  for (const auto& s : run.steps) {
    if (s.frame.step == 0) continue;
    for (size_t i = 0; i < n; ++i) {
      const auto& a = s.frame.agents.at(i);
      const std::string st = a.failed ? std::string("failed") : a.state;
      auto& sp = out[i];
      if (!sp.empty() && sp.back().state == st && sp.back().to == prev_step)
        sp.back().to = s.frame.step;
      else
        sp.push_back({st, s.frame.step, s.frame.step});
    }
    prev_step = s.frame.step;
  }
  return out;
}

const StateSpan* span_at(const std::vector<StateSpan>& spans, int step) {
  for (const auto& s : spans)
    if (s.from <= step && step <= s.to) return &s;
  return nullptr;
}

bool on_target(const std::string& state) {
  return state == "pursue" || state == "surround" || state == "catch";
}

std::string number_word(int n) {
  static const char* const w[] = {"zero",  "one",   "two",  "three", "four",   "five",  "six",
                                  "seven", "eight", "nine", "ten",   "eleven", "twelve"};
  return n >= 0 && n <= 12 ? w[n] : std::to_string(n);
}

std::string join_and(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) s += i + 1 == parts.size() ? " and " : ", ";
    s += parts[i];
  }
  return s;
}

std::string robots_text(const std::vector<int>& ids) {
  std::vector<std::string> p;
  for (int id : ids) p.push_back(std::to_string(id));
  return (ids.size() == 1 ? "robot " : "robots ") + join_and(p);
}

std::string story(const FigureRun& run, int from, int to, const StoryOptions& o) {
  std::vector<int> all(run.spec.robots.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return story(run, from, to, all, o);
}

std::string story(const FigureRun& run, int from, int to, const std::vector<int>& robots,
                  const StoryOptions& o) {
  const auto spans = state_spans(run);
  const int last = last_recorded_step(run);
  // Robots with the same clauses are told together, in the order of their first member.
  std::vector<std::pair<Told, std::vector<int>>> groups;  // singular text -> robot indices
  for (int i : robots) {
    const Told t = tell(spans.at(i), from, to, last, false, o);
    if (t.clauses.empty()) continue;
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == t; });
    if (it == groups.end())
      groups.push_back({t, {i}});
    else
      it->second.push_back(i);
  }
  std::string s;
  for (const auto& [told, members] : groups) {
    std::vector<int> ids;
    for (int i : members) ids.push_back(run.spec.robots[i].id);
    const Told t =
        members.size() > 1 ? tell(spans.at(members.front()), from, to, last, true, o) : told;
    if (!s.empty()) s += "; ";
    s += robots_text(ids) + (t.lead.empty() ? " " : ", " + t.lead + ", ") + join_clauses(t.clauses);
  }
  return s;
}

std::string states_at(const FigureRun& run, int step) {
  std::vector<int> all(run.spec.robots.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return states_at(run, step, all);
}

std::string states_at(const FigureRun& run, int step, const std::vector<int>& robots) {
  const auto spans = state_spans(run);
  std::vector<std::pair<std::string, std::vector<int>>> groups;  // state -> robot indices
  for (int i : robots) {
    const StateSpan* sp = span_at(spans[i], step);
    const std::string st = sp ? sp->state : run.at_step(step).frame.agents.at(i).state;
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == st; });
    if (it == groups.end())
      groups.push_back({st, {i}});
    else
      it->second.push_back(i);
  }
  std::vector<std::string> parts;
  for (const auto& [st, members] : groups) {
    std::vector<int> ids, since;
    for (int i : members) {
      ids.push_back(run.spec.robots[i].id);
      if (const StateSpan* sp = span_at(spans[i], step)) since.push_back(sp->from);
    }
    std::string p = robots_text(ids) + " " + present(st, members.size() > 1);
    if (since.size() == members.size() && !since.empty()) {
      const bool same =
          std::all_of(since.begin(), since.end(), [&](int s) { return s == since.front(); });
      std::vector<std::string> ss;
      for (int s : since) ss.push_back(std::to_string(s));
      p += same ? " (since " + step_text(since.front()) + ")"
                : " (since steps " + join_and(ss) + ")";
    }
    parts.push_back(p);
  }
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : "") + parts[i];
  return s;
}

std::string states_in_brief(const FigureRun& run, int step) {
  const auto& f = run.at_step(step).frame;
  std::vector<std::pair<std::string, std::vector<int>>> groups;  // state -> robot ids
  for (size_t i = 0; i < run.spec.robots.size(); ++i) {
    const std::string st = f.agents.at(i).failed ? std::string("failed") : f.agents.at(i).state;
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == st; });
    if (it == groups.end())
      groups.push_back({st, {run.spec.robots[i].id}});
    else
      it->second.push_back(run.spec.robots[i].id);
  }
  std::stable_partition(groups.begin(), groups.end(),
                        [](const auto& g) { return on_target(g.first) || g.first == "predict"; });
  std::vector<std::string> parts;
  for (const auto& [st, ids] : groups) {
    const bool plural = ids.size() > 1;
    const std::string verb = st == "failed"  ? be(plural) + " failed"
                             : st == "start" ? be(plural) + " at the start"
                                             : v(st, plural);
    parts.push_back(robots_text(ids) + " " + verb);
  }
  return join_and(parts);
}

std::vector<int> robots_in(const FigureRun& run, const std::string& state, int step) {
  std::vector<int> ids;
  const auto& f = run.at_step(step).frame;
  for (size_t i = 0; i < run.spec.robots.size(); ++i) {
    const std::string st = f.agents.at(i).failed ? std::string("failed") : f.agents.at(i).state;
    if (st == state) ids.push_back(run.spec.robots[i].id);
  }
  return ids;
}

std::optional<std::pair<int, int>> first_failure(const FigureRun& run) {
  for (const auto& s : run.steps)
    for (size_t i = 0; i < run.spec.robots.size(); ++i)
      if (s.frame.agents.at(i).failed) return std::make_pair(static_cast<int>(i), s.frame.step);
  return std::nullopt;
}

int last_recorded_step(const FigureRun& run) {
  return run.steps.empty() ? 0 : run.steps.back().frame.step;
}

std::string ending_text(const FigureRun& run) {
  if (run.result.capture_step) return "T is captured at " + step_text(*run.result.capture_step);
  return "the run ends at " + step_text(run.result.steps) + " without a capture (" +
         to_string(run.result.outcome) + ")";
}

}  // namespace hunt::figures
