// BCSLA figures.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "experiments/batch.h"
#include "experiments/batch_stats.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"
#include "figures/figure.h"
#include "figures/figure_run.h"
#include "figures/run_story.h"
#include "hunt/sensing.h"
#include "render/plot.h"
#include "render/scene.h"
#include "render/text.h"
#include "strategies/bcsla/angular_matching.h"

namespace hunt::figures {

using render::Anchor;
using render::Color;
using render::DrawList;
using render::Plot;
using render::Stroke;
using render::TextStyle;
using render::VAlign;

namespace {

Vec2 on(const Vec2& c, double r, double a) {
  return {c.x() + r * std::cos(a), c.y() - r * std::sin(a)};
}

// An arc (anticlockwise from a0 to a1) ending in an arrow head.
void arc_arrow(DrawList& d, const Vec2& c, double r, double a0, double a1, const Stroke& s) {
  std::vector<Vec2> pts;
  const int n = 48;
  for (int i = 0; i <= n; ++i) pts.push_back(on(c, r, a0 + (a1 - a0) * i / n));
  const Vec2 tip = pts.back(), prev = pts[n - 3];
  pts.resize(n - 2);
  d.polyline(pts, s);
  d.arrow(prev, tip, s, 12, 9);
}

// Fig. 3: the range sensor S_range — nine 40° sectors S_0..S_8 around the robot, numbered
// anticlockwise from the reverse of the heading (S_4 faces forward).
DrawList fig3(const Context&) {
  DrawList d(720, 720);
  const Vec2 c(360, 385);
  const double R = 255, rr = 40, heading = kPi / 2;
  const Color ink = Color::rgb(0x222222);
  TextStyle title;
  title.size = 20;
  title.bold = true;
  title.anchor = Anchor::Center;
  title.valign = VAlign::Middle;
  d.text({360, 34}, "Range sensor S_{range}: nine 40° sectors", title);

  for (int t = 0; t < kSectors; ++t) {
    const double a0 = heading + sector_lo(t), a1 = heading + sector_hi(t);
    const Color fill = t == 4  ? Color::rgb(0xfdd9b5)
                       : t % 2 ? Color::rgb(0xc6dbef)
                               : Color::rgb(0xdeebf7);
    d.wedge(c, rr + 6, R, a0, a1, fill, Stroke(Color::rgb(0x4f6d8f), 1.4));
    TextStyle ts;
    ts.size = 21;
    ts.bold = true;
    ts.anchor = Anchor::Center;
    ts.valign = VAlign::Middle;
    ts.color = ink;
    d.text(on(c, 0.76 * R, (a0 + a1) / 2), "S_" + std::to_string(t), ts);
  }
  // 40° of the front sector.
  const double f0 = heading + sector_lo(4), f1 = heading + sector_hi(4);
  std::vector<Vec2> arc;
  for (int i = 0; i <= 24; ++i) arc.push_back(on(c, 0.5 * R, f0 + (f1 - f0) * i / 24));
  d.polyline(arc, Stroke(ink, 1.6));
  TextStyle small;
  small.size = 15;
  small.anchor = Anchor::Center;
  small.valign = VAlign::Middle;
  small.color = ink;
  d.text(on(c, 0.5 * R + 4, heading + 0.47), "40°", small);

  // The reverse of the heading, where S_0 starts, and the numbering direction.
  const double back = heading + kPi;
  d.line(c, on(c, R + 40, back), Stroke(ink, 1.4, {7, 5}));
  TextStyle lab = small;
  lab.anchor = Anchor::Left;
  lab.size = 14;
  d.text(on(c, R + 28, back) + Vec2(10, 4), "reverse of the heading (−π): S_0 starts here", lab);
  arc_arrow(d, c, R + 20, back + 0.12, back + 1.25, Stroke(Color::rgb(0xc0392b), 2.2));
  TextStyle red = small;
  red.color = Color::rgb(0xc0392b);
  red.anchor = Anchor::Left;
  d.text(on(c, R + 30, back + 1.0) + Vec2(6, 0), "anticlockwise", red);
  // The sensing range, along the border of S_1 and S_2.
  const double ar = heading + sector_hi(1) - 0.06;
  d.arrow(on(c, 0.5 * (rr + R), ar), on(c, R, ar), Stroke(ink, 1.4), 10, 8);
  d.arrow(on(c, 0.5 * (rr + R), ar), on(c, rr + 6, ar), Stroke(ink, 1.4), 10, 8);
  d.text(on(c, R + 10, ar), "s_{max}", lab);

  // The robot with its heading.
  d.circle(c, rr, Color::rgb(0xff7f0e), Stroke(ink, 2.0));
  d.arrow(c, on(c, rr + 56, heading), Stroke(ink, 3.0), 16, 13);
  TextStyle hs = small;
  hs.anchor = Anchor::Left;
  d.text(on(c, rr + 50, heading) + Vec2(10, 0), "heading", hs);
  TextStyle id = small;
  id.bold = true;
  id.size = 16;
  d.text(c + Vec2(0, 14), "R_i", id);
  return d;
}

// Fig. 2: leader adjustment. Five robots approach the evader from one side (anticlockwise
// 1, 3, 2, 5, 4); angular matching AM(R_i, r_s) with robot 1 as the leader sends robots to
// the × points — the far ones cross the group — while robot 2 (the middle one) as the leader
// gives the + points and an orderly motion. The assignments are computed by the strategy's
// own angular_matching.
DrawList fig2(const Context&) {
  const std::vector<int> ids = {1, 3, 2, 5, 4};
  const double rho = 3.0, r_s = 2.0;
  std::vector<bcsla::Member> team;
  for (size_t k = 0; k < ids.size(); ++k) {
    const double a = deg2rad(30.0 * static_cast<double>(k));
    team.push_back({ids[k], Vec2(rho * std::cos(a), rho * std::sin(a))});
  }
  const Vec2 c_T = Vec2::Zero();
  struct Panel {
    size_t leader;
    render::Marker mark;
    Color color;
    bool letters;
  };
  const std::vector<Panel> panels = {{0, render::Marker::Cross, Color::rgb(0xc0392b), false},
                                     {2, render::Marker::Plus, Color::rgb(0x1f6fb4), true}};
  DrawList d(1200, 640);
  TextStyle title;
  title.size = 18;
  title.bold = true;
  title.anchor = Anchor::Center;
  d.text({600, 30}, "Leader adjustment: angular matching AM(R_i, r_s) with five robots", title);
  for (size_t q = 0; q < panels.size(); ++q) {
    const Panel& pn = panels[q];
    const bcsla::Matching m = bcsla::angular_matching(team, pn.leader, c_T, r_s);
    const double dlm = bcsla::max_displacement(team, m);
    Plot p;
    char buf[160];
    std::snprintf(buf, sizeof buf, "ID %d as the leader (%s): largest move %.2f m",
                  team[pn.leader].id, pn.letters ? "+" : "×", dlm);
    p.title = buf;
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    p.equal_aspect = true;
    p.xlim = std::make_pair(-3.8, 3.8);
    p.ylim = std::make_pair(-3.8, 3.8);
    p.legend = render::LegendPos::BottomLeft;
    render::Series circle;
    circle.label = "besieging circle r_s";
    circle.color = Color::rgb(0x7f7f7f);
    circle.dash = {7, 5};
    circle.width = 1.4;
    for (int i = 0; i <= 120; ++i)
      circle.points.emplace_back(r_s * std::cos(2 * kPi * i / 120),
                                 r_s * std::sin(2 * kPi * i / 120));
    p.add(circle);
    render::Series robots;
    robots.label = "robots";
    robots.color = render::state_color("surround");
    robots.width = 0;
    robots.marker = render::Marker::Circle;
    robots.marker_size = 9;
    render::Series marks;
    marks.label = pn.letters ? "+ : ideal points for leader 2" : "× : ideal points for leader 1";
    marks.color = pn.color;
    marks.width = 0;
    marks.marker = pn.mark;
    marks.marker_size = 13;
    render::Series evader = robots;
    evader.label = "evader T";
    evader.color = render::kEvaderColor;
    evader.points = {c_T};
    for (size_t k = 0; k < team.size(); ++k) {
      robots.points.push_back(team[k].p);
      marks.points.push_back(m.ideal[k]);
    }
    p.extras.push_back([team, m, pn](DrawList& dl, const std::function<Vec2(const Vec2&)>& px) {
      for (size_t k = 0; k < team.size(); ++k) {
        const Vec2 a = px(team[k].p), b = px(m.ideal[k]);
        const Vec2 u = (b - a).normalized();
        dl.arrow(a + 7 * u, b - 8 * u, Stroke(pn.color.mix(render::colors::white, 0.25f), 1.6), 10,
                 8);
      }
      TextStyle ts;
      ts.size = 14;
      ts.bold = true;
      ts.anchor = Anchor::Center;
      ts.valign = VAlign::Middle;
      for (size_t k = 0; k < team.size(); ++k) {
        const Vec2 out = team[k].p.normalized();
        dl.text(px(team[k].p + 0.32 * out), std::to_string(team[k].id), ts);
      }
      TextStyle ms = ts;
      ms.color = pn.color;
      ms.size = 13;
      for (size_t k = 0; k < team.size(); ++k) {
        // The paper's names: × points numbered by the robot heading there, + points a..e by n.
        const std::string name = pn.letters ? std::string(1, static_cast<char>('a' + m.slot[k]))
                                            : std::to_string(team[k].id);
        dl.text(px(m.ideal[k] * 0.8), name, ms);
      }
    });
    p.add(marks);
    p.add(robots);
    p.add(evader);
    p.draw(d, {600.0 * static_cast<double>(q), 50, 600.0 * static_cast<double>(q + 1), 640});
  }
  return d;
}

// Figs. 5a–d: selected images of Simulation 1 (worlds/bcsla_sim1.yaml). The paper shows the
// start, the evader first seen, the team re-adjusting after robot 4 fails during the pursuit,
// and the capture. Here the moments come from the run itself — the start, 20 steps after the
// first failure, the first sighting (the summary's first_seen_at) and the last step — in step
// order, whatever order the run has them in; the captions tell what the run does there.
enum class Sim1Moment { Start, Failed, Seen, Catch, Middle, End };

struct Sim1Panel {
  Sim1Moment moment;
  int step;
};

const FigureRun& sim1_run(const Context& ctx) { return shipped_run(ctx, "bcsla_sim1.yaml"); }

std::vector<Sim1Panel> sim1_panels(const FigureRun& run) {
  const int last = last_recorded_step(run);
  std::vector<Sim1Panel> p = {{Sim1Moment::Start, 0}};
  if (const auto f = first_failure(run))
    p.push_back({Sim1Moment::Failed, std::min(last, f->second + 20)});
  if (const auto seen = run.result.fact("first_seen_at"))
    p.push_back({Sim1Moment::Seen, static_cast<int>(*seen)});
  p.push_back({Sim1Moment::End, last});
  // Four panels: the first catch, else steps halfway between the others, when moments are missing.
  if (p.size() < 4)
    if (const auto c = run.result.fact("first_catch_at"))
      p.push_back({Sim1Moment::Catch, static_cast<int>(*c)});
  std::stable_sort(p.begin(), p.end(),
                   [](const Sim1Panel& a, const Sim1Panel& b) { return a.step < b.step; });
  while (p.size() < 4) {
    size_t gap = 0;
    for (size_t i = 1; i < p.size(); ++i)
      if (p[i].step - p[i - 1].step > p[gap + 1].step - p[gap].step) gap = i - 1;
    p.insert(p.begin() + static_cast<long>(gap) + 1,
             {Sim1Moment::Middle, (p[gap].step + p[gap + 1].step) / 2});
  }
  p.resize(4);
  return p;
}

// "lower left", "upper right", "centre", ...: where a point lies in the arena, by thirds.
std::string place(const Vec2& q, const Bounds& b) {
  auto third = [](double v, double lo, double hi) {
    const double f = (v - lo) / std::max(1e-9, hi - lo);
    return f < 1.0 / 3 ? 0 : f > 2.0 / 3 ? 2 : 1;
  };
  const int x = third(q.x(), b.xmin, b.xmax), y = third(q.y(), b.ymin, b.ymax);
  const char* const ys[] = {"lower", "middle", "upper"};
  const char* const xs[] = {"left", "centre", "right"};
  if (x == 1 && y == 1) return "centre";
  if (y == 1) return std::string("middle ") + xs[x];
  if (x == 1) return std::string(ys[y]) + " middle";
  return std::string(ys[y]) + " " + xs[x];
}

// The robots not failed at `step` (indices).
std::vector<int> working_at(const FigureRun& run, int step) {
  std::vector<int> out;
  const auto& f = run.at_step(step).frame;
  for (size_t i = 0; i < run.spec.robots.size(); ++i)
    if (!f.agents.at(i).failed) out.push_back(static_cast<int>(i));
  return out;
}

// The failed robot and step of the Failed panel, and whether the others were on T then.
struct Sim1Failure {
  int robot = 0, id = 0, step = 0;
  bool pursuit = false;  // a working robot was surrounding or catching at the failure
};

Sim1Failure sim1_failure(const FigureRun& run) {
  Sim1Failure f;
  const auto ff = first_failure(run);
  if (!ff) return f;
  f.robot = ff->first;
  f.id = run.spec.robots[ff->first].id;
  f.step = ff->second;
  const auto& fr = run.at_step(f.step).frame;
  for (int i : working_at(run, f.step)) f.pursuit = f.pursuit || on_target(fr.agents[i].state);
  return f;
}

// The panel's title above the scene.
std::string sim1_title(const FigureRun& run, const Sim1Panel& p) {
  switch (p.moment) {
    case Sim1Moment::Start:
      return "initial positions";
    case Sim1Moment::Failed: {
      const Sim1Failure f = sim1_failure(run);
      return "robot " + std::to_string(f.id) + " has failed" +
             (f.pursuit ? ", the others re-adjust" : ", the team still searches");
    }
    case Sim1Moment::Seen:
      return "T is seen for the first time";
    case Sim1Moment::Catch:
      return "the circle shrinks to r_c";
    case Sim1Moment::Middle:
      return "the hunt";
    case Sim1Moment::End:
      return run.result.capture_step ? "T is captured" : "the run ends";
  }
  return "";
}

// The caption after "BCSLA paper, Fig. 5(x): ", from the run.
std::string sim1_caption(const FigureRun& run, size_t index) {
  const auto panels = sim1_panels(run);
  const Sim1Panel& p = panels.at(index);
  const int prev = index > 0 ? panels[index - 1].step : 0;
  const int n = static_cast<int>(run.spec.robots.size());
  std::string c = "Simulation 1 (worlds/bcsla_sim1.yaml) at step " + std::to_string(p.step) + " — ";
  const std::optional<double> seen = run.result.fact("first_seen_at");
  switch (p.moment) {
    case Sim1Moment::Start: {
      Vec2 centre = Vec2::Zero();
      for (const auto& r : run.spec.robots) centre += r.pose.p;
      centre /= static_cast<double>(std::max(1, n));
      double spread = 0;
      for (const auto& r : run.spec.robots) spread = std::max(spread, (r.pose.p - centre).norm());
      c += "the start: the " + number_word(n) + " robots start " +
           (spread < 2.0 ? "grouped" : "spread out");
      if (run.spec.bounds)
        c += " in the " + place(centre, *run.spec.bounds) + " of the arena, the evader T in the " +
             place(run.spec.evader.pose.p, *run.spec.bounds);
      c += "; then " + story(run, 1, 1) + " (the dispersion search)";
      break;
    }
    case Sim1Moment::Failed: {
      const Sim1Failure f = sim1_failure(run);
      std::vector<int> others;
      for (int i : working_at(run, f.step)) others.push_back(i);
      c += "robot " + std::to_string(f.id) + " fails at step " + std::to_string(f.step) +
           " and stops where it is (grey, an obstacle to the others from then on)";
      if (f.pursuit) {
        c += ", during the pursuit: " + story(run, prev + 1, p.step, others) +
             " — the others re-adjust on a " + number_word(static_cast<int>(others.size())) +
             "-point circle (N " + std::to_string(n) + " → " + std::to_string(others.size()) + ")";
      } else {
        c += " while the team is still searching: " + states_at(run, f.step, others);
        c += seen ? "; T is first seen only at step " + std::to_string(static_cast<int>(*seen))
                  : "; T is never seen in this run";
        c += ". The paper narrates this failure during the pursuit, the others re-adjusting on a " +
             number_word(n - 1) + "-point circle; in this run it comes before any robot has seen T";
      }
      break;
    }
    case Sim1Moment::Seen: {
      c += "T is seen for the first time (first_seen_at): " +
           story(run, prev + 1, p.step, working_at(run, prev));
      const auto& f = run.at_step(p.step).frame;
      bool surround = false;
      for (int i : working_at(run, p.step)) surround = surround || f.agents[i].state == "surround";
      if (surround)
        c += "; the team leaves the dispersion search for the besieging circle r_s around T (× the "
             "ideal positions on it)" +
             (f.leader ? ", robot " + std::to_string(f.leader) + " its leader (gold ring)"
                       : std::string());
      break;
    }
    case Sim1Moment::Catch:
    case Sim1Moment::Middle:
      c += story(run, prev + 1, p.step, working_at(run, prev));
      break;
    case Sim1Moment::End: {
      const std::string s = story(run, prev + 1, p.step, working_at(run, prev));
      c += (s.empty() ? "" : s + "; ") + ending_text(run);
      if (run.result.capture_step)
        c += ": the circle has shrunk to r_c and T has no feasible direction left";
      break;
    }
  }
  return c + ". Trails, ideal positions, the leader's ring and the strategy's circles are drawn.";
}

DrawList fig5(const Context& ctx, size_t index) {
  const FigureRun& run = sim1_run(ctx);
  const Sim1Panel p = sim1_panels(run).at(index);
  render::Trails trails;
  const FigureStep* shown = nullptr;
  for (const auto& s : run.steps) {
    if (s.frame.step > p.step) break;
    trails.add(s.frame);
    shown = &s;
  }
  render::SceneOptions opt;
  opt.width = opt.height = 800;
  opt.overlays.trails = true;
  opt.overlays.circles = true;
  opt.overlays.ideal = p.moment != Sim1Moment::Start;
  opt.overlays.leader = true;
  opt.title = "Simulation 1 (" + std::string(1, static_cast<char>('a' + index)) +
              "): " + sim1_title(run, p);
  return render::draw_scene(run.spec, shown->frame, opt, &trails);
}

// Figs. 6a/6b: the two boundary-free environments of Simulation 2 — the shipped worlds'
// obstacles, the robots grouped at the origin, the evader on the +x axis and the distance d
// that Fig. 7 varies.
DrawList environment(const Context& ctx, const std::string& file, const std::string& title) {
  const WorldSpec spec = load_shipped_world(ctx, file);
  Plot p;
  p.title = title;
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  p.equal_aspect = true;
  p.grid = false;
  double lo = -26, hi = 26;
  for (const auto& o : spec.obstacles) {
    for (const auto& q : o.points)
      lo = std::min({lo, q.x() - 1, q.y() - 1}), hi = std::max({hi, q.x() + 1, q.y() + 1});
    if (o.kind == Obstacle::Kind::Circle)
      lo = std::min({lo, o.center.x() - o.radius - 1, o.center.y() - o.radius - 1}),
      hi = std::max({hi, o.center.x() + o.radius + 1, o.center.y() + o.radius + 1});
  }
  p.xlim = std::make_pair(lo, hi);
  p.ylim = std::make_pair(lo, hi);
  p.legend = render::LegendPos::TopRight;
  const Color robot = render::state_color("search"), obstacle = render::kObstacleColor;
  render::Series rs;
  rs.label = "robots (start)";
  rs.color = robot;
  rs.width = 0;
  rs.marker = render::Marker::Circle;
  p.add(rs);
  render::Series es = rs;
  es.label = "evader (start, d = 6)";
  es.color = render::kEvaderColor;
  p.add(es);
  render::Series os = rs;
  os.label = std::to_string(spec.obstacles.size()) + " obstacles";
  os.color = obstacle;
  os.marker = render::Marker::Square;
  p.add(os);
  Vec2 centre = Vec2::Zero();
  for (const auto& a : spec.robots) centre += a.pose.p;
  centre /= static_cast<double>(std::max<size_t>(1, spec.robots.size()));
  p.extras.push_back(
      [spec, centre, robot, obstacle](DrawList& d, const std::function<Vec2(const Vec2&)>& px) {
        const double s = (px({1, 0}) - px({0, 0})).norm();  // pixels per metre
        const Stroke edge(obstacle.mix(render::colors::black, 0.4f), 0.8);
        for (const auto& o : spec.obstacles) {
          if (o.kind == Obstacle::Kind::Circle) {
            d.circle(px(o.center), o.radius * s, obstacle, edge);
          } else {
            std::vector<Vec2> pts;
            for (const auto& q : o.points) pts.push_back(px(q));
            d.polygon(std::move(pts), obstacle, edge);
          }
        }
        const Stroke ink(Color::rgb(0x222222), 0.8);
        for (const auto& a : spec.robots)
          d.circle(px(a.pose.p), std::max(2.5, a.radius * s), robot, ink);
        d.circle(px(spec.evader.pose.p), std::max(2.5, spec.evader.radius * s),
                 render::kEvaderColor, ink);
        // d: from the group's centre to the evader, drawn just below the axis.
        const Vec2 a = px(centre), b = px(spec.evader.pose.p);
        const Vec2 off(0, 14);
        const Stroke dim(Color::rgb(0x222222), 1.3);
        d.line(a + Vec2(0, 6), a + off + Vec2(0, 5), dim);
        d.line(b + Vec2(0, 6), b + off + Vec2(0, 5), dim);
        const Vec2 m = (a + b) / 2 + off;
        d.arrow(m, a + off, dim, 7, 6);
        d.arrow(m, b + off, dim, 7, 6);
        TextStyle ts;
        ts.size = 14;
        ts.bold = true;
        ts.anchor = Anchor::Center;
        ts.valign = VAlign::Top;
        d.text(m + Vec2(0, 4), "d", ts);
      });
  return render::plot_figure(p, 760, 760);
}

// One grid point of a Fig. 7 sweep's aggregate.csv.
struct Fig7Point {
  double d = 0;
  long runs = 0, captured = 0, never_found = 0;
  double rate = 0, lo = 0, hi = 0;            // capture rate, Wilson 95%
  double rmst = 0, rmst_lo = 0, rmst_hi = 0;  // steps restricted to max_steps, 95%
  double nf = 0, nf_lo = 0, nf_hi = 0;        // never-found share, Wilson 95%
};

// aggregate.csv → approach → points by d (the evader's x; the robots start at the origin).
std::map<std::string, std::vector<Fig7Point>> read_fig7(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error(csv.string() + ": cannot be read");
  const std::vector<std::string> head = csv_split(line);
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    throw std::runtime_error(csv.string() + ": no column '" + name + "' (not a Fig. 7 sweep?)");
  };
  const size_t c_team = col("team.strategy"), c_d = col("evader.pose[0]"), c_runs = col("runs"),
               c_cap = col("captured"), c_rate = col("capture_rate"),
               c_lo = col("capture_ci95_low"), c_hi = col("capture_ci95_high"),
               c_rmst = col("rmst_steps"), c_rmst_lo = col("rmst_ci95_low"),
               c_rmst_hi = col("rmst_ci95_high"), c_nf = col("never_found");
  std::map<std::string, std::vector<Fig7Point>> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_split(line);
    if (f.size() != head.size())
      throw std::runtime_error(csv.string() + ": malformed row: " + line);
    Fig7Point p;
    p.d = std::stod(f[c_d]);
    p.runs = std::stol(f[c_runs]);
    p.captured = std::stol(f[c_cap]);
    p.rate = std::stod(f[c_rate]);
    p.lo = std::stod(f[c_lo]);
    p.hi = std::stod(f[c_hi]);
    p.rmst = std::stod(f[c_rmst]);
    // One run has no interval: drawn as a point without a bar.
    p.rmst_lo = f[c_rmst_lo].empty() ? p.rmst : std::stod(f[c_rmst_lo]);
    p.rmst_hi = f[c_rmst_hi].empty() ? p.rmst : std::stod(f[c_rmst_hi]);
    if (f[c_nf].empty())
      throw std::runtime_error(csv.string() +
                               ": no never_found count (results.csv of an older "
                               "hunt, without first_seen: run the sweep again)");
    p.never_found = std::stol(f[c_nf]);
    const Interval95 nf = wilson_interval(p.never_found, p.runs);
    p.nf = static_cast<double>(p.never_found) / static_cast<double>(p.runs);
    p.nf_lo = nf.lo;
    p.nf_hi = nf.hi;
    out[f[c_team]].push_back(p);
  }
  for (auto& [team, pts] : out)
    std::sort(pts.begin(), pts.end(),
              [](const Fig7Point& a, const Fig7Point& b) { return a.d < b.d; });
  return out;
}

// An error bar at x from a to b (pixels), capped at both ends.
void error_bar(DrawList& d, const Vec2& a, const Vec2& b, const Color& c) {
  const Stroke st(c, 1.4);
  d.line(a, b, st);
  d.line(a - Vec2(4, 0), a + Vec2(4, 0), st);
  d.line(b - Vec2(4, 0), b + Vec2(4, 0), st);
}

const std::vector<std::pair<std::string, std::string>> kFig7Approaches = {
    {"bcsla", "BCSLA"}, {"bcslf", "BCSLF"}, {"dsla", "DSLA"}, {"dslf", "DSLF"}};
const std::vector<render::Marker> kFig7Markers = {render::Marker::Circle, render::Marker::Square,
                                                  render::Marker::Triangle,
                                                  render::Marker::Diamond};

// The step cap of a Fig. 7 sweep's world (its `set:` applied): what the restricted mean is
// restricted to.
int fig7_max_steps(const Context& ctx, const std::string& stem) {
  const SweepSpec sweep = load_sweep_file((ctx.sweeps / (stem + ".yaml")).string());
  return load_world_file(sweep.world, sweep.sets, strategy_catalog()).max_steps;
}

// Figs. 7a/7b: the paper plots steps to capture against the initial distance d for the four
// approaches; most runs of environment 1 never capture, so a median of the captures alone (or
// a Kaplan–Meier median, not reached at most points) leaves the panel empty. Three panels
// that are defined at every point instead, each with its 95% interval: (i) the capture rate
// (Wilson), (ii) the steps restricted to max_steps — every run's steps, a timeout counted at
// the cap (RMST, normal interval) — and (iii) the share of runs in which no robot ever sees the
// evader (results.csv's first_seen empty; Wilson). The legend is a row above the panels, so it
// covers no point; the approaches sit side by side at each d. All from aggregate.csv
// (docs/decisions.md A17).
DrawList fig7(const Context& ctx, const std::string& stem, const std::string& env) {
  const auto data = read_fig7(sweep_aggregate(ctx, stem));
  if (data.empty()) throw std::runtime_error(stem + ": the sweep has no results");
  const int cap = fig7_max_steps(ctx, stem);
  double dmin = 1e300, dmax = -1e300;
  long runs = 0;
  for (const auto& [team, pts] : data)
    for (const auto& p : pts)
      dmin = std::min(dmin, p.d), dmax = std::max(dmax, p.d), runs = std::max(runs, p.runs);
  const double pad = std::max(0.8, 0.06 * (dmax - dmin));
  const int W = 900, H = 1180;
  DrawList d(W, H);
  TextStyle title;
  title.size = 17;
  title.bold = true;
  title.anchor = Anchor::Center;
  title.valign = VAlign::Middle;
  d.text({W / 2.0, 22},
         "Fig. 7(" + std::string(stem.back() == '1' ? "a" : "b") + "): " + env +
             ", n = " + std::to_string(runs) + " seeds per point",
         title);
  // The legend: one row, the four approaches.
  {
    TextStyle ls;
    ls.size = 14;
    ls.valign = VAlign::Middle;
    render::Font& font = render::default_font();
    double total = 0;
    for (const auto& a : kFig7Approaches)
      if (data.count(a.first)) total += 52 + font.measure(a.second, ls) + 26;
    double x = (W - total) / 2;
    const double y = 50;
    for (size_t i = 0; i < kFig7Approaches.size(); ++i) {
      if (!data.count(kFig7Approaches[i].first)) continue;  // not in this sweep
      const Color c = render::series_color(static_cast<int>(i));
      d.line({x, y}, {x + 40, y}, Stroke(c, 2.0));
      render::draw_marker(d, kFig7Markers[i], {x + 20, y}, 9, c);  // as the panels draw it
      d.text({x + 52, y}, kFig7Approaches[i].second, ls);
      x += 52 + font.measure(kFig7Approaches[i].second, ls) + 26;
    }
  }
  Plot rate, steps, lost;
  rate.title = "(i) capture rate, with its Wilson 95% interval";
  rate.ylabel = "capture rate";
  rate.ylim = std::make_pair(-0.03, 1.05);
  steps.title =
      "(ii) steps, restricted mean: a timeout counts as max\\_steps = " + std::to_string(cap) +
      " (dashed); 95% interval";
  steps.ylabel = "steps (RMST)";
  steps.ylim = std::make_pair(0.0, cap * 1.06);
  steps.refs.push_back(
      {false, static_cast<double>(cap), "", Stroke(Color::rgb(0x555555), 1.2, {6, 4})});
  lost.title = "(iii) evader never seen by any robot: share of runs, Wilson 95% interval";
  lost.ylabel = "never found";
  lost.xlabel = "initial distance d (m)";
  lost.ylim = std::make_pair(-0.03, 1.05);
  std::vector<double> ds;
  for (const auto& [team, pts] : data)
    for (const auto& p : pts)
      if (std::find(ds.begin(), ds.end(), p.d) == ds.end()) ds.push_back(p.d);
  std::sort(ds.begin(), ds.end());
  std::vector<std::pair<double, std::string>> xt;
  for (double v : ds) xt.emplace_back(v, render::tick_label(v, 1.0));
  for (Plot* p : {&rate, &steps, &lost}) {
    p->xlim = std::make_pair(dmin - pad, dmax + pad);
    p->xticks = xt;
    p->legend = render::LegendPos::None;
  }
  for (size_t i = 0; i < kFig7Approaches.size(); ++i) {
    const auto it = data.find(kFig7Approaches[i].first);
    if (it == data.end()) continue;
    const double dx = (static_cast<double>(i) - 1.5) * 0.22;  // side by side at each d
    const Color c = render::series_color(static_cast<int>(i));
    auto panel = [&](Plot& p, double Fig7Point::*v, double Fig7Point::*lo, double Fig7Point::*hi) {
      render::Series s;
      s.label = kFig7Approaches[i].second;
      s.color = c;
      s.marker = kFig7Markers[i];
      s.marker_size = 9;
      s.width = 1.6;
      for (const auto& q : it->second) s.points.emplace_back(q.d + dx, q.*v);
      p.extras.push_back([pts = it->second, dx, c, lo, hi](
                             DrawList& dl, const std::function<Vec2(const Vec2&)>& px) {
        for (const auto& q : pts) error_bar(dl, px({q.d + dx, q.*lo}), px({q.d + dx, q.*hi}), c);
      });
      p.add(s);
    };
    panel(rate, &Fig7Point::rate, &Fig7Point::lo, &Fig7Point::hi);
    panel(steps, &Fig7Point::rmst, &Fig7Point::rmst_lo, &Fig7Point::rmst_hi);
    panel(lost, &Fig7Point::nf, &Fig7Point::nf_lo, &Fig7Point::nf_hi);
  }
  rate.draw(d, {0, 66, static_cast<double>(W), 420});
  steps.draw(d, {0, 420, static_cast<double>(W), 790});
  lost.draw(d, {0, 790, static_cast<double>(W), static_cast<double>(H)});
  return d;
}

// The caption's account of a Fig. 7 sweep: n and the cap, from its results.
std::string fig7_caption(const Context& ctx, const std::string& stem, const std::string& env) {
  const int cap = fig7_max_steps(ctx, stem);
  const SweepSpec sweep = load_sweep_file((ctx.sweeps / (stem + ".yaml")).string());
  // Whether every approach lost the evader in the same runs at each d (they all search the
  // same way until the first sighting, on the same starts).
  // Read only when the results are there: a caption never runs a sweep (`hunt figures --list`).
  const std::filesystem::path agg =
      sweep_results_dir(ctx.results, (ctx.sweeps / (stem + ".yaml")).string()) / "aggregate.csv";
  std::map<std::string, std::vector<Fig7Point>> data;
  if (missing_results_note(ctx, stem).empty() && std::filesystem::exists(agg))
    data = read_fig7(agg);
  bool alike = data.size() > 1;
  for (const auto& [team, pts] : data) {
    const auto& first = data.begin()->second;
    alike = alike && pts.size() == first.size();
    for (size_t k = 0; alike && k < pts.size(); ++k)
      alike = pts[k].d == first[k].d && pts[k].never_found == first[k].never_found;
  }
  return "steps to capture against the initial distance d in " + env +
         " for BCSLA, BCSLF, DSLA and DSLF, from sweeps/" + stem +
         ".yaml (the evader's initial heading drawn per seed, the same for every approach): n = " +
         std::to_string(sweep.seeds.size()) +
         " runs (seeds) at every point. Three panels, each point with its 95% interval: (i) the "
         "capture rate (captured/n, Wilson interval); (ii) the restricted mean steps (RMST): the "
         "mean over all n runs of the steps each ran, a run that times out counted at max_steps "
         "= " +
         std::to_string(cap) +
         " (the dashed line), so it is defined at every point and a point on the line captured "
         "nothing (mean ± 1.96 s/√n, clipped to the runs' smallest and largest steps); (iii) the "
         "share of runs in which no robot ever saw the "
         "evader (summary.json's first_seen empty; Wilson interval) — those runs fail in the "
         "search, the others that do not capture fail after finding it" +
         std::string(alike ? " (the same share for every approach at each d: they search alike "
                             "until the first sighting, on the same starts)"
                           : "") +
         ". The four approaches are drawn side by side at each d.";
}

}  // namespace

void add_bcsla_figures(Registry& r) {
  r.add(
      {"bcsla-fig2",
       "BCSLA paper, Fig. 2: leader adjustment — five robots approach the evader T from one side; "
       "with ID 1 as the leader, angular matching sends them to the × points and the far robots "
       "cross the group; with ID 2 (the middle robot) as the leader they take the + points a…e "
       "in order and every move is shorter.",
       fig2});
  r.add({"bcsla-fig3",
         "BCSLA paper, Fig. 3: the range sensor S_{range} — nine 40° sectors S_0…S_8 around the "
         "robot, "
         "numbered anticlockwise from the reverse of its heading; S_4 faces forward.",
         fig3});
  for (size_t i = 0; i < 4; ++i) {
    const std::string letter(1, static_cast<char>('a' + i));
    r.add({"bcsla-fig5" + letter,
           {"BCSLA paper, Fig. 5(" + letter + "): ",
            [i](const Context& c) { return sim1_caption(sim1_run(c), i); }},
           [i](const Context& c) { return fig5(c, i); }});
  }
  r.add({"bcsla-fig6a",
         "BCSLA paper, Fig. 6(a): Simulation 2, environment 1 (worlds/bcsla_sim2_env1.yaml) — no "
         "boundary, sparse clutter; four robots grouped at the origin and the evader at distance d "
         "on the +x axis (Fig. 7a varies d).",
         [](const Context& c) {
           return environment(c, "bcsla_sim2_env1.yaml",
                              "Simulation 2, environment 1: sparse clutter");
         }});
  r.add({"bcsla-fig6b",
         "BCSLA paper, Fig. 6(b): Simulation 2, environment 2 (worlds/bcsla_sim2_env2.yaml) — no "
         "boundary, dense clutter; the same start, the evader at distance d (Fig. 7b varies d).",
         [](const Context& c) {
           return environment(c, "bcsla_sim2_env2.yaml",
                              "Simulation 2, environment 2: dense clutter");
         }});
  r.add({"bcsla-fig7a",
         {"BCSLA paper, Fig. 7(a): ",
          [](const Context& c) {
            return fig7_caption(c, "bcsla_fig7_env1", "environment 1 (sparse clutter)");
          }},
         [](const Context& c) { return fig7(c, "bcsla_fig7_env1", "environment 1 (sparse)"); },
         {"bcsla_fig7_env1"}});
  r.add({"bcsla-fig7b",
         {"BCSLA paper, Fig. 7(b): ",
          [](const Context& c) {
            return fig7_caption(c, "bcsla_fig7_env2", "environment 2 (dense clutter)");
          }},
         [](const Context& c) { return fig7(c, "bcsla_fig7_env2", "environment 2 (dense)"); },
         {"bcsla_fig7_env2"}});
}

}  // namespace hunt::figures
