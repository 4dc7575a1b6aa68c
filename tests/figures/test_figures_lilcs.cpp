// The LILCS figures read back from their draw lists: the state plots of Figs. 2
// and 5 are the m_state column of `hunt run`'s trace.csv, robot by robot and step by step;
// Fig. 3 labels S_1, S_2, S_3, S_T and P_1 where those points are; the Fig. 4 snapshots are at
// the steps their captions name, in order, with the teleport between (b) and (c); Fig. 1 is
// Simulation 1 at step 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "recording/trace_reader.h"
#include "render/scene.h"
#include "figure_test_helpers.h"
#include "render/render_test_helpers.h"

using namespace hunt;
using namespace hunt::render;
using namespace hunt_test;
namespace fs = std::filesystem;

namespace {

hunt::figures::Context ctx() { return figure_context(); }

const hunt::figures::Figure& figure(const std::string& id) { return figure_by_id(id); }

// A figure's caption, written from the runs of the test's worlds.
std::string caption(const std::string& id) { return figure(id).caption.text(ctx()); }

// The text items a reader sees: the white halo copies behind a label are left out.
std::vector<TextItem> texts(const DrawList& d) {
  std::vector<TextItem> out;
  for (const auto& it : d.items())
    if (const auto* t = std::get_if<TextItem>(&it)) {
      const Color& c = t->style.color;
      const bool halo = c.r == 1.0f && c.g == 1.0f && c.b == 1.0f && c.a < 1.0f;
      if (!halo) out.push_back(*t);
    }
  return out;
}

std::vector<TextItem> texts_equal(const DrawList& d, const std::string& s) {
  std::vector<TextItem> out;
  for (const auto& t : texts(d))
    if (t.text == s) out.push_back(t);
  return out;
}

// The scene header's "step N …" (draw_scene's right-hand header text).
std::optional<int> header_step(const DrawList& d) {
  static const std::regex re("^step ([0-9]+) ");
  std::smatch m;
  for (const auto& t : texts(d))
    if (std::regex_search(t.text, m, re)) return std::stoi(m[1]);
  return std::nullopt;
}

// The first "at step N" of a caption.
std::optional<int> caption_step(const std::string& caption) {
  static const std::regex re("at step ([0-9]+)");
  std::smatch m;
  if (std::regex_search(caption, m, re)) return std::stoi(m[1]);
  return std::nullopt;
}

bool has_filled_circle_at(const DrawList& d, const Vec2& px, const Color& fill, double tol = 0.6) {
  for (const auto& it : d.items())
    if (const auto* c = std::get_if<CircleItem>(&it))
      if (c->fill && *c->fill == fill && (c->c - px).norm() < tol) return true;
  return false;
}

// The scene options a figure's draw_scene used, as far as the view depends on them.
SceneOptions scene_options(const DrawList& d) {
  SceneOptions o;
  o.width = d.width();
  o.height = d.height();
  return o;
}

// m_state per robot id and step from a `hunt run` trace.csv: 1..4, 0 for a failed robot,
// absent at step 0 (no decision yet).
std::map<int, std::map<int, int>> trace_states(const std::string& world_file, const TempDir& dir) {
  const Proc p = run_hunt("run " + hunt_test::world(world_file) + " --out " + dir.path().string());
  EXPECT_EQ(p.status, 0) << p.out;
  TraceReader in((dir / "trace.csv").string());
  const auto& cols = in.extra_columns();
  const auto it = std::find(cols.begin(), cols.end(), "m_state");
  EXPECT_NE(it, cols.end());
  const size_t c = static_cast<size_t>(it - cols.begin());
  std::map<int, std::map<int, int>> out;
  std::vector<TraceRow> rows;
  static const char* const names[] = {"failed", "search", "pursue", "catch", "predict"};
  while (in.next_step(rows))
    for (const auto& r : rows) {
      if (r.evader || r.step == 0) continue;
      if (r.failed) {
        EXPECT_EQ(r.state, "failed");
        out[r.agent][r.step] = 0;
        continue;
      }
      const int m = std::stoi(r.extra.at(c));
      EXPECT_GE(m, 1);
      EXPECT_LE(m, 4);
      EXPECT_EQ(r.state, names[m])
          << "robot " << r.agent << " step " << r.step;  // m_state names the state
      out[r.agent][r.step] = m;
    }
  return out;
}

// Reads a state figure back: the panels are found by their y tick labels (one "search (1)"
// per panel, top to bottom), the time axis by the bottom panel's numeric x tick labels, and
// the state of robot j at step k is the level of the coloured segment that covers k + ½ in
// panel j. Returns, per panel, the level at every step 1..last−1, or −1 where no segment (or
// more than one) covers the step.
std::vector<std::map<int, int>> read_state_plot(const DrawList& d, int last) {
  static const char* const names[] = {"failed", "search", "pursue", "catch", "predict"};
  std::map<int, std::vector<double>> tick_y;  // level -> y of its tick label in each panel
  for (int lv = 0; lv <= 4; ++lv) {
    const std::string label =
        lv == 0 ? std::string("failed") : std::string(names[lv]) + " (" + std::to_string(lv) + ")";
    for (const auto& t : texts_equal(d, label)) tick_y[lv].push_back(t.pos.y());
    std::sort(tick_y[lv].begin(), tick_y[lv].end());
  }
  const size_t panels = tick_y[1].size();
  for (int lv = 2; lv <= 4; ++lv) EXPECT_EQ(tick_y[lv].size(), panels) << "level " << lv;
  // Time axis: x tick labels are whole numbers (the y tick labels and titles are words).
  std::vector<std::pair<double, double>> xt;  // (step, pixel x)
  static const std::regex num("^[0-9]+$");
  for (const auto& t : texts(d))
    if (std::regex_match(t.text, num)) xt.emplace_back(std::stod(t.text), t.pos.x());
  std::sort(xt.begin(), xt.end());
  EXPECT_GE(xt.size(), 3u);
  if (xt.size() < 2) return {};
  const double a = xt.front().second,
               b = (xt.back().second - xt.front().second) / (xt.back().first - xt.front().first);
  auto to_px = [&](double step) { return a + b * (step - xt.front().first); };

  struct Seg {
    double x0, x1, y;
    int level;
  };
  std::vector<Seg> segs;
  for (const auto& it : d.items())
    if (const auto* p = std::get_if<PolylineItem>(&it)) {
      if (p->stroke.width != 4.0 || p->pts.size() != 2) continue;
      for (int lv = 0; lv <= 4; ++lv)
        if (p->stroke.color == state_color(names[lv])) {
          EXPECT_NEAR(p->pts[0].y(), p->pts[1].y(), 1e-9);  // horizontal
          segs.push_back({std::min(p->pts[0].x(), p->pts[1].x()),
                          std::max(p->pts[0].x(), p->pts[1].x()), p->pts[0].y(), lv});
        }
    }
  std::vector<std::map<int, int>> out(panels);
  for (size_t j = 0; j < panels; ++j)
    for (int k = 1; k < last; ++k) {
      const double x = to_px(k + 0.5);
      int found = -1, count = 0;
      for (const auto& s : segs) {
        if (x < s.x0 || x > s.x1) continue;
        const auto& ty = tick_y[s.level];
        if (ty.size() != panels || std::abs(ty[j] - s.y) > 1.0) continue;  // another panel
        found = s.level;
        ++count;
      }
      out[j][k] = count == 1 ? found : -1;
    }
  return out;
}

void expect_state_plot_is_the_trace(const std::string& id, const std::string& world) {
  SCOPED_TRACE(id);
  TempDir dir;
  const auto trace = trace_states(world, dir);
  const figures::FigureRun& run = figures::shipped_run(ctx(), world);
  const int last = run.steps.back().frame.step;
  const DrawList d = figure(id).make(ctx());
  const auto plot = read_state_plot(d, last);
  ASSERT_EQ(plot.size(), run.spec.robots.size());
  ASSERT_EQ(trace.size(), run.spec.robots.size());
  for (size_t j = 0; j < run.spec.robots.size(); ++j) {
    const int id_j = run.spec.robots[j].id;
    const auto& want = trace.at(id_j);
    ASSERT_EQ(want.rbegin()->first, last);
    int mismatches = 0;
    for (int k = 1; k < last; ++k)
      if (plot[j].at(k) != want.at(k) && ++mismatches <= 5)
        ADD_FAILURE() << "robot " << id_j << " step " << k << ": plotted " << plot[j].at(k)
                      << ", trace " << want.at(k);
    EXPECT_EQ(mismatches, 0) << "robot " << id_j;
  }
}

}  // namespace

TEST(LilcsFigures, RegisteredInPaperOrderWithSeed001Captions) {
  std::vector<std::string> ids;
  for (const auto& f : figures::registry().all())
    if (f.id.rfind("lilcs-", 0) == 0) ids.push_back(f.id);
  const std::vector<std::string> want = {"lilcs-fig1",  "lilcs-fig2",  "lilcs-fig3",  "lilcs-fig4a",
                                         "lilcs-fig4b", "lilcs-fig4c", "lilcs-fig4d", "lilcs-fig5"};
  EXPECT_EQ(ids, want);
  for (const auto& id : want) {
    const std::string fig = id.substr(std::string("lilcs-fig").size());
    const std::string head =
        "LILCS paper, Fig. " +
        (fig.size() == 2 ? fig.substr(0, 1) + "(" + fig.substr(1) + ")" : fig) + ":";
    EXPECT_EQ(figure(id).caption.head().rfind(head, 0), 0u) << id << ": " << caption(id);
    EXPECT_EQ(caption(id).rfind(head, 0), 0u) << id << ": " << caption(id);
  }
}

TEST(LilcsFigures, Fig1IsSimulation1AtStepZero) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim1.yaml");
  const DrawList d = figure("lilcs-fig1").make(ctx());
  EXPECT_EQ(header_step(d), 0);
  const SceneFrame& f = run.at_step(0).frame;
  const View view = scene_view(run.spec, f, scene_options(d));
  EXPECT_TRUE(has_filled_circle_at(d, view.to_px(run.spec.evader.pose.p), kEvaderColor));
  for (const auto& r : run.spec.robots)
    EXPECT_EQ(texts_equal(d, std::to_string(r.id)).size(), 1u) << r.id;
  // Exactly the robots out of the evader's reach at the start get a "d > S_max" label: robot 4.
  int out_of_range = 0;
  for (const auto& r : run.spec.robots)
    if ((r.pose.p - run.spec.evader.pose.p).norm() > r.sensing_range) ++out_of_range;
  int labelled = 0;
  for (const auto& t : texts(d))
    if (t.text.find("> S_{max}") != std::string::npos) ++labelled;
  EXPECT_EQ(out_of_range, 1);
  EXPECT_EQ(labelled, out_of_range);
}

TEST(LilcsFigures, Fig2StatePlotIsTheTraceMStateOfEachRobot) {
  expect_state_plot_is_the_trace("lilcs-fig2", "lilcs_sim1.yaml");
}

TEST(LilcsFigures, Fig5StatePlotIsTheTraceMStateOfEachRobot) {
  expect_state_plot_is_the_trace("lilcs-fig5", "lilcs_sim3.yaml");
}

TEST(LilcsFigures, Fig2MarksTs1WhereRobot3LosesTheEvader) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim1.yaml");
  const int c = run.column("m_state");
  int ts1 = -1;
  for (size_t s = 1; s < run.steps.size() && ts1 < 0; ++s)
    if (run.steps[s - 1].extra[2][c] == 2 && run.steps[s].extra[2][c] == 4)
      ts1 = run.steps[s].frame.step;
  ASSERT_GT(ts1, 0) << "robot 3 never goes from pursue to predict";
  const DrawList d = figure("lilcs-fig2").make(ctx());
  EXPECT_EQ(texts_equal(d, "ts_1 = " + std::to_string(ts1) + ": evader lost").size(), 1u);
  EXPECT_NE(caption("lilcs-fig2").find("ts_1 = " + std::to_string(ts1)), std::string::npos);
  ASSERT_TRUE(run.result.capture_step);
  EXPECT_NE(
      caption("lilcs-fig2").find("capture at step " + std::to_string(*run.result.capture_step)),
      std::string::npos);
  // Where robot 3 finds the evader again, by prediction (predict -> pursue).
  int again = -1;
  for (size_t s = 1; s < run.steps.size() && again < 0; ++s)
    if (run.steps[s].frame.step > ts1 && run.steps[s - 1].extra[2][c] == 4 &&
        run.steps[s].extra[2][c] == 2)
      again = run.steps[s].frame.step;
  ASSERT_GT(again, ts1);
  EXPECT_EQ(texts_equal(d, "step " + std::to_string(again) + ": found again by prediction").size(),
            1u);
  EXPECT_NE(caption("lilcs-fig2")
                .find("loses T at step " + std::to_string(ts1) + " and predicts until step " +
                      std::to_string(again - 1) + ", then finds T again at step " +
                      std::to_string(again)),
            std::string::npos)
      << caption("lilcs-fig2");
}

TEST(LilcsFigures, Fig3LabelsTheStartPointsAndP1WhereTheyAre) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim2.yaml");
  const WorldSpec& spec = run.spec;
  ASSERT_EQ(spec.robots.size(), 3u);
  // P_1: where the robot of ID 2 stops once it has failed, for good.
  ASSERT_TRUE(spec.robots[1].fail_at);
  const int fail = *spec.robots[1].fail_at;
  const Vec2 p1 = run.at_step(fail).frame.agents[1].pose.p;
  for (const auto& s : run.steps) {
    EXPECT_EQ(s.frame.agents[1].failed, s.frame.step >= fail) << s.frame.step;
    if (s.frame.step >= fail) {
      EXPECT_LT((s.frame.agents[1].pose.p - p1).norm(), 1e-9) << s.frame.step;
    }
  }
  const std::map<std::string, Vec2> world = {{"S_1", spec.robots[0].pose.p},
                                             {"S_2", spec.robots[1].pose.p},
                                             {"S_3", spec.robots[2].pose.p},
                                             {"S_T", spec.evader.pose.p},
                                             {"P_1", p1}};
  const DrawList d = figure("lilcs-fig3").make(ctx());
  std::map<std::string, Vec2> at;
  for (const auto& [name, w] : world) {
    const auto t = texts_equal(d, name);
    ASSERT_EQ(t.size(), 1u) << name;
    at[name] = t[0].pos;
  }
  // The labels sit at one fixed offset from their points, so they are the points under the
  // plot's uniform scale (y flipped): calibrate on S_1 and S_3, check the rest.
  const double scale = (at["S_3"] - at["S_1"]).norm() / (world.at("S_3") - world.at("S_1")).norm();
  EXPECT_GT(scale, 10.0);
  for (const auto& [name, w] : world) {
    const Vec2 dw = w - world.at("S_1");
    const Vec2 want = at["S_1"] + scale * Vec2(dw.x(), -dw.y());
    EXPECT_LT((at[name] - want).norm(), 1.5) << name;
  }
  // The capture is far from P_1 and the caption names its step.
  ASSERT_TRUE(run.result.capture_step);
  EXPECT_GT((run.steps.back().frame.agents.back().pose.p - p1).norm(), 3.0);
  EXPECT_NE(caption("lilcs-fig3")
                .find("T is captured at step " + std::to_string(*run.result.capture_step)),
            std::string::npos);
  EXPECT_NE(caption("lilcs-fig3")
                .find("robot 2 pursues T from step 1, then fails at step " + std::to_string(fail) +
                      " and stops at P_1"),
            std::string::npos)
      << caption("lilcs-fig3");
  // Robot 3 starts searching; the step where it first sees T is labelled and in the caption.
  int found = -1;
  for (const auto& s : run.steps)
    if (s.frame.step > 0 && s.frame.agents[2].state != "search") {
      found = s.frame.step;
      break;
    }
  ASSERT_GT(found, 1);
  EXPECT_EQ(texts_equal(d, "robot 3 finds T (step " + std::to_string(found) + ")").size(), 1u);
  EXPECT_NE(caption("lilcs-fig3").find("finds T at step " + std::to_string(found)),
            std::string::npos);
}

TEST(LilcsFigures, Fig4SnapshotsAreAtTheCaptionedStepsInOrderAroundTheTeleport) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim3.yaml");
  std::optional<int> tp;
  Vec2 to = Vec2::Zero();
  for (const auto& e : run.spec.events)
    if (e.kind == Event::Kind::TeleportEvader) tp = e.at, to = e.position;
  ASSERT_EQ(tp, 51);
  std::vector<int> steps;
  std::vector<DrawList> lists;
  for (const char* id : {"lilcs-fig4a", "lilcs-fig4b", "lilcs-fig4c", "lilcs-fig4d"}) {
    SCOPED_TRACE(id);
    lists.push_back(figure(id).make(ctx()));
    const std::optional<int> s = header_step(lists.back());
    ASSERT_TRUE(s);
    EXPECT_EQ(caption_step(caption(id)), *s) << caption(id);
    steps.push_back(*s);
    // The snapshot shows the run at that step: the evader is drawn where it was.
    const figures::FigureStep& st = run.at_step(*s);
    ASSERT_EQ(st.frame.step, *s);
    const View view = scene_view(run.spec, st.frame, scene_options(lists.back()));
    EXPECT_TRUE(has_filled_circle_at(lists.back(), view.to_px(st.frame.agents.back().pose.p),
                                     kEvaderColor));
    for (size_t i = 0; i + 1 < st.frame.agents.size(); ++i)
      EXPECT_TRUE(has_filled_circle_at(lists.back(), view.to_px(st.frame.agents[i].pose.p),
                                       state_color(st.frame.agents[i].state)))
          << "robot " << st.frame.agents[i].id;
  }
  EXPECT_EQ(steps[0], 0);
  EXPECT_TRUE(std::is_sorted(steps.begin(), steps.end()));
  EXPECT_EQ(std::adjacent_find(steps.begin(), steps.end()), steps.end());  // strictly increasing
  // The teleport falls between (b) and (c); (d) is the capture.
  EXPECT_LT(steps[1], *tp);
  EXPECT_GE(steps[2], *tp);
  ASSERT_TRUE(run.result.capture_step);
  EXPECT_EQ(steps[3], *run.result.capture_step);
  // Between (b) and (c) the evader jumps to the teleport point; (b) shows where it will go,
  // (c) and (d) the jump.
  const Vec2 eb = run.at_step(steps[1]).frame.agents.back().pose.p;
  const Vec2 ec = run.at_step(steps[2]).frame.agents.back().pose.p;
  EXPECT_GT((ec - eb).norm(), 3.0);
  EXPECT_LT((ec - to).norm(), 0.15);
  const std::string moved = "T moved by hand (step " + std::to_string(*tp) + ")";
  EXPECT_EQ(texts_equal(lists[1], moved).size(), 0u);
  EXPECT_EQ(texts_equal(lists[2], moved).size(), 1u);
  EXPECT_EQ(texts_equal(lists[3], moved).size(), 1u);
  EXPECT_EQ(texts_equal(lists[1], "T is put here at step " + std::to_string(*tp)).size(), 1u);
  // Everywhere else the evader moves at most one step per tick.
  for (size_t s = 1; s < run.steps.size(); ++s)
    if (run.steps[s].frame.step != *tp) {
      EXPECT_LE(
          (run.steps[s].frame.agents.back().pose.p - run.steps[s - 1].frame.agents.back().pose.p)
              .norm(),
          run.spec.evader.max_step + 1e-6)
          << run.steps[s].frame.step;
    }
}

// (c): the robots that had T predict; the caption says whether anyone still sees T and
// whether the prediction finds it, as the run has it; the title names the states.
TEST(LilcsFigures, Fig4cShowsTheRobotsPredictingAfterTheTeleport) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim3.yaml");
  const DrawList d = figure("lilcs-fig4c").make(ctx());
  const std::optional<int> s = header_step(d);
  ASSERT_TRUE(s);
  const SceneFrame& f = run.at_step(*s).frame;
  ASSERT_EQ(f.agents.size(), 4u);
  EXPECT_EQ(f.agents[0].state, "search");
  EXPECT_EQ(f.agents[1].state, "predict");
  EXPECT_EQ(f.agents[2].state, "predict");
  const std::string c = caption("lilcs-fig4c");
  EXPECT_NE(c.find("out of every robot's sight"), std::string::npos) << c;
  // Robots 2 and 3 predict until the same step and then search again: in vain.
  int end2 = -1, end3 = -1;
  for (const auto& st : run.steps) {
    if (st.frame.step <= *s) continue;
    if (end2 < 0 && st.frame.agents[1].state != "predict") end2 = st.frame.step;
    if (end3 < 0 && st.frame.agents[2].state != "predict") end3 = st.frame.step;
  }
  ASSERT_EQ(end2, end3);
  EXPECT_EQ(run.at_step(end2).frame.agents[1].state, "search");
  EXPECT_EQ(run.at_step(end2).frame.agents[2].state, "search");
  EXPECT_NE(c.find("the prediction is in vain: robots 2 and 3 lose T at step " +
                   std::to_string(*s) + " and predict until step " + std::to_string(end2 - 1) +
                   ", then return to search at step " + std::to_string(end2)),
            std::string::npos)
      << c;
  EXPECT_EQ(texts_equal(d, "Simulation 3 (c): T moved, robots 2 and 3 predict and robot 1 searches")
                .size(),
            1u);
}

// (d): the capture; the caption names the robots catching at the capture, and a robot that
// never has T again after the hand move says so.
TEST(LilcsFigures, Fig4dTellsWhoCatchesAndWhoNeverSeesTAgain) {
  const figures::FigureRun& run = figures::shipped_run(ctx(), "lilcs_sim3.yaml");
  ASSERT_TRUE(run.result.capture_step);
  const int cap = *run.result.capture_step, tp = 51;
  const std::string c = caption("lilcs-fig4d");
  std::vector<std::string> catching;
  for (size_t i = 0; i < run.spec.robots.size(); ++i) {
    const int id = run.spec.robots[i].id;
    if (run.at_step(cap).frame.agents[i].state == "catch") catching.push_back(std::to_string(id));
    bool again = false;
    for (const auto& st : run.steps)
      if (st.frame.step > tp)
        again =
            again || st.frame.agents[i].state == "pursue" || st.frame.agents[i].state == "catch";
    size_t at = c.find("robot " + std::to_string(id) + " ");
    if (at == std::string::npos) at = c.find("robot " + std::to_string(id) + ",");
    const size_t never = c.find("never sees T again", at == std::string::npos ? 0 : at);
    const size_t next = c.find("; ", at == std::string::npos ? 0 : at);
    EXPECT_NE(at, std::string::npos) << id << ": " << c;
    EXPECT_EQ(!again, never != std::string::npos && never < next) << id << ": " << c;
  }
  ASSERT_EQ(catching.size(), 2u);
  EXPECT_NE(c.find("T is captured at step " + std::to_string(cap) + ", robots " + catching[0] +
                   " and " + catching[1] + " catching"),
            std::string::npos)
      << c;
}
