#include "render/svg_backend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/text.h"

namespace hunt::render {

std::string svg_num(double v) {
  if (!std::isfinite(v)) return "0";
  long long k = std::llround(v * 100.0);
  if (k == 0) return "0";
  const bool neg = k < 0;
  if (neg) k = -k;
  std::string s = std::to_string(k / 100);
  const int frac = static_cast<int>(k % 100);
  if (frac) {
    char buf[4];
    std::snprintf(buf, sizeof buf, "%02d", frac);
    std::string f = buf;
    if (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return neg ? "-" + s : s;
}

namespace {

std::string hex(const Color& c) {
  auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c.r), b(c.g), b(c.b));
  return buf;
}

std::string opacity(double a) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.3f", a);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

void paint(std::string& o, const char* what, const std::optional<Color>& c) {
  o += ' ';
  o += what;
  o += "=\"";
  if (!c || c->a <= 0) {
    o += "none\"";
    return;
  }
  o += hex(*c) + "\"";
  if (c->a < 1) o += std::string(" ") + what + "-opacity=\"" + opacity(c->a) + "\"";
}

void stroke_attrs(std::string& o, const std::optional<Color>& c, double width) {
  if (!c || c->a <= 0 || width <= 0) return;
  paint(o, "stroke", c);
  o += " stroke-width=\"" + svg_num(width) + "\"";
}

void points(std::string& o, const std::vector<Vec2>& pts) {
  o += " points=\"";
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) o += ' ';
    o += svg_num(pts[i].x()) + "," + svg_num(pts[i].y());
  }
  o += '"';
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

Vec2 on_circle(const Vec2& c, double r, double a) {
  return {c.x() + r * std::cos(a), c.y() - r * std::sin(a)};
}

std::string wedge_path(const WedgeItem& w) {
  const double span = w.a1 - w.a0;
  std::string d;
  auto pt = [&](const Vec2& p) { return svg_num(p.x()) + " " + svg_num(p.y()); };
  auto arc = [&](double r, double to, bool ccw, bool large) {
    // Anticlockwise on screen is SVG's negative sweep direction.
    return "A" + svg_num(r) + " " + svg_num(r) + " 0 " + (large ? "1" : "0") + " " +
           (ccw ? "0" : "1") + " " + pt(on_circle(w.c, r, to));
  };
  if (span >= kTwoPi - 1e-9) {  // full disc or ring: two half arcs per circle
    const double m = w.a0 + kPi;
    d = "M" + pt(on_circle(w.c, w.r_outer, w.a0)) + arc(w.r_outer, m, true, false) +
        arc(w.r_outer, w.a0, true, false) + "Z";
    if (w.r_inner > 0)
      d += "M" + pt(on_circle(w.c, w.r_inner, w.a0)) + arc(w.r_inner, m, false, false) +
           arc(w.r_inner, w.a0, false, false) + "Z";
    return d;
  }
  const bool large = span > kPi;
  d = "M" + pt(on_circle(w.c, w.r_outer, w.a0)) + arc(w.r_outer, w.a1, true, large);
  if (w.r_inner > 0)
    d += "L" + pt(on_circle(w.c, w.r_inner, w.a1)) + arc(w.r_inner, w.a0, false, large);
  else
    d += "L" + pt(w.c);
  return d + "Z";
}

}  // namespace

std::string svg_element(const Item& item, const std::string& attrs) {
  std::string o;
  if (const auto* c = std::get_if<CircleItem>(&item)) {
    o += "<circle" + attrs + " cx=\"" + svg_num(c->c.x()) + "\" cy=\"" + svg_num(c->c.y()) +
         "\" r=\"" + svg_num(c->r) + "\"";
    paint(o, "fill", c->fill);
    stroke_attrs(o, c->stroke, c->stroke_width);
    o += "/>\n";
  } else if (const auto* pg = std::get_if<PolygonItem>(&item)) {
    o += "<polygon" + attrs;
    points(o, pg->pts);
    paint(o, "fill", pg->fill);
    stroke_attrs(o, pg->stroke, pg->stroke_width);
    o += "/>\n";
  } else if (const auto* pl = std::get_if<PolylineItem>(&item)) {
    o += "<polyline" + attrs;
    points(o, pl->pts);
    o += " fill=\"none\"";
    stroke_attrs(o, pl->stroke.color, pl->stroke.width);
    o += " stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (!pl->stroke.dash.empty()) {
      o += " stroke-dasharray=\"";
      for (size_t i = 0; i < pl->stroke.dash.size(); ++i) {
        if (i) o += ' ';
        o += svg_num(pl->stroke.dash[i]);
      }
      o += '"';
    }
    o += "/>\n";
  } else if (const auto* w = std::get_if<WedgeItem>(&item)) {
    o += "<path" + attrs + " d=\"" + wedge_path(*w) + "\"";
    if (w->r_inner > 0 && w->a1 - w->a0 >= kTwoPi - 1e-9) o += " fill-rule=\"evenodd\"";
    paint(o, "fill", w->fill);
    stroke_attrs(o, w->stroke, w->stroke_width);
    o += "/>\n";
  } else if (const auto* t = std::get_if<TextItem>(&item)) {
    const Font& font = default_font();
    const TextStyle& s = t->style;
    const double dy = font.valign_offset(s.valign, s.size);
    o += "<text" + attrs + " xml:space=\"preserve\" x=\"" + svg_num(t->pos.x()) + "\" y=\"" +
         svg_num(t->pos.y() + dy) + "\" font-size=\"" + svg_num(s.size) + "\"";
    if (s.anchor == Anchor::Center) o += " text-anchor=\"middle\"";
    if (s.anchor == Anchor::Right) o += " text-anchor=\"end\"";
    if (s.bold) o += " font-weight=\"bold\"";
    paint(o, "fill", s.color);
    if (std::abs(s.rotation) > 1e-9)
      o += " transform=\"rotate(" + svg_num(-rad2deg(s.rotation)) + " " + svg_num(t->pos.x()) +
           " " + svg_num(t->pos.y()) + ")\"";
    o += ">";
    const auto runs = parse_markup(t->text, s.markup);
    if (runs.size() == 1 && runs[0].scale == 1.0 && runs[0].shift == 0.0) {
      o += escape(runs[0].utf8);
    } else {
      double shift = 0;  // current baseline shift, px
      for (const TextRun& r : runs) {
        const double target = std::round(r.shift * s.size);
        o += "<tspan";
        if (r.scale != 1.0) o += " font-size=\"" + svg_num(s.size * r.scale) + "\"";
        if (target != shift) o += " dy=\"" + svg_num(target - shift) + "\"";
        o += ">" + escape(r.utf8) + "</tspan>";
        shift = target;
      }
    }
    o += "</text>\n";
  } else if (const auto* p = std::get_if<PathItem>(&item)) {
    o += "<path" + attrs + " d=\"";
    for (const auto& ring : p->rings) {
      for (size_t i = 0; i < ring.size(); ++i)
        o += (i ? "L" : "M") + svg_num(ring[i].x()) + " " + svg_num(ring[i].y());
      o += "Z";
    }
    o += "\" fill-rule=\"evenodd\"";
    paint(o, "fill", p->fill);
    o += "/>\n";
  }
  return o;
}

std::string svg_clip_def(const Rect& r, const std::string& id) {
  const double x0 = std::round(r.x0), y0 = std::round(r.y0), x1 = std::round(r.x1),
               y1 = std::round(r.y1);
  return "<clipPath id=\"" + id + "\"><rect x=\"" + svg_num(x0) + "\" y=\"" + svg_num(y0) +
         "\" width=\"" + svg_num(std::max(0.0, x1 - x0)) + "\" height=\"" +
         svg_num(std::max(0.0, y1 - y0)) + "\"/></clipPath>\n";
}

std::string svg_open(int width, int height, const Color& background) {
  std::string o;
  const std::string W = std::to_string(width), H = std::to_string(height);
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W + "\" height=\"" + H +
       "\" viewBox=\"0 0 " + W + " " + H + "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + W + "\" height=\"" + H + "\"";
  paint(o, "fill", background);
  o += "/>\n";
  return o;
}

std::string to_svg(const DrawList& list) {
  std::string o;
  o.reserve(4096 + list.size() * 96);
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += svg_open(list.width(), list.height(), list.background());
  int clip_id = 0, open_groups = 0;
  for (const Item& item : list.items()) {
    if (const auto* cp = std::get_if<ClipPush>(&item)) {
      const std::string id = "c" + std::to_string(++clip_id);
      o += svg_clip_def(cp->rect, id);
      o += "<g clip-path=\"url(#" + id + ")\">\n";
      ++open_groups;
    } else if (std::holds_alternative<ClipPop>(item)) {
      if (open_groups > 0) {
        o += "</g>\n";
        --open_groups;
      }
    } else {
      o += svg_element(item);
    }
  }
  while (open_groups-- > 0) o += "</g>\n";
  o += "</svg>\n";
  return o;
}

}  // namespace hunt::render
