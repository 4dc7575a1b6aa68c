// Labels such as (A16) are the decisions in docs/decisions.md.
#include "engine/narratives.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>

#include "engine/capture_block.h"

namespace hunt {

namespace {

using StateSet = std::initializer_list<const char*>;

bool in(const std::string& s, StateSet set) {
  return std::any_of(set.begin(), set.end(), [&](const char* x) { return s == x; });
}

// LILCS: the robot has the evader (lilcs §II: pursue, or catch once near).
bool on_evader(const std::string& s) { return s == "pursue" || s == "catch"; }

// BCSLA: the team besieges the evader (bcsla §4.2: surround on r_s, catch on r_c).
bool besieging(const std::string& s) { return s == "surround" || s == "catch"; }
bool catching(const std::string& s) { return s == "catch"; }

std::string step_text(int s) { return "step " + std::to_string(s); }

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

// "robot 3", "robots 1 and 2", "robots 1, 2 and 3" (ids).
std::string robots_text(const std::vector<int>& ids) {
  std::string s = ids.size() == 1 ? "robot " : "robots ";
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i) s += i + 1 == ids.size() ? " and " : ", ";
    s += std::to_string(ids[i]);
  }
  return s;
}

// The robots' states at `step`, robots in the same state together: "robots 1 and 2 in
// search, robot 3 in predict".
std::string states_text(const RunLog& log, const std::vector<int>& idx, int step) {
  std::vector<std::pair<std::string, std::vector<int>>> groups;
  for (int i : idx) {
    const std::string& st = log.state(i, step);
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == st; });
    if (it == groups.end())
      groups.push_back({st, {log.robots[i].id}});
    else
      it->second.push_back(log.robots[i].id);
  }
  std::vector<std::string> parts;
  for (const auto& [st, ids] : groups) parts.push_back(robots_text(ids) + " in " + st);
  return join(parts, ", ");
}

// The first step in [from, last recorded step] where pred(step) holds.
template <class Pred>
std::optional<int> first_step(const RunLog& log, int from, Pred pred) {
  for (int t = std::max(from, 0); t <= log.last_step; ++t)
    if (pred(t)) return t;
  return std::nullopt;
}

// Robot indices not failed at `step`, `skip` left out.
std::vector<int> normal_at(const RunLog& log, int step, int skip = -1) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(log.robots.size()); ++i)
    if (i != skip && !log.failed(i, step)) out.push_back(i);
  return out;
}

NarrativeResult no(std::string why) { return {false, std::move(why)}; }
NarrativeResult yes(const std::vector<std::string>& sequence) {
  return {true, join(sequence, " → ")};
}

std::string outcome_text(const RunLog& log) {
  return std::string("the run ends at ") + step_text(log.last_step) + " with outcome " +
         to_string(log.outcome);
}

// "" when every id is a robot of `spec`, else which are missing.
std::string missing_robots(const WorldSpec& spec, std::initializer_list<int> ids) {
  std::vector<int> missing;
  for (int id : ids)
    if (!spec.robot_by_id(id)) missing.push_back(id);
  return missing.empty() ? "" : "the world has no " + robots_text(missing);
}

// Indices of the given robot ids in the log; empty when one is missing.
std::vector<int> indices(const RunLog& log, std::initializer_list<int> ids) {
  std::vector<int> out;
  for (int id : ids) {
    const int i = log.index_of(id);
    if (i < 0) return {};
    out.push_back(i);
  }
  return out;
}

// ---- bcsla, Simulation 1 (Fig. 5): robustness ----------------------------------------
// The paper: the robots search, find the evader and besiege it; robot 4 becomes
// dysfunctional during the pursuit; the other three re-adjust their besieging points,
// shrink (catch) and capture the evader.
constexpr int kBcslaFailing = 4;

std::string fits_bcsla_sim1(const WorldSpec& spec) {
  if (std::string m = missing_robots(spec, {kBcslaFailing}); !m.empty()) return m;
  return spec.robots.size() >= 2 ? "" : "the world has no robot besides robot 4";
}

NarrativeResult judge_bcsla_sim1(const RunLog& log, const WorldSpec&, const SummaryBlock*) {
  const int f = log.index_of(kBcslaFailing);
  if (f < 0) return no("the run has no robot 4");
  if (log.last_step < 1) return no("the run ends before step 1");
  std::vector<std::string> seq;
  // 1. Every robot starts in search (q1).
  for (int i = 0; i < static_cast<int>(log.robots.size()); ++i)
    if (log.state(i, 1) != "search")
      return no("at step 1 robot " + std::to_string(log.robots[i].id) + " is in " +
                log.state(i, 1) + ", not search");
  seq.push_back("search from step 1");
  // 2. The first sighting turns the team to surround (besiege first).
  const auto seen = first_step(log, 1, [&](int t) {
    for (int i : normal_at(log, t))
      if (log.state(i, t) != "search") return true;
    return false;
  });
  if (!seen) return no("the evader is never seen (search until " + step_text(log.last_step) + ")");
  for (int i : normal_at(log, *seen))
    if (log.state(i, *seen) != "surround")
      return no("at the first sighting (" + step_text(*seen) + ") robot " +
                std::to_string(log.robots[i].id) + " is in " + log.state(i, *seen) +
                ", not surround");
  seq.push_back("surround at " + step_text(*seen) + " (first sighting)");
  // 3. Robot 4 fails during the pursuit (A16): the others besiege on r_s (surround) or predict it,
  // and none has shrunk to catch yet, so the failure changes the besieging points the paper
  // says they re-adjust before they shrink (a failure once the team is in catch tells another
  // story: the capture is under way).
  const std::optional<int>& fail = log.robots[f].failed_at;
  if (!fail)
    return no(log.outcome == Outcome::Captured && log.capture_step
                  ? "the evader is captured at " + step_text(*log.capture_step) +
                        ", before robot 4 fails"
                  : "robot 4 never fails (" + outcome_text(log) + ")");
  const std::vector<int> others = normal_at(log, *fail, f);
  if (others.empty())
    return no("no other robot is normal when robot 4 fails at " + step_text(*fail));
  for (int i : others)
    if (!in(log.state(i, *fail), {"surround", "predict"}))
      return no("robot 4 fails at " + step_text(*fail) + " while " +
                states_text(log, others, *fail) +
                (catching(log.state(i, *fail)) ? " (already shrinking to the capture)" : ""));
  seq.push_back("robot 4 fails at " + step_text(*fail) + " (" + states_text(log, others, *fail) +
                ")");
  // 4. The others keep besieging after the failure.
  // Every robot but 4 not failed at t (at least one) is in a state `ok` accepts.
  const auto all_in = [&log, f](bool (*ok)(const std::string&)) {
    return [&log, f, ok](int t) {
      const std::vector<int> o = normal_at(log, t, f);
      return !o.empty() &&
             std::all_of(o.begin(), o.end(), [&](int i) { return ok(log.state(i, t)); });
    };
  };
  const auto besiege = first_step(log, *fail + 1, all_in(besieging));
  if (!besiege)
    return no("after robot 4 fails at " + step_text(*fail) +
              " the others never surround or catch the evader");
  seq.push_back(states_text(log, normal_at(log, *besiege, f), *besiege) + " at " +
                step_text(*besiege));
  // 5. They shrink to catch.
  const auto caught = first_step(log, *besiege, all_in(catching));
  if (!caught)
    return no("after robot 4 fails the others never all reach catch (" + outcome_text(log) + ")");
  seq.push_back("catch at " + step_text(*caught));
  // 6. Captured — after the failure, since the steps above come after it.
  if (log.outcome != Outcome::Captured || !log.capture_step)
    return no(outcome_text(log) + ", not captured");
  seq.push_back("captured at " + step_text(*log.capture_step));
  return yes(seq);
}

// ---- lilcs, Simulation 1 (Figs 1–2) ---------------------------------------------------
// The paper: initially robot 4 does not see the evader while 1–3 pursue; at ts1 robot 3
// loses it behind the obstacle and predicts, then sees it again; then all four pursue; the
// evader is captured.
std::string fits_lilcs_sim1(const WorldSpec& spec) { return missing_robots(spec, {1, 2, 3, 4}); }

NarrativeResult judge_lilcs_sim1(const RunLog& log, const WorldSpec&, const SummaryBlock*) {
  const std::vector<int> r = indices(log, {1, 2, 3, 4});
  if (r.empty()) return no("the run lacks one of robots 1-4");
  if (log.last_step < 1) return no("the run ends before step 1");
  std::vector<std::string> seq;
  // 1. At step 1 robot 4 searches, robots 1–3 pursue.
  if (log.state(r[3], 1) != "search")
    return no("at step 1 robot 4 is in " + log.state(r[3], 1) + ", not search");
  for (int k = 0; k < 3; ++k)
    if (log.state(r[k], 1) != "pursue")
      return no("at step 1 robot " + std::to_string(k + 1) + " is in " + log.state(r[k], 1) +
                ", not pursue");
  seq.push_back("robot 4 searches and robots 1, 2 and 3 pursue at step 1");
  // 2. Robot 3 loses the evader (pursue → predict), then pursues again (predict → pursue).
  const auto& spans = log.robots[r[2]].spans;
  std::optional<int> lost, back;
  for (size_t k = 1; k < spans.size() && !back; ++k) {
    if (spans[k].state != "predict" || !on_evader(spans[k - 1].state)) continue;
    if (!lost) lost = spans[k].from;
    if (k + 1 < spans.size() && on_evader(spans[k + 1].state)) {
      lost = spans[k].from;
      back = spans[k + 1].from;
    }
  }
  if (!lost) return no("robot 3 never loses the evader (no pursue → predict)");
  if (!back)
    return no("robot 3 loses the evader at " + step_text(*lost) + " and never pursues it again");
  seq.push_back("robot 3 loses the evader at " + step_text(*lost) +
                " (predict) and pursues again at " + step_text(*back));
  // 3. From then on, at some step all four pursue or catch.
  const auto all_on = first_step(log, *back, [&](int t) {
    return std::all_of(r.begin(), r.end(), [&](int i) { return on_evader(log.state(i, t)); });
  });
  if (!all_on) {
    for (int k = 0; k < 4; ++k)
      if (!first_step(log, *back, [&](int t) { return on_evader(log.state(r[k], t)); }))
        return no("robot " + std::to_string(k + 1) + " never pursues or catches from " +
                  step_text(*back) + " on");
    return no("from " + step_text(*back) + " on the four robots never pursue or catch together");
  }
  seq.push_back("all four pursue or catch at " + step_text(*all_on));
  // 4. Captured.
  if (log.outcome != Outcome::Captured || !log.capture_step)
    return no(outcome_text(log) + ", not captured");
  seq.push_back("captured at " + step_text(*log.capture_step));
  return yes(seq);
}

// ---- lilcs, Simulation 2 (Fig. 3): robustness -----------------------------------------
// The paper: robot 2 becomes dysfunctional at P1; robot 1 chases the evader alone; robot 3
// finds it and joins; robots 1 and 3 capture it.
std::string fits_lilcs_sim2(const WorldSpec& spec) { return missing_robots(spec, {1, 2, 3}); }

NarrativeResult judge_lilcs_sim2(const RunLog& log, const WorldSpec&, const SummaryBlock*) {
  const std::vector<int> r = indices(log, {1, 2, 3});
  if (r.empty()) return no("the run lacks one of robots 1-3");
  std::vector<std::string> seq;
  // 1. Robot 2 fails.
  const std::optional<int>& fail = log.robots[r[1]].failed_at;
  if (!fail)
    return no(log.outcome == Outcome::Captured && log.capture_step
                  ? "the evader is captured at " + step_text(*log.capture_step) +
                        ", before robot 2 fails"
                  : "robot 2 never fails (" + outcome_text(log) + ")");
  seq.push_back("robot 2 fails at " + step_text(*fail));
  // 2. The lone chase: robot 1 on the evader, robot 3 not (yet).
  const auto lone = first_step(log, *fail, [&](int t) {
    return !log.failed(r[0], t) && on_evader(log.state(r[0], t)) && !on_evader(log.state(r[2], t));
  });
  if (!lone)
    return no("after robot 2 fails at " + step_text(*fail) +
              " robot 1 never chases the evader without robot 3");
  seq.push_back("robot 1 chases alone from " + step_text(*lone) + " (robot 3 in " +
                log.state(r[2], *lone) + ")");
  // 3. Robot 3 finds the evader and joins.
  const auto join_step =
      first_step(log, *lone + 1, [&](int t) { return on_evader(log.state(r[2], t)); });
  if (!join_step)
    return no("robot 3 never finds the evader after robot 1's lone chase from " + step_text(*lone) +
              " (" + outcome_text(log) + ")");
  seq.push_back("robot 3 joins at " + step_text(*join_step) + " (" + log.state(r[2], *join_step) +
                ")");
  // 4. Captured, with robots 1 and 3 on the evader.
  if (log.outcome != Outcome::Captured || !log.capture_step)
    return no(outcome_text(log) + ", not captured");
  const int c = *log.capture_step;
  for (int k : {0, 2})
    if (!on_evader(log.state(r[k], c)))
      return no("at the capture (" + step_text(c) + ") robot " + std::to_string(k + 1) + " is in " +
                log.state(r[k], c) + ", not pursue or catch");
  seq.push_back("captured at " + step_text(c) + " (" + states_text(log, {r[0], r[2]}, c) + ")");
  return yes(seq);
}

// ---- lilcs, Simulation 3 (Figs 4–5): adaptability ---------------------------------------
// The paper: the evader is moved by hand; the robots that had it (2 and 3) lose it and
// predict; robot 3 re-sights it and pursues, then robots 1 and 2 find it in turn; capture.
const Event* teleport_event(const WorldSpec& spec) {
  for (const Event& e : spec.events)
    if (e.kind == Event::Kind::TeleportEvader) return &e;
  return nullptr;
}

constexpr int kLilcsRefinder = 3;  // the robot that re-sights the evader first

std::string fits_lilcs_sim3(const WorldSpec& spec) {
  if (!teleport_event(spec)) return "the world has no teleport_evader event";
  return missing_robots(spec, {kLilcsRefinder});
}

NarrativeResult judge_lilcs_sim3(const RunLog& log, const WorldSpec& spec, const SummaryBlock*) {
  const Event* ev = teleport_event(spec);
  if (!ev) return no("the world has no teleport_evader event");
  const int at = ev->at;
  if (at < 1 || at > log.last_step)
    return no("the run does not record both sides of the teleport at " + step_text(at));
  const int r3 = log.index_of(kLilcsRefinder);
  if (r3 < 0) return no("the run has no robot 3");
  std::vector<std::string> seq;
  const int n = static_cast<int>(log.robots.size());
  // 1. Every robot that had the evader just before loses it at the teleport, robot 3 too.
  std::vector<int> holders;
  for (int i = 0; i < n; ++i)
    if (on_evader(log.state(i, at - 1))) holders.push_back(i);
  if (holders.empty())
    return no("no robot has the evader at " + step_text(at - 1) + ", before the teleport");
  for (int i : holders)
    if (!in(log.state(i, at), {"predict", "search"}))
      return no("robot " + std::to_string(log.robots[i].id) + " is still in " + log.state(i, at) +
                " at " + step_text(at) + ", after the teleport");
  if (std::find(holders.begin(), holders.end(), r3) == holders.end())
    return no("robot 3 is in " + log.state(r3, at - 1) + " at " + step_text(at - 1) +
              ", before the teleport: it has no evader to re-find");
  seq.push_back("teleport at " + step_text(at) + ": " + states_text(log, holders, at));
  // 2. Afterwards every robot finds it (again), robot 3 strictly before the others (B12).
  std::vector<std::string> found;
  std::vector<int> first(n);
  for (int i = 0; i < n; ++i) {
    const auto t = first_step(log, at + 1, [&](int s) { return on_evader(log.state(i, s)); });
    const bool had = std::find(holders.begin(), holders.end(), i) != holders.end();
    if (!t)
      return no("robot " + std::to_string(log.robots[i].id) + " never finds the evader" +
                (had ? " again" : "") + " after the teleport at " + step_text(at));
    first[i] = *t;
    found.push_back(std::to_string(log.robots[i].id) + " at " + std::to_string(*t));
  }
  for (int i = 0; i < n; ++i)
    if (i != r3 && first[i] <= first[r3])
      return no("robot " + std::to_string(log.robots[i].id) + " finds the evader at " +
                step_text(first[i]) + ", " + (first[i] == first[r3] ? "with" : "before") +
                " robot 3 (" + step_text(first[r3]) + "): robot 3 does not re-find it first");
  seq.push_back("found again by robots " + join(found, ", "));
  // 3. Captured with every robot on the evader.
  if (log.outcome != Outcome::Captured || !log.capture_step)
    return no(outcome_text(log) + ", not captured");
  const int c = *log.capture_step;
  for (int i = 0; i < n; ++i)
    if (!on_evader(log.state(i, c)))
      return no("at the capture (" + step_text(c) + ") robot " + std::to_string(log.robots[i].id) +
                " is in " + log.state(i, c) + ", not pursue or catch");
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  seq.push_back("captured at " + step_text(c) + " (" + states_text(log, all, c) + ")");
  return yes(seq);
}

// ---- ddr, Simulations 1 and 2 ---------------------------------------------------------
// The paper: the DDR aligns once (step (i), Figs 12–15: u4 stays 0 after it), then reaches
// the band by straight sub-motions (step (ii)) only — toward the evader in Simulation 1
// (L 2 → 1.25), away from it in Simulation 2 (L 2 → 3) — and stops at the goal.
std::string fits_ddr(const WorldSpec& spec) {
  return spec.robots.empty() ? "the world has no robot" : "";
}

NarrativeResult judge_ddr(const RunLog& log, const WorldSpec& spec, const SummaryBlock* block,
                          const char* motion) {
  if (log.robots.empty()) return no("the run has no robot");
  std::vector<std::string> seq;
  for (const RobotRun& rr : log.robots) {
    const std::string who = "robot " + std::to_string(rr.id);
    size_t k = 0;
    while (k < rr.spans.size() && rr.spans[k].state == "start") ++k;
    if (k == rr.spans.size()) return no(who + " never decides");
    const LogSpan& align = rr.spans[k];
    if (align.state != "align")
      return no(who + " starts in " + align.state + " at " + step_text(align.from) + ", not align");
    if (k + 1 == rr.spans.size()) return no(who + " never starts a sub-motion after the alignment");
    for (size_t j = k + 1; j < rr.spans.size(); ++j) {
      const LogSpan& sp = rr.spans[j];
      if (sp.state == "align")
        return no(who + " aligns again at " + step_text(sp.from) + " (a second step (i))");
      if (sp.state != motion)
        return no(who + " is in " + sp.state + " at " + step_text(sp.from) + ", not " + motion);
    }
    seq.push_back(who + " aligns at steps " + std::to_string(align.from) + "-" +
                  std::to_string(align.to));
    seq.push_back(std::string(motion) + " at steps " + std::to_string(rr.spans[k + 1].from) + "-" +
                  std::to_string(rr.spans.back().to));
  }
  // The strategy's own count: sub-motions happened and step (i) ran only once.
  if (!block || block->name != "ddr") return no("no ddr summary block");
  const SummaryValue* sub = block->find("submotions");
  if (!sub || sub->null || sub->value < 1) return no("the ddr block counts no sub-motion");
  const SummaryValue* first = block->find("align_time");
  const SummaryValue* total = block->find("align_time_total");
  if (!first || first->null || !total || total->null)
    return no("the ddr block has no alignment time");
  if (std::abs(total->value - first->value) > 0.5 * spec.dt)
    return no("align_time_total " + std::to_string(total->value) + " s exceeds align_time " +
              std::to_string(first->value) + " s: step (i) ran again");
  seq.back() +=
      " (" + std::to_string(static_cast<long long>(std::llround(sub->value))) + " sub-motions)";
  if (log.outcome != Outcome::GoalReached) return no(outcome_text(log) + ", not goal_reached");
  seq.push_back("goal_reached at " + step_text(log.last_step));
  return yes(seq);
}

NarrativeResult judge_ddr_sim1(const RunLog& log, const WorldSpec& spec,
                               const SummaryBlock* block) {
  return judge_ddr(log, spec, block, "approach");
}
NarrativeResult judge_ddr_sim2(const RunLog& log, const WorldSpec& spec,
                               const SummaryBlock* block) {
  return judge_ddr(log, spec, block, "retreat");
}

SummaryValue number(const std::string& key, std::optional<double> v) {
  SummaryValue s;
  s.key = key;
  s.null = !v;
  s.value = v.value_or(0.0);
  return s;
}

}  // namespace

const std::vector<Narrative>& narratives() {
  static const std::vector<Narrative> all = {
      {"bcsla-sim1", "bcsla, Simulation 1 (Fig. 5)", "bcsla", fits_bcsla_sim1, judge_bcsla_sim1},
      {"lilcs-sim1", "lilcs, Simulation 1 (Figs 1-2)", "lilcs", fits_lilcs_sim1, judge_lilcs_sim1},
      {"lilcs-sim2", "lilcs, Simulation 2 (Fig. 3)", "lilcs", fits_lilcs_sim2, judge_lilcs_sim2},
      {"lilcs-sim3", "lilcs, Simulation 3 (Figs 4-5)", "lilcs", fits_lilcs_sim3, judge_lilcs_sim3},
      {"ddr-sim1", "ddr, Simulation 1", "ddr-bounded", fits_ddr, judge_ddr_sim1},
      {"ddr-sim2", "ddr, Simulation 2", "ddr-bounded", fits_ddr, judge_ddr_sim2},
  };
  return all;
}

const Narrative* find_narrative(const std::string& name) {
  for (const Narrative& n : narratives())
    if (n.name == name) return &n;
  return nullptr;
}

std::vector<std::string> narrative_names() {
  std::vector<std::string> out;
  for (const Narrative& n : narratives()) out.push_back(n.name);
  return out;
}

NarrativeResult judge_narrative(const std::string& name, const RunLog& log, const WorldSpec& spec,
                                const SummaryBlock* team_block) {
  const Narrative* n = find_narrative(name);
  if (!n)
    throw std::invalid_argument("unknown narrative '" + name +
                                "' (known: " + join(narrative_names(), ", ") + ")");
  return n->judge(log, spec, team_block);
}

SummaryBlock narrative_block(const RunLog& log, const NarrativeResult& result) {
  SummaryBlock b;
  b.name = "narrative";
  SummaryValue happened;
  happened.key = "happened";
  happened.value = result.happened ? 1.0 : 0.0;
  happened.integer = true;
  b.values.push_back(happened);
  // The same numbers as summary.json's `capture` block (engine/capture_block.h).
  CaptureFacts f;
  if (log.outcome == Outcome::Captured && log.final_geometry) {
    const CaptureGeometry& g = *log.final_geometry;
    std::vector<bool> failed;
    for (size_t i = 0; i < log.robots.size(); ++i)
      failed.push_back(log.failed(static_cast<int>(i), g.step));
    f = capture_facts(g, failed, nullptr);
  }
  b.values.push_back(number("capture_robot_min_distance", f.robot_min_distance));
  b.values.push_back(number("capture_robot_max_distance", f.robot_max_distance));
  b.values.push_back(number("evader_wall_clearance", f.evader_wall_clearance));
  b.values.push_back(number("evader_obstacle_clearance", f.evader_obstacle_clearance));
  return b;
}

}  // namespace hunt
