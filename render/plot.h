// 2-D plots drawn into a DrawList: axes with nice ticks (1-2-5 steps) and labels, line series
// with markers and dashes (NaN points break a line: "missing points"), step plots (state
// variations), reference lines, shaded regions (a polygon, or where a sampled function is > 0,
// contoured by marching squares), contour lines, text in data coordinates, a legend and a title.
//
// Usage: configure a Plot, then draw(list, rect) lays it out inside a pixel rectangle of a
// DrawList (several plots can share one list). Labels use the text markup of text.h
// ("u_3", "θ_p", "L_G").
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.h"

namespace hunt::render {

// ---- ticks ----
// The 1-2-5 step closest to span / target.
double nice_step(double span, int target = 6);
// Multiples of the nice step inside [lo, hi] (with a tiny tolerance).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// The tick label: shortest decimal for the step's precision ("0.5", "-2", "1000").
std::string tick_label(double v, double step);

enum class Marker { None, Circle, Square, Triangle, Diamond, Cross, Plus };

// A marker of size s (px) centred at p, as a plot draws its series' points and legend keys.
void draw_marker(DrawList& d, Marker m, const Vec2& p, double s, const Color& c);

// Plot::draw marks the markers of each series: layer kMarkersLayer + the plot's title, agent
// = the series' index; what follows them, kPlotLayer + the title. Backends ignore marks; a
// test counts a panel's drawn points by them.
inline const std::string kMarkersLayer = "plot-markers:";
inline const std::string kPlotLayer = "plot:";

struct Series {
  std::string label;         // legend text ("" = not in the legend)
  std::vector<Vec2> points;  // data coordinates; a NaN coordinate breaks the line
  Color color = Color::rgb(0x1f77b4);
  double width = 1.6;        // px; 0 = markers only
  std::vector<double> dash;  // px
  Marker marker = Marker::None;
  double marker_size = 7.0;  // px
  bool step = false;         // post-step: horizontal to the next x, then vertical
};

struct RefLine {
  bool vertical = false;  // x = value, else y = value
  double value = 0;
  std::string label;
  Stroke stroke{Color::rgb(0x555555), 1.2, {6, 4}};
};

struct Region {
  std::vector<std::vector<Vec2>> rings;  // data coordinates; even-odd
  Color color = Color::rgb(0xdbe8f5);
  std::string label;
  bool outline = true;  // an anti-aliased edge in the fill colour (GL fills are not)
};

struct Contour {
  std::vector<std::vector<Vec2>> lines;  // data coordinates
  Stroke stroke{Color::rgb(0x000000), 2.5};
  std::string label;
};

struct PlotText {
  Vec2 at;  // data coordinates
  std::string text;
  TextStyle style;
};

// Samples f on an nx × ny grid over [x0, x1] × [y0, y1] (row-major, y outer).
struct Grid {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  int nx = 2, ny = 2;
  std::vector<double> v;
  double at(int i, int j) const { return v[static_cast<size_t>(j) * nx + i]; }
  double x(int i) const { return x0 + (x1 - x0) * i / (nx - 1); }
  double y(int j) const { return y0 + (y1 - y0) * j / (ny - 1); }
  static Grid sample(double x0, double x1, int nx, double y0, double y1, int ny,
                     const std::function<double(double, double)>& f);
};

// Marching squares: the level-`level` lines of a grid, stitched into polylines.
std::vector<std::vector<Vec2>> contour_lines(const Grid& g, double level = 0.0);
// Closed rings bounding { v > level } inside the grid's rectangle (even-odd). For a boolean
// grid (values 0/1) pass level 0.5; for the sign of a function, level 0.
std::vector<std::vector<Vec2>> region_rings(const Grid& g, double level = 0.0);

enum class LegendPos { TopRight, TopLeft, BottomRight, BottomLeft, None };

class Plot {
 public:
  std::string title;
  std::string xlabel, ylabel;
  std::optional<std::pair<double, double>> xlim, ylim;  // default: data range, padded
  // Explicit ticks (value, label) instead of the 1-2-5 ones.
  std::optional<std::vector<std::pair<double, std::string>>> xticks, yticks;
  bool equal_aspect = false;  // one unit is as long on both axes
  bool grid = true;
  LegendPos legend = LegendPos::TopRight;
  double font_size = 13;

  std::vector<Series> series;
  std::vector<RefLine> refs;
  std::vector<Region> regions;
  std::vector<Contour> contours;
  std::vector<PlotText> texts;
  // Free drawing in data coordinates after the series (arrows, robots, ...): called with the
  // list (clipped to the axes) and the data-to-pixel mapping.
  std::vector<std::function<void(DrawList&, const std::function<Vec2(const Vec2&)>&)>> extras;

  Series& add(Series s) { return series.emplace_back(std::move(s)); }

  // Lays the plot out in `area` (pixels) of `list`.
  void draw(DrawList& list, const Rect& area) const;
};

// A whole figure with one plot: a DrawList of width × height.
DrawList plot_figure(const Plot& p, int width = 800, int height = 560);

// A qualitative palette for series (tab10).
Color series_color(int i);

}  // namespace hunt::render
