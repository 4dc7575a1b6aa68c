// LILCS figures: the three simulations of the paper's Section IV, each drawn from
// one in-process run of its shipped world (figure_run.h, seed 1):
//
//   lilcs-fig1   the initial environment of Simulation 1 (worlds/lilcs_sim1.yaml);
//   lilcs-fig2   m_state of each robot in Simulation 1, one step-plot panel per robot;
//   lilcs-fig3   the trajectories of Simulation 2 (worlds/lilcs_sim2.yaml) with the start
//                points S_1, S_2, S_3, S_T and P_1, where the robot of ID 2 fails and stops;
//   lilcs-fig4a…d  snapshots of Simulation 3 (worlds/lilcs_sim3.yaml): the start, the moment
//                before the evader is moved by hand, the moment after, and the capture;
//   lilcs-fig5   m_state of each robot in Simulation 3.
//
// Every caption, and every title that tells what happens, is written from the run (see
// run_story.h), so the step numbers and the story are the run's own.
//
// The state plots draw m_state 1 search, 2 pursue, 3 catch, 4 predict (and a "failed" level
// below them when a robot of the run fails) as a step line, each state's stretches over-drawn
// in that state's scene colour. Step 0 is the initial pose, before any decision, so the lines
// start at step 1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "figures/figure.h"
#include "figures/figure_run.h"
#include "figures/run_story.h"
#include "render/plot.h"
#include "render/robot_colors.h"
#include "render/scene.h"
#include "render/text.h"

namespace hunt::figures {

using render::Anchor;
using render::Color;
using render::DrawList;
using render::Plot;
using render::Rect;
using render::Stroke;
using render::TextStyle;
using render::VAlign;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Color kInk = Color::rgb(0x222222);
const Color kCaptureColor = Color::rgb(0xc0392b);
const Color kEventColor = Color::rgb(0x555555);

using PxMap = std::function<Vec2(const Vec2&)>;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The step at which the evader is teleported (the world's first teleport event), if any.
std::optional<int> teleport_step(const WorldSpec& spec) {
  for (const auto& e : spec.events)
    if (e.kind == Event::Kind::TeleportEvader) return e.at;
  return std::nullopt;
}

std::optional<Vec2> teleport_position(const WorldSpec& spec) {
  for (const auto& e : spec.events)
    if (e.kind == Event::Kind::TeleportEvader) return e.position;
  return std::nullopt;
}

// The first recorded step at which robot `agent` is failed, if it ever is.
std::optional<int> fail_step(const FigureRun& run, int agent) {
  for (const auto& s : run.steps)
    if (s.frame.agents.at(agent).failed) return s.frame.step;
  return std::nullopt;
}

int last_step(const FigureRun& run) { return run.steps.back().frame.step; }

// ---- state variations (Figs. 2 and 5) ----

const char* const kStateNames[] = {"failed", "search", "pursue", "catch", "predict"};

// The plotted level of `agent` at a step: 0 when failed, else m_state (1..4); NaN before the
// first decision (step 0 has no m_state).
double state_level(const FigureStep& s, int agent, int m_state_col) {
  if (s.frame.agents.at(agent).failed) return 0.0;
  const double m = s.extra.at(agent).at(m_state_col);
  return std::isfinite(m) && m >= 1 && m <= 4 ? std::round(m) : kNaN;
}

// A vertical line through every panel (the capture, the teleport, a failure), in the legend.
struct TimeLine {
  double step = 0;
  std::string label;
  Stroke stroke;
};

// A label at one step of one robot's panel (e.g. ts_1, where robot 3 loses the evader).
struct PanelNote {
  int agent = 0;
  double step = 0;
  std::string text;
};

// Draws a legend row centred at y: state colour samples, then the time lines.
void legend_row(DrawList& d, double y, double width, const std::vector<std::string>& states,
                const std::vector<TimeLine>& lines, double fs) {
  render::Font& font = render::default_font();
  TextStyle ts;
  ts.size = fs;
  ts.color = kInk;
  ts.valign = VAlign::Middle;
  const double sample = 2.2 * fs, gap = 0.45 * fs, sep = 1.4 * fs;
  double total = 0;
  for (const auto& s : states) total += sample + gap + font.measure(s, ts) + sep;
  for (const auto& l : lines) total += sample + gap + font.measure(l.label, ts) + sep;
  total -= sep;
  double x = std::max(10.0, (width - total) / 2);
  for (const auto& s : states) {
    const Color c = render::state_color(s);
    d.line({x, y}, {x + sample, y}, Stroke(c, 4.0));
    x += sample + gap;
    d.text({x, y}, s, ts);
    x += font.measure(s, ts) + sep;
  }
  for (const auto& l : lines) {
    Stroke st = l.stroke;
    st.width = std::max(st.width, 1.6);
    d.line({x, y}, {x + sample, y}, st);
    x += sample + gap;
    d.text({x, y}, l.label, ts);
    x += font.measure(l.label, ts) + sep;
  }
}

// One panel per robot, stacked, sharing the time axis (steps 0..last): m_state as a step
// line over each robot's states, y ticks named by the states.
DrawList state_figure(const FigureRun& run, const std::string& title,
                      const std::vector<TimeLine>& lines, const std::vector<PanelNote>& notes) {
  const int n = static_cast<int>(run.spec.robots.size());
  const int col = run.column("m_state");
  const int last = last_step(run);
  bool any_failed = false;
  for (int i = 0; i < n; ++i) any_failed = any_failed || fail_step(run, i).has_value();
  const int lo = any_failed ? 0 : 1;

  const double fs = 14;
  const int W = 960;
  const double head = 78, panel = 128, xlab = fs * 1.7;
  const int H = static_cast<int>(head + n * panel + xlab + 6);
  DrawList d(W, H);
  TextStyle ts;
  ts.size = 17;
  ts.bold = true;
  ts.anchor = Anchor::Center;
  ts.valign = VAlign::Middle;
  ts.color = kInk;
  d.text({W / 2.0, 20}, title, ts);

  std::vector<std::string> present;
  for (int lv = lo; lv <= 4; ++lv) {
    bool seen = false;
    for (int i = 0; i < n && !seen; ++i)
      for (const auto& s : run.steps)
        if (state_level(s, i, col) == lv) {
          seen = true;
          break;
        }
    if (seen) present.push_back(kStateNames[lv]);
  }
  legend_row(d, 52, W, present, lines, 13);

  std::vector<std::pair<double, std::string>> yt;
  for (int lv = lo; lv <= 4; ++lv)
    yt.emplace_back(lv, lv == 0 ? std::string("failed")
                                : std::string(kStateNames[lv]) + " (" + std::to_string(lv) + ")");
  const double xstep = render::nice_step(last, 12);
  std::vector<double> xv = render::nice_ticks(0, last, 12);

  for (int i = 0; i < n; ++i) {
    const bool bottom = i == n - 1;
    Plot p;
    p.font_size = fs;
    p.ylabel = "robot " + std::to_string(run.spec.robots[i].id);
    if (bottom) p.xlabel = "time step k";
    p.xlim = std::make_pair(0.0, last + std::max(2.0, 0.025 * last));  // room for a line at `last`
    p.ylim = std::make_pair(lo - 0.6, 4.6);
    p.yticks = yt;
    std::vector<std::pair<double, std::string>> xt;
    for (double v : xv) xt.emplace_back(v, bottom ? render::tick_label(v, xstep) : std::string());
    p.xticks = xt;
    p.legend = render::LegendPos::None;
    for (const auto& l : lines) p.refs.push_back({true, l.step, "", l.stroke});

    // The whole step line, then each state's stretches in its colour on top.
    render::Series all;
    all.color = Color::rgb(0x555555);
    all.width = 1.2;
    all.step = true;
    std::vector<double> levels;
    std::vector<int> steps;
    for (const auto& s : run.steps) {
      const double lv = state_level(s, i, col);
      if (!std::isfinite(lv)) continue;
      levels.push_back(lv);
      steps.push_back(s.frame.step);
      all.points.emplace_back(s.frame.step, lv);
    }
    p.add(all);
    for (int lv = lo; lv <= 4; ++lv) {
      render::Series seg;
      seg.color = render::state_color(kStateNames[lv]);
      seg.width = 4.0;
      for (size_t a = 0; a < levels.size();) {
        size_t b = a;
        while (b + 1 < levels.size() && levels[b + 1] == levels[a] && steps[b + 1] == steps[b] + 1)
          ++b;
        if (levels[a] == lv) {
          const double x1 = std::min(steps[b] + 1, last);
          seg.points.emplace_back(steps[a], lv);
          seg.points.emplace_back(std::max<double>(x1, steps[a] + 0.35), lv);
          seg.points.emplace_back(kNaN, kNaN);
        }
        a = b + 1;
      }
      if (!seg.points.empty()) p.add(seg);
    }
    for (const auto& nt : notes) {
      if (nt.agent != i) continue;
      TextStyle ns;
      ns.size = fs * 0.95;
      ns.color = kInk;
      ns.anchor = Anchor::Left;
      ns.valign = VAlign::Middle;
      double lv = kNaN;
      for (size_t k = 0; k < steps.size(); ++k)
        if (steps[k] == nt.step) lv = levels[k];
      // Half a level under the state it marks, right of the transition.
      const double y = std::isfinite(lv) ? lv - 0.5 : 3.5;
      p.texts.push_back({{nt.step + 0.012 * last, y}, nt.text, ns});
      const double s = nt.step;
      p.extras.push_back([s, lv](DrawList& dl, const PxMap& px) {
        if (!std::isfinite(lv)) return;
        const Vec2 q = px({s, lv});
        dl.circle(q, 3.5, render::colors::white, Stroke(kInk, 1.4));
      });
    }
    const double y0 = head + i * panel;
    p.draw(d, {0, y0, static_cast<double>(W), y0 + panel + (bottom ? xlab : 0)});
  }
  return d;
}

// ---- snapshots ----

// The scene's text and line scale for its size (as draw_scene computes it).
double scene_scale(const render::SceneOptions& opt) {
  return std::clamp(std::min(opt.width, opt.height) / 800.0, 0.6, 2.5);
}

// The text rotation that runs along a pixel direction and reads left to right.
double upright_angle(const Vec2& px_dir) {
  double a = std::atan2(-px_dir.y(), px_dir.x());
  if (a > kPi / 2) a -= kPi;
  if (a < -kPi / 2) a += kPi;
  return a;
}

// Every agent's path up to `step`. Once the snapshot is past a teleport the evader's trail
// starts at the teleport (draw_teleport draws the path before it and the jump as an arrow).
render::Trails trails_until(const FigureRun& run, int step, std::optional<int> teleport) {
  render::Trails t;
  for (const auto& s : run.steps) {
    if (s.frame.step > step) break;
    if (teleport && step >= *teleport && s.frame.step < *teleport) {
      render::SceneFrame robots = s.frame;
      robots.agents.pop_back();
      t.add(robots);
    } else {
      t.add(s.frame);
    }
  }
  return t;
}

// The evader's path before the teleport, in the scene's trail style, with its position at
// the jump outlined and a dashed arrow to where it was put.
void draw_teleport(DrawList& d, const FigureRun& run, const render::View& view, int teleport,
                   const Vec2& to, double k) {
  std::vector<Vec2> path;
  for (const auto& s : run.steps) {
    if (s.frame.step >= teleport) break;
    path.push_back(view.to_px(s.frame.agents.back().pose.p));
  }
  if (path.empty()) return;
  d.push_clip(view.viewport());
  d.polyline(path, Stroke(render::kEvaderColor.with_alpha(0.55f), std::max(1.0, 1.4 * k)));
  const double r = std::max(2.5, view.len(run.spec.evader.radius));
  const Vec2 from = path.back(), dest = view.to_px(to);
  d.stroke_circle(from, r, Stroke(render::kEvaderColor, 1.4 * k, {3 * k, 2.5 * k}));
  const Vec2 u = (dest - from).normalized();
  d.polyline(
      {from + u * (r + 3 * k), dest - u * (r + 6 * k)},
      Stroke(render::kEvaderColor.mix(render::colors::black, 0.25f), 1.5 * k, {7 * k, 4 * k}));
  d.arrow(dest - u * (r + 14 * k), dest - u * (r + 3 * k),
          Stroke(render::kEvaderColor.mix(render::colors::black, 0.25f), 1.5 * k), 10 * k, 8 * k);
  TextStyle ts;
  ts.size = 12 * k;
  ts.color = render::kEvaderColor.mix(render::colors::black, 0.35f);
  ts.anchor = Anchor::Center;
  ts.valign = VAlign::Bottom;
  const Vec2 mid = (from + dest) / 2;
  Vec2 nrm(-u.y(), u.x());
  if (nrm.y() > 0) nrm = -nrm;
  ts.rotation = upright_angle(u);
  d.text(mid + nrm * (5 * k), "T moved by hand (step " + std::to_string(teleport) + ")", ts);
  d.pop_clip();
}

// A text label with a white halo, so it stays readable over trails and grid lines.
void halo_text(DrawList& d, const Vec2& at, const std::string& s, TextStyle ts) {
  const Color c = ts.color;
  ts.color = render::colors::white.with_alpha(0.85f);
  for (const Vec2& o : {Vec2(-1, 0), Vec2(1, 0), Vec2(0, -1), Vec2(0, 1)}) d.text(at + o, s, ts);
  ts.color = c;
  d.text(at, s, ts);
}

// ---- Fig. 1: the initial environment of Simulation 1 ----

DrawList fig1(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim1.yaml");
  const WorldSpec& spec = run.spec;
  const render::SceneFrame& f = run.at_step(0).frame;
  render::SceneOptions opt;
  opt.width = 860;
  opt.height = 860;
  opt.title = "Simulation 1: initial environment";
  DrawList d = render::draw_scene(spec, f, opt);
  const render::View view = render::scene_view(spec, f, opt);
  const double k = scene_scale(opt);
  const render::SceneAgent& e = f.agents.back();
  const Vec2 ep = view.to_px(e.pose.p);
  const double range = spec.robots.front().sensing_range;

  d.push_clip(view.viewport());
  // Where a robot must be to see T: within its sensing range S_max of T (pillar aside).
  d.stroke_circle(ep, view.len(range),
                  Stroke(render::kEvaderColor.with_alpha(0.75f), 1.4 * k, {7 * k, 5 * k}));
  TextStyle ts;
  ts.size = 13 * k;
  ts.color = render::kEvaderColor.mix(render::colors::black, 0.35f);
  ts.anchor = Anchor::Center;
  ts.valign = VAlign::Top;
  halo_text(d, ep + Vec2(0, view.len(range) + 4 * k),
            "sensing range S_{max} = " + fmt("%.3g", range) + " around T", ts);
  TextStyle tl = ts;
  tl.bold = true;
  tl.size = 14 * k;
  tl.anchor = Anchor::Right;
  tl.valign = VAlign::Top;
  const double er = std::max(2.5, view.len(e.radius));
  halo_text(d, ep + Vec2(-er - 2 * k, er + 1 * k), "T", tl);
  // The robots that start out of range: a dashed line to T with the distance.
  for (const auto& a : f.agents) {
    if (a.evader) continue;
    const double dist = (a.pose.p - e.pose.p).norm();
    if (dist <= a.sensing_range) continue;
    const Vec2 p = view.to_px(a.pose.p);
    const Vec2 u = (ep - p).normalized();
    const double r = std::max(2.5, view.len(a.radius));
    d.line(p + u * (r + 3 * k), ep - u * (er + 3 * k),
           Stroke(Color::rgb(0x666666), 1.2 * k, {4 * k, 3 * k}));
    TextStyle ds;
    ds.size = 12 * k;
    ds.color = Color::rgb(0x444444);
    ds.anchor = Anchor::Center;
    ds.valign = VAlign::Bottom;
    ds.rotation = upright_angle(ep - p);
    Vec2 nrm(-u.y(), u.x());
    if (nrm.y() > 0) nrm = -nrm;
    halo_text(d, (p + ep) / 2 + nrm * (3 * k), "d = " + fmt("%.1f", dist) + " > S_{max}", ds);
  }
  for (const auto& o : spec.obstacles) {
    if (o.kind != Obstacle::Kind::Circle) continue;
    TextStyle os;
    os.size = 12 * k;
    os.color = Color::rgb(0x4a5561);
    os.anchor = Anchor::Center;
    os.valign = VAlign::Top;
    halo_text(d, view.to_px(o.center) + Vec2(0, view.len(o.radius) + 3 * k), "pillar", os);
  }
  d.pop_clip();
  return d;
}

// ---- Figs. 2 and 5: state variations ----

DrawList fig2(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim1.yaml");
  std::vector<TimeLine> lines;
  if (run.result.capture_step)
    lines.push_back({static_cast<double>(*run.result.capture_step),
                     "capture (step " + std::to_string(*run.result.capture_step) + ")",
                     Stroke(kCaptureColor, 1.3, {6, 4})});
  std::vector<PanelNote> notes;
  // ts_1: the first time a robot that was pursuing loses the evader (pursue -> predict).
  const int col = run.column("m_state");
  std::optional<PanelNote> ts1;
  for (size_t i = 0; i < run.spec.robots.size() && !ts1; ++i)
    for (size_t s = 1; s < run.steps.size(); ++s)
      if (state_level(run.steps[s - 1], static_cast<int>(i), col) == 2 &&
          state_level(run.steps[s], static_cast<int>(i), col) == 4) {
        if (!ts1 || run.steps[s].frame.step < ts1->step)
          ts1 = PanelNote{static_cast<int>(i), static_cast<double>(run.steps[s].frame.step),
                          "ts_1 = " + std::to_string(run.steps[s].frame.step) + ": evader lost"};
        break;
      }
  if (ts1) {
    notes.push_back(*ts1);
    // And where the prediction finds the evader again (predict -> pursue or catch).
    for (size_t s = 1; s < run.steps.size(); ++s) {
      if (run.steps[s].frame.step <= ts1->step) continue;
      const double before = state_level(run.steps[s - 1], ts1->agent, col),
                   now = state_level(run.steps[s], ts1->agent, col);
      if (before == 4 && (now == 2 || now == 3)) {
        notes.push_back(
            {ts1->agent, static_cast<double>(run.steps[s].frame.step),
             "step " + std::to_string(run.steps[s].frame.step) + ": found again by prediction"});
        break;
      }
      if (before == 4 && now != 4) break;
    }
  }
  return state_figure(run, "Simulation 1: state variations (m\\_state) of each robot", lines,
                      notes);
}

DrawList fig5(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim3.yaml");
  std::vector<TimeLine> lines;
  if (const auto tp = teleport_step(run.spec))
    lines.push_back({static_cast<double>(*tp), "T moved by hand (step " + std::to_string(*tp) + ")",
                     Stroke(kEventColor, 1.3, {3, 3})});
  if (run.result.capture_step)
    lines.push_back({static_cast<double>(*run.result.capture_step),
                     "capture (step " + std::to_string(*run.result.capture_step) + ")",
                     Stroke(kCaptureColor, 1.3, {6, 4})});
  return state_figure(run, "Simulation 3: state variations (m\\_state) of each robot", lines, {});
}

// ---- Fig. 3: the trajectories of Simulation 2 ----

// Robot index i's identity colour: its id's, as in frames, scene figures and the viewer.
Color robot_color(const WorldSpec& spec, int i) {
  return render::robot_color(spec.robots.at(static_cast<size_t>(i)).id);
}

// Small arrow heads along a path (every `every` points), pointing the way it was travelled.
void direction_marks(DrawList& d, const PxMap& px, const std::vector<Vec2>& path, size_t every,
                     const Color& c) {
  for (size_t i = every; i + 1 < path.size(); i += every) {
    const Vec2 a = px(path[i - 1]), b = px(path[i + 1]);
    if ((b - a).norm() < 1.0) continue;
    const Vec2 u = (b - a).normalized(), m = px(path[i]);
    d.arrow(m - u * 6.0, m + u * 5.0, Stroke(c, 1.8), 10, 8);
  }
}

DrawList fig3(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim2.yaml");
  const WorldSpec& spec = run.spec;
  const int n = static_cast<int>(spec.robots.size());
  std::vector<std::vector<Vec2>> paths(n + 1);
  for (const auto& s : run.steps)
    for (int i = 0; i <= n; ++i) paths[i].push_back(s.frame.agents[i].pose.p);

  Plot p;
  p.title = "Simulation 2: trajectories of the robots and the evader T";
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  p.equal_aspect = true;
  p.font_size = 14;
  Bounds b{-8, -8, 8, 8};
  if (spec.bounds) b = *spec.bounds;
  p.xlim = std::make_pair(b.xmin - 0.4, b.xmax + 0.4);
  p.ylim = std::make_pair(b.ymin - 0.4, b.ymax + 0.4);
  p.legend = render::LegendPos::BottomLeft;

  std::vector<std::optional<int>> failed(n);
  for (int i = 0; i < n; ++i) failed[i] = fail_step(run, i);
  for (int i = 0; i < n; ++i) {
    render::Series s;
    const int id = spec.robots[i].id;
    s.label = "robot " + std::to_string(id) + " (from S_" + std::to_string(id) + ")";
    if (failed[i])
      s.label = "robot " + std::to_string(id) + " (from S_" + std::to_string(id) +
                "; fails at step " + std::to_string(*failed[i]) + ", stops at P_1)";
    s.points = paths[i];
    s.color = robot_color(spec, i);
    s.width = 2.0;
    p.add(s);
  }
  render::Series es;
  es.label = "evader T (from S_T)";
  es.points = paths[n];
  es.color = render::kEvaderColor;
  es.width = 2.0;
  es.dash = {7, 3};
  p.add(es);
  const int cap = run.result.capture_step.value_or(last_step(run));
  render::Series ends;
  ends.label = run.result.capture_step
                   ? "positions at the capture (step " + std::to_string(cap) + ")"
                   : "final positions";
  ends.color = Color::rgb(0x555555);
  ends.width = 0;
  ends.marker = render::Marker::Circle;
  ends.marker_size = 9;
  p.add(ends);

  // The first step at which a robot that started in search sees the evader (pursue or catch).
  const int col = run.column("m_state");
  std::vector<std::optional<std::pair<int, Vec2>>> first_seen(n);
  for (int i = 0; i < n; ++i) {
    bool searched = false;
    for (const auto& s : run.steps) {
      const double lv = state_level(s, i, col);
      if (lv == 1) searched = true;
      if (lv == 2 || lv == 3) {
        if (searched) first_seen[i] = std::make_pair(s.frame.step, s.frame.agents[i].pose.p);
        break;
      }
    }
  }
  if (std::any_of(first_seen.begin(), first_seen.end(),
                  [](const auto& f) { return f.has_value(); })) {
    render::Series fsr;
    fsr.label = "a searching robot first sees T";
    fsr.color = Color::rgb(0x888888);
    fsr.width = 0;
    fsr.marker = render::Marker::Diamond;
    fsr.marker_size = 11;
    p.add(fsr);
  }

  p.extras.push_back([&run, paths, failed, first_seen, b, n](DrawList& d, const PxMap& px) {
    const WorldSpec& spec = run.spec;
    const double s = (px({1, 0}) - px({0, 0})).norm();
    // Walls and obstacles.
    if (spec.bounds) {
      const Vec2 a = px({b.xmin, b.ymax}), c = px({b.xmax, b.ymin});
      d.rect({a.x() - 1.5, a.y() - 1.5, c.x() + 1.5, c.y() + 1.5}, std::nullopt,
             Stroke(Color::rgb(0x4a4a4a), 3.0));
    }
    for (const auto& o : spec.obstacles) {
      const Stroke edge(render::kObstacleColor.mix(render::colors::black, 0.4f), 1.0);
      if (o.kind == Obstacle::Kind::Circle) {
        d.circle(px(o.center), o.radius * s, render::kObstacleColor, edge);
      } else {
        std::vector<Vec2> pts;
        for (const auto& q : o.points) pts.push_back(px(q));
        d.polygon(std::move(pts), render::kObstacleColor, edge);
      }
    }
    for (int i = 0; i <= n; ++i) {
      const Color c = i < n ? robot_color(spec, i) : render::kEvaderColor;
      direction_marks(d, px, paths[i], 40, c);
    }
    // Start points (hollow), end points (filled), P_1 (a cross where the failed robot stands).
    const Stroke ink(kInk, 1.2);
    for (int i = 0; i <= n; ++i) {
      const Color c = i < n ? robot_color(spec, i) : render::kEvaderColor;
      const double r = std::max(4.0, (i < n ? spec.robots[i].radius : spec.evader.radius) * s);
      d.circle(px(paths[i].front()), r, render::colors::white, Stroke(c, 2.2));
      d.circle(px(paths[i].back()), r, (i < n && failed[i]) ? render::kFailedColor : c, ink);
    }
    TextStyle ls;
    ls.size = 16;
    ls.bold = true;
    ls.anchor = Anchor::Left;
    ls.valign = VAlign::Bottom;
    for (int i = 0; i <= n; ++i) {
      ls.color =
          (i < n ? robot_color(spec, i) : render::kEvaderColor).mix(render::colors::black, 0.25f);
      const std::string name =
          i < n ? "S_" + std::to_string(spec.robots[i].id) : std::string("S_T");
      halo_text(d, px(paths[i].front()) + Vec2(9, -9), name, ls);
    }
    // Where a robot that started searching first sees the evader.
    TextStyle fs;
    fs.size = 13;
    fs.anchor = Anchor::Right;
    fs.valign = VAlign::Middle;
    for (int i = 0; i < n; ++i) {
      if (!first_seen[i]) continue;
      const Vec2 q = px(first_seen[i]->second);
      const Color c = robot_color(spec, i);
      d.polygon({q + Vec2(0, -7), q + Vec2(7, 0), q + Vec2(0, 7), q + Vec2(-7, 0)}, c,
                Stroke(kInk, 1.2));
      fs.color = c.mix(render::colors::black, 0.3f);
      const std::string label = "robot " + std::to_string(spec.robots[i].id) + " finds T (step " +
                                std::to_string(first_seen[i]->first) + ")";
      // Left of the diamond, or right of it when it would leave the plot on the left.
      const double left = px({b.xmin - 0.4, 0}).x();
      TextStyle ls2 = fs;
      Vec2 at = q + Vec2(-10, 0);
      if (q.x() - 10 - render::default_font().measure(label, fs) < left + 4)
        ls2.anchor = Anchor::Left, at = q + Vec2(10, 0);
      halo_text(d, at, label, ls2);
    }
    for (int i = 0; i < n; ++i) {
      if (!failed[i]) continue;
      const Vec2 q = px(paths[i].back());
      const double h = std::max(6.0, spec.robots[i].radius * s + 3);
      const Stroke xs(Color::rgb(0x333333), 2.2);
      d.line(q + Vec2(-h, -h), q + Vec2(h, h), xs);
      d.line(q + Vec2(-h, h), q + Vec2(h, -h), xs);
      ls.color = Color::rgb(0x333333);
      halo_text(d, q + Vec2(9, -9), "P_1", ls);
    }
  });
  return render::plot_figure(p, 860, 860);
}

// ---- Fig. 4: selected images of Simulation 3 ----

// A magnified box in the scene's upper-right corner around the capture: the last steps of
// every path, the agents in their state colours with their ids and distances to T, and a
// frame in the main view showing the magnified area.
void capture_inset(DrawList& d, const FigureRun& run, const FigureStep& st,
                   const render::View& view, double k) {
  const render::SceneAgent& e = st.frame.agents.back();
  // The evader and the robots at the capture: those catching it or within 2 m of it (a robot
  // searching far away is left out of the magnified box).
  auto at_capture = [&](const render::SceneAgent& a) {
    return a.evader || (!a.failed && (a.state == "catch" || (a.pose.p - e.pose.p).norm() < 2.0));
  };
  double half = 0.6;
  for (const auto& a : st.frame.agents)
    if (at_capture(a)) half = std::max(half, (a.pose.p - e.pose.p).cwiseAbs().maxCoeff() + 0.7);
  const Rect vp = view.viewport();
  const double side = std::round(250 * k);
  const Rect box{vp.x1 - side - 12 * k, vp.y0 + 12 * k, vp.x1 - 12 * k, vp.y0 + 12 * k + side};
  const Vec2 c = e.pose.p;
  const render::View zoom(c.x() - half, c.y() - half, c.x() + half, c.y() + half, box.inset(1));
  // The magnified area in the main view, and a leader line to the box.
  const Vec2 a0 = view.to_px({c.x() - half, c.y() + half}),
             a1 = view.to_px({c.x() + half, c.y() - half});
  const Stroke frame(Color::rgb(0x777777), 1.0 * k, {4 * k, 3 * k});
  d.rect({a0.x(), a0.y(), a1.x(), a1.y()}, std::nullopt, frame);
  d.line({a1.x(), a0.y()}, {box.x0 + (box.x1 - box.x0) * 0.5, box.y1}, frame);
  d.rect(box, render::colors::white, Stroke(Color::rgb(0x555555), 1.2 * k));
  d.push_clip(box.inset(1));
  const int from = st.frame.step - 15;
  for (size_t i = 0; i < st.frame.agents.size(); ++i) {
    if (!at_capture(st.frame.agents[i])) continue;
    std::vector<Vec2> path;
    for (const auto& s : run.steps)
      if (s.frame.step >= from && s.frame.step <= st.frame.step)
        path.push_back(zoom.to_px(s.frame.agents[i].pose.p));
    const bool ev = st.frame.agents[i].evader;
    d.polyline(
        path,
        Stroke(ev ? render::kEvaderColor.with_alpha(0.55f) : Color::rgb(0x3c4b5c, 0.45f), 1.6 * k));
  }
  const Color ink = kInk;
  for (const auto& a : st.frame.agents) {
    if (!at_capture(a)) continue;
    const Vec2 p = zoom.to_px(a.pose.p);
    const double r = zoom.len(a.radius);
    const Color fill = a.evader   ? render::kEvaderColor
                       : a.failed ? render::kFailedColor
                                  : render::state_color(a.state);
    d.circle(p, r, fill, Stroke(a.evader ? Color::rgb(0x7a0000) : ink, 1.4 * k));
    const Vec2 u(std::cos(a.pose.heading), -std::sin(a.pose.heading));
    d.line(p + u * (0.4 * r), p + u * (r + 4 * k),
           Stroke(a.evader ? Color::rgb(0x7a0000) : ink, 2.0 * k));
    TextStyle ts;
    ts.size = 13 * k;
    ts.bold = true;
    ts.color = a.evader ? render::colors::white : ink;
    ts.anchor = Anchor::Center;
    ts.valign = VAlign::Middle;
    d.text(p, a.evader ? std::string("T") : std::to_string(a.id), ts);
    if (a.evader) continue;
    // The distance to T, outside the robot on its far side from T.
    const Vec2 q = zoom.to_px(e.pose.p);
    const Vec2 dir = (q - p).norm() > 1e-9 ? Vec2((q - p).normalized()) : Vec2(1, 0);
    TextStyle ds;
    ds.size = 11 * k;
    ds.color = Color::rgb(0x444444);
    ds.anchor = Anchor::Center;
    ds.valign = VAlign::Middle;
    Vec2 at = p - dir * (r + 16 * k);
    at = Vec2(std::clamp(at.x(), box.x0 + 18 * k, box.x1 - 18 * k),
              std::clamp(at.y(), box.y0 + 26 * k, box.y1 - 10 * k));
    halo_text(d, at, fmt("%.2f", (a.pose.p - e.pose.p).norm()), ds);
  }
  d.pop_clip();
  TextStyle cap;
  cap.size = 12 * k;
  cap.color = ink;
  cap.anchor = Anchor::Left;
  cap.valign = VAlign::Top;
  d.text({box.x0 + 6 * k, box.y0 + 5 * k}, "the capture magnified: distances to T (m)", cap);
}

struct Snapshot {
  int step = 0;
  std::string title;
};

// The panels' steps: (a) the start, (b) the last step before the evader is moved by hand,
// (c) the step it is moved at, (d) the capture (the run's last step).
int fig4_step(const FigureRun& run, char panel) {
  const int tp = teleport_step(run.spec).value_or(last_step(run) / 2);
  switch (panel) {
    case 'a':
      return 0;
    case 'b':
      return tp - 1;
    case 'c':
      return tp;
    default:
      return last_step(run);
  }
}

Snapshot fig4_snapshot(const FigureRun& run, char panel) {
  const int step = fig4_step(run, panel);
  switch (panel) {
    case 'a':
      return {step, "Simulation 3 (a): initial environment"};
    case 'b':
      return {step, "Simulation 3 (b): " + states_in_brief(run, step)};
    case 'c':
      return {step, "Simulation 3 (c): T moved, " + states_in_brief(run, step)};
    default:
      return {step,
              std::string("Simulation 3 (d): ") +
                  (run.result.capture_step ? "the evader is captured" : "the end of the run")};
  }
}

DrawList fig4(const Context& ctx, char panel) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim3.yaml");
  const WorldSpec& spec = run.spec;
  const Snapshot snap = fig4_snapshot(run, panel);
  const FigureStep& st = run.at_step(snap.step);
  const std::optional<int> tp = teleport_step(spec);
  const std::optional<Vec2> to = teleport_position(spec);
  render::SceneOptions opt;
  opt.width = 720;
  opt.height = 720;
  opt.title = snap.title;
  opt.overlays.trails = true;
  opt.overlays.ideal = true;
  const render::Trails trails = trails_until(run, st.frame.step, tp);
  DrawList d = render::draw_scene(spec, st.frame, opt, &trails);
  const render::View view = render::scene_view(spec, st.frame, opt);
  const double k = scene_scale(opt);
  if (tp && to && st.frame.step >= *tp) draw_teleport(d, run, view, *tp, *to, k);
  d.push_clip(view.viewport());
  TextStyle ts;
  ts.size = 12 * k;
  ts.color = render::kEvaderColor.mix(render::colors::black, 0.35f);
  ts.anchor = Anchor::Center;
  ts.valign = VAlign::Top;
  if (tp && to && st.frame.step < *tp && panel == 'b') {
    // Where T will be put.
    const Vec2 q = view.to_px(*to);
    const double r = std::max(2.5, view.len(spec.evader.radius));
    d.stroke_circle(q, r, Stroke(render::kEvaderColor, 1.4 * k, {3 * k, 2.5 * k}));
    halo_text(d, q + Vec2(0, r + 4 * k), "T is put here at step " + std::to_string(*tp), ts);
  }
  const render::SceneAgent& e = st.frame.agents.back();
  const Vec2 ep = view.to_px(e.pose.p);
  const double er = std::max(2.5, view.len(e.radius));
  const bool captured = st.frame.outcome && *st.frame.outcome == Outcome::Captured;
  if (captured) d.stroke_circle(ep, er + 5 * k, Stroke(kCaptureColor, 2.0 * k));
  d.pop_clip();  // (the scene labels T itself)
  if (captured) capture_inset(d, run, st, view, k);
  return d;
}

// ---- captions, written from the runs ----

std::string capitalized(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

// "3", "−2", "0.45": a world value as the figures print it (a true minus sign).
std::string num_text(double v) {
  std::string s = fmt("%.3g", v);
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

// Whether the segment a–b passes through an obstacle: "the pillar" (the world's only circle
// obstacle), "a pillar" or "an obstacle"; empty when the line is clear.
std::string obstacle_between(const WorldSpec& spec, const Vec2& a, const Vec2& b) {
  int circles = 0;
  for (const auto& o : spec.obstacles) circles += o.kind == Obstacle::Kind::Circle;
  auto cross = [](const Vec2& u, const Vec2& w) { return u.x() * w.y() - u.y() * w.x(); };
  for (const auto& o : spec.obstacles) {
    if (o.kind == Obstacle::Kind::Circle) {
      const Vec2 d = b - a;
      const double t =
          std::clamp((o.center - a).dot(d) / std::max(1e-12, d.squaredNorm()), 0.0, 1.0);
      if ((a + t * d - o.center).norm() < o.radius) return circles == 1 ? "the pillar" : "a pillar";
    } else {
      for (size_t i = 0; i < o.points.size(); ++i) {
        const Vec2 p = o.points[i], q = o.points[(i + 1) % o.points.size()];
        const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a), d3 = cross(q - p, a - p),
                     d4 = cross(q - p, b - p);
        if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return "an obstacle";
      }
    }
  }
  return "";
}

// ts_1: the first time a robot that has the evader loses it (its first predict span after
// pursue or catch): (robot index, step).
std::optional<std::pair<int, int>> first_loss(const FigureRun& run) {
  std::optional<std::pair<int, int>> best;
  const auto spans = state_spans(run);
  for (size_t i = 0; i < spans.size(); ++i)
    for (size_t k = 1; k < spans[i].size(); ++k)
      if (spans[i][k].state == "predict" && on_target(spans[i][k - 1].state)) {
        if (!best || spans[i][k].from < best->second)
          best = std::make_pair(static_cast<int>(i), spans[i][k].from);
        break;
      }
  return best;
}

// The step from which every robot has the evader (pursue or catch) until the end, if any.
std::optional<int> all_on_target_from(const FigureRun& run) {
  int from = 0;
  for (const auto& sp : state_spans(run)) {
    if (sp.empty() || !on_target(sp.back().state)) return std::nullopt;
    size_t k = sp.size() - 1;
    while (k > 0 && on_target(sp[k - 1].state) && sp[k - 1].to + 1 == sp[k].from) --k;
    from = std::max(from, sp[k].from);
  }
  return from;
}

// "T is captured at step N, robots 1 and 2 catching" (or how the run ends).
std::string ending_with_catchers(const FigureRun& run) {
  std::string s = ending_text(run);
  if (run.result.capture_step) {
    const auto c = robots_in(run, "catch", *run.result.capture_step);
    if (!c.empty()) s += ", " + robots_text(c) + (c.size() > 1 ? " catching" : " catching it");
  }
  return s;
}

std::string no_failure_text(const FigureRun& run) {
  return first_failure(run) ? std::string() : " No robot fails in this simulation.";
}

std::string fig1_caption(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim1.yaml");
  const WorldSpec& spec = run.spec;
  std::string c = "initial environment of Simulation 1 (worlds/lilcs_sim1.yaml) at step 0 — ";
  if (spec.bounds)
    c += "a " + num_text(spec.bounds->xmax - spec.bounds->xmin) + " × " +
         num_text(spec.bounds->ymax - spec.bounds->ymin) + " walled arena";
  else
    c += "an open plane";
  int circles = 0;
  for (const auto& o : spec.obstacles) circles += o.kind == Obstacle::Kind::Circle;
  const int others = static_cast<int>(spec.obstacles.size()) - circles;
  std::vector<std::string> things;
  if (circles) things.push_back(number_word(circles) + (circles == 1 ? " pillar" : " pillars"));
  if (others)
    things.push_back(number_word(others) + (others == 1 ? " other obstacle" : " other obstacles"));
  if (!things.empty()) c += " with " + join_and(things);
  std::vector<std::string> ids;
  for (const auto& r : spec.robots) ids.push_back(std::to_string(r.id));
  c += ", robots of ID " + join_and(ids) + " and the evader T";
  const double range = spec.robots.front().sensing_range;
  c += "; the dashed ring is the sensing range S_{max} = " + num_text(range) + " around T: ";
  std::vector<std::string> far;
  for (const auto& r : spec.robots) {
    const double d = (r.pose.p - spec.evader.pose.p).norm();
    if (d > r.sensing_range)
      far.push_back("the robot of ID " + std::to_string(r.id) + " (" + fmt("%.1f", d) + " from T)");
  }
  if (far.empty())
    c += "every robot is within it";
  else
    c += (far.size() == spec.robots.size() ? "" : "only ") + join_and(far) +
         (far.size() == 1 ? " is" : " are") + " out of it";
  return c + ". Then " + story(run, 1, 1) + ".";
}

std::string fig2_caption(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim1.yaml");
  const int last = last_step(run);
  std::string c =
      "state variations of each robot in Simulation 1 (worlds/lilcs_sim1.yaml) — m_state (1 "
      "search, 2 pursue, "
      "3 catch, 4 predict) against the time step, from the first decision (step 1) to ";
  c += run.result.capture_step ? "the capture at step " + std::to_string(*run.result.capture_step)
                               : "the end at step " + std::to_string(last);
  c += ". " + capitalized(story(run, 1, last)) + ".";
  if (const auto loss = first_loss(run)) {
    const auto [i, step] = *loss;
    c += " ts_1 = " + std::to_string(step) + " marks where robot " +
         std::to_string(run.spec.robots[i].id) + " first loses the evader";
    std::string behind;
    for (int k : {step - 1, step}) {
      const auto& f = run.at_step(std::max(0, k)).frame;
      if (behind.empty())
        behind = obstacle_between(run.spec, f.agents[i].pose.p, f.agents.back().pose.p);
    }
    c += behind.empty() ? "." : ", hidden behind " + behind + ".";
  }
  if (const auto all = all_on_target_from(run); all && *all > 1 && *all < last) {
    bool pursuing = true;  // every robot pursues (none catches) from there on
    for (const auto& sp : state_spans(run))
      for (const auto& x : sp)
        if (x.to >= *all && x.state != "pursue") pursuing = false;
    c += " From step " + std::to_string(*all) + " on all " +
         number_word(static_cast<int>(run.spec.robots.size())) + " robots " +
         (pursuing ? "pursue T" : "pursue or catch T") + " until the end.";
  }
  return c + no_failure_text(run);
}

std::string fig3_caption(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim2.yaml");
  const WorldSpec& spec = run.spec;
  std::vector<std::string> s_names, ids;
  for (const auto& r : spec.robots)
    s_names.push_back("S_" + std::to_string(r.id)), ids.push_back(std::to_string(r.id));
  s_names.push_back("S_T");
  std::string c =
      "trajectories of the robots and the evader in Simulation 2 (worlds/lilcs_sim2.yaml). " +
      join_and(s_names) + " are the initial positions of the robots of ID " + join_and(ids) +
      " and of the evader";
  if (const auto f = first_failure(run))
    c += "; P_1 is where the robot of ID " + std::to_string(spec.robots[f->first].id) +
         " becomes dysfunctional (step " + std::to_string(f->second) + ") and stops";
  StoryOptions o;
  o.failed_where = " at P_1";
  c += ". " + capitalized(story(run, 1, last_step(run), o)) + ". " +
       capitalized(ending_with_catchers(run)) +
       (run.result.capture_step ? " (filled circles: the positions at the capture)." : ".");
  return c;
}

// The last step the Fig. 4(c) caption tells: the end of the predictions begun at the hand
// move, plus the step after (where they end up).
int fig4c_told_until(const FigureRun& run, int tp) {
  int until = tp;
  for (const auto& sp : state_spans(run))
    if (const StateSpan* s = span_at(sp, tp); s && s->state == "predict")
      until = std::max(until, s->to + 1);
  return std::min(until, last_step(run));
}

std::string fig4_caption(const Context& ctx, char panel) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim3.yaml");
  const WorldSpec& spec = run.spec;
  const int step = fig4_step(run, panel);
  const std::optional<int> tp = teleport_step(spec);
  const std::optional<Vec2> to = teleport_position(spec);
  std::string c = "Simulation 3 (worlds/lilcs_sim3.yaml)";
  switch (panel) {
    case 'a': {
      c += ", the initial environment at step 0 — ";
      std::vector<int> seers;
      const auto spans = state_spans(run);
      for (size_t i = 0; i < spans.size(); ++i)
        if (const StateSpan* sp = span_at(spans[i], 1); sp && on_target(sp->state))
          seers.push_back(spec.robots[i].id);
      if (seers.empty())
        c += "no robot sees the evader T";
      else
        c += (seers.size() == 1 ? "only " : "") + robots_text(seers) +
             (seers.size() == 1 ? " sees" : " see") + " the evader T";
      c += ": " + story(run, 1, 1);
      break;
    }
    case 'b': {
      c += " at step " + std::to_string(step) +
           (tp ? ", the last step before T is moved by hand" : "") + " — " + states_at(run, step);
      if (!robots_in(run, "pursue", step).empty() || !robots_in(run, "catch", step).empty())
        c += "; × marks the ideal positions of the robots that have T";
      if (tp && to)
        c += "; the dashed ring marks (" + num_text(to->x()) + ", " + num_text(to->y()) +
             "), where T is put at step " + std::to_string(*tp);
      break;
    }
    case 'c': {
      c += " at step " + std::to_string(step) + " — ";
      if (!tp) {
        c += states_at(run, step);
        break;
      }
      std::vector<int> seeing;
      for (const std::string st : {"pursue", "catch"})
        for (int id : robots_in(run, st, step)) seeing.push_back(id);
      std::sort(seeing.begin(), seeing.end());
      c += "T has been moved by hand (dashed arrow)" +
           (seeing.empty() ? std::string(" out of every robot's sight")
                           : ", " + robots_text(seeing) +
                                 (seeing.size() == 1 ? " still has it" : " still have it"));
      std::vector<int> predicting;
      bool in_vain = true;
      const auto spans = state_spans(run);
      for (size_t i = 0; i < spans.size(); ++i)
        if (const StateSpan* sp = span_at(spans[i], step); sp && sp->state == "predict") {
          predicting.push_back(static_cast<int>(i));
          const StateSpan* next = span_at(spans[i], sp->to + 1);
          in_vain = in_vain && next && next->state == "search";
        }
      if (!predicting.empty()) {
        StoryOptions o;
        o.ongoing = false;
        o.to_the_end = false;
        c += "; " + std::string(in_vain ? "the prediction is in vain: " : "") +
             story(run, step, fig4c_told_until(run, step), predicting, o) +
             " (× marks where each predicts T)";
      }
      const std::string rest = states_at(run, step, [&] {
        std::vector<int> others;
        for (size_t i = 0; i < spec.robots.size(); ++i)
          if (std::find(predicting.begin(), predicting.end(), static_cast<int>(i)) ==
              predicting.end())
            others.push_back(static_cast<int>(i));
        return others;
      }());
      if (!rest.empty()) c += "; " + rest;
      break;
    }
    default: {
      const int from = tp ? fig4c_told_until(run, *tp) + 1 : 1;
      c += " at step " + std::to_string(step) + ", " +
           (run.result.capture_step ? std::string("the capture (ringed)")
                                    : std::string("the end of the run")) +
           " — ";
      const std::string s = story(run, from, step);
      if (!s.empty()) c += (tp ? "after the hand move: " : "") + s + "; ";
      c += ending_with_catchers(run) + ". Trails show every path since step 0";
      break;
    }
  }
  return c + ".";
}

std::string fig5_caption(const Context& ctx) {
  const FigureRun& run = shipped_run(ctx, "lilcs_sim3.yaml");
  const int last = last_step(run);
  std::string c =
      "state variations of each robot in Simulation 3 (worlds/lilcs_sim3.yaml) — m_state against "
      "the time step. ";
  if (const auto tp = teleport_step(run.spec)) {
    c += "Until the hand move: " + story(run, 1, *tp - 1) + ". T is moved by hand at step " +
         std::to_string(*tp) + ": " + story(run, *tp, last) + ". ";
  } else {
    c += capitalized(story(run, 1, last)) + ". ";
  }
  return c + capitalized(ending_with_catchers(run)) + "." + no_failure_text(run);
}

}  // namespace

void add_lilcs_figures(Registry& r) {
  r.add({"lilcs-fig1", {"LILCS paper, Fig. 1: ", fig1_caption}, fig1});
  r.add({"lilcs-fig2", {"LILCS paper, Fig. 2: ", fig2_caption}, fig2});
  r.add({"lilcs-fig3", {"LILCS paper, Fig. 3: ", fig3_caption}, fig3});
  for (const char panel : {'a', 'b', 'c', 'd'})
    r.add({"lilcs-fig4" + std::string(1, panel),
           {"LILCS paper, Fig. 4(" + std::string(1, panel) + "): ",
            [panel](const Context& c) { return fig4_caption(c, panel); }},
           [panel](const Context& c) { return fig4(c, panel); }});
  r.add({"lilcs-fig5", {"LILCS paper, Fig. 5: ", fig5_caption}, [](const Context& c) {
           return fig5(c);
         }});
}

}  // namespace hunt::figures
