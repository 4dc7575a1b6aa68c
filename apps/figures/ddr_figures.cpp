// Seed 002 (differential-drive tracking) figures.
#include <cmath>

#include "apps/figures/figure.h"
#include "render/plot.h"

namespace hunt::figures {

using render::Color;
using render::DrawList;
using render::Plot;
using render::Stroke;
using render::TextStyle;

namespace {

// Fig. 2: the control space of eq. 14, |u4| ≤ (V_p − |u3|)/b, a rhombus with vertices
// (±V_p, 0) and (0, ±V_p/b); drawn for V_p = 1 m/s, b = 1 m.
DrawList fig2(const Context&) {
  const double vp = 1.0, b = 1.0;
  Plot p;
  p.title = "Control space: |u_4| ≤ (V_p − |u_3|) / b   (V_p = 1 m/s, b = 1 m)";
  p.xlabel = "u_3 (m/s)";
  p.ylabel = "u_4 (rad/s)";
  p.xlim = std::make_pair(-1.4, 1.4);
  p.ylim = std::make_pair(-1.4, 1.4);
  p.equal_aspect = true;
  p.legend = render::LegendPos::TopRight;
  const std::vector<Vec2> rhombus = {{vp, 0}, {0, vp / b}, {-vp, 0}, {0, -vp / b}};
  p.regions.push_back({{rhombus}, Color::rgb(0xcfe1f3), "feasible (u_3, u_4)", true});
  p.refs.push_back({true, 0.0, "", Stroke(Color::rgb(0x888888), 1.0)});
  p.refs.push_back({false, 0.0, "", Stroke(Color::rgb(0x888888), 1.0)});
  render::Series edge;
  edge.label = "|u_4| = (V_p − |u_3|) / b";
  edge.points = {rhombus[0], rhombus[1], rhombus[2], rhombus[3], rhombus[0]};
  edge.color = Color::rgb(0x1f4e79);
  edge.width = 2.4;
  p.add(edge);
  render::Series vertices;
  vertices.points = rhombus;
  vertices.color = Color::rgb(0x1f4e79);
  vertices.width = 0;
  vertices.marker = render::Marker::Circle;
  vertices.marker_size = 8;
  p.add(vertices);
  TextStyle ts;
  ts.size = 13;
  ts.color = Color::rgb(0x1f4e79);
  ts.valign = render::VAlign::Bottom;
  p.texts.push_back({{vp + 0.03, 0.05}, "V_p", ts});
  p.texts.push_back({{0.05, vp / b + 0.04}, "V_p / b", ts});
  ts.anchor = render::Anchor::Right;
  p.texts.push_back({{-vp - 0.03, 0.05}, "−V_p", ts});
  ts.anchor = render::Anchor::Left;
  ts.valign = render::VAlign::Top;
  p.texts.push_back({{0.05, -vp / b - 0.04}, "−V_p / b", ts});
  return render::plot_figure(p, 760, 720);
}

}  // namespace

void add_ddr_figures(Registry& r) {
  r.add({"ddr-fig2",
         "Seed 002, Fig. 2: the DDR's control space (eq. 14), |u_4| ≤ (V_p − |u_3|)/b — a rhombus "
         "with vertices (±V_p, 0) and (0, ±V_p/b), here for V_p = 1 m/s and b = 1 m.",
         fig2});
}

}  // namespace hunt::figures
