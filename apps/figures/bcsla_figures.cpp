// Seed 000 (BCSLA) figures.
#include <algorithm>
#include <cmath>

#include "apps/figures/figure.h"
#include "core/sensing.h"
#include "render/plot.h"
#include "render/scene.h"
#include "render/text.h"

namespace hunt::figures {

using render::Anchor;
using render::Color;
using render::DrawList;
using render::Plot;
using render::Stroke;
using render::TextStyle;
using render::VAlign;

namespace {

Vec2 on(const Vec2& c, double r, double a) { return {c.x() + r * std::cos(a), c.y() - r * std::sin(a)}; }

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
    const Color fill = t == 4 ? Color::rgb(0xfdd9b5) : t % 2 ? Color::rgb(0xc6dbef) : Color::rgb(0xdeebf7);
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
    for (const auto& q : o.points) lo = std::min({lo, q.x() - 1, q.y() - 1}), hi = std::max({hi, q.x() + 1, q.y() + 1});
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
  p.extras.push_back([spec, centre, robot, obstacle](DrawList& d, const std::function<Vec2(const Vec2&)>& px) {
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
    for (const auto& a : spec.robots) d.circle(px(a.pose.p), std::max(2.5, a.radius * s), robot, ink);
    d.circle(px(spec.evader.pose.p), std::max(2.5, spec.evader.radius * s), render::kEvaderColor, ink);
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

}  // namespace

void add_bcsla_figures(Registry& r) {
  r.add({"bcsla-fig3",
         "Seed 000, Fig. 3: the range sensor S_{range} — nine 40° sectors S_0…S_8 around the robot, "
         "numbered anticlockwise from the reverse of its heading; S_4 faces forward.",
         fig3});
  r.add({"bcsla-fig6a",
         "Seed 000, Fig. 6(a): Simulation 2, environment 1 (worlds/bcsla_sim2_env1.yaml) — no "
         "boundary, sparse clutter; four robots grouped at the origin and the evader at distance d "
         "on the +x axis (Fig. 7a varies d).",
         [](const Context& c) {
           return environment(c, "bcsla_sim2_env1.yaml", "Simulation 2, environment 1: sparse clutter");
         }});
  r.add({"bcsla-fig6b",
         "Seed 000, Fig. 6(b): Simulation 2, environment 2 (worlds/bcsla_sim2_env2.yaml) — no "
         "boundary, dense clutter; the same start, the evader at distance d (Fig. 7b varies d).",
         [](const Context& c) {
           return environment(c, "bcsla_sim2_env2.yaml", "Simulation 2, environment 2: dense clutter");
         }});
}

}  // namespace hunt::figures
