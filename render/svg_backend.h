// Backend 2: the same DrawList as SVG text (vector output for papers). Deterministic: numbers
// are written with at most two decimals (no exponent, no "-0"), colours as #rrggbb with a
// separate opacity, elements in list order, clip paths numbered in order of appearance.
//
// Mapping: circle → <circle>, convex polygon → <polygon> (miter joins, like the GL edge
// distances), polyline → <polyline> with round caps and joins and stroke-dasharray, wedge →
// <path> of arcs, text → <text font-family="DejaVu Sans"> with <tspan> runs for sub/superscripts
// (font-size and dy), text-anchor for the horizontal anchor and the baseline placed where the
// GL backend places it, rotate() for rotated text; filled path → <path fill-rule="evenodd">;
// clip → <clipPath> + <g clip-path>.
#pragma once

#include <string>

#include "render/draw_list.h"

namespace hunt::render {

std::string to_svg(const DrawList& list);

// The pieces to_svg is made of, for pages that assemble a picture from parts (`hunt view`):
// one drawn item as its element (clip items give ""), `attrs` (e.g. ` class="x"`, with its
// leading space) put right after the tag name; a clip rectangle as a <clipPath> with that id;
// the opening <svg ...> tag with the background rectangle (close with "</svg>\n").
std::string svg_element(const Item& item, const std::string& attrs = "");
std::string svg_clip_def(const Rect& r, const std::string& id);
std::string svg_open(int width, int height, const Color& background);

// Fixed number formatting used throughout the SVG ("12.5", "3", "-0.25").
std::string svg_num(double v);

}  // namespace hunt::render
