// Text with FreeType and DejaVu Sans (HUNT_FONT_DIR): layout, measurement and a glyph atlas.
//
// Markup (TextStyle::markup, on by default): `_x` makes the next character a subscript and
// `^x` a superscript; `_{...}` / `^{...}` take a group. `\_`, `\^`, `\{`, `\}` and `\\` are the
// literal characters. So "θ_p", "u_3", "L_G", "x_{ab}^2". Unicode subscript characters (u₃,
// U+2080–U+209C) need no markup: DejaVu Sans has the glyphs. Greek letters are plain UTF-8.
// Sub/superscripts are set at 70% size, shifted down 0.25 em / up 0.38 em.
//
// Both backends use the same layout: the GL backend draws the glyphs from the atlas at the
// positions computed here; the SVG backend emits <text>/<tspan> with the same font family,
// sizes, shifts and the vertical offset computed here, and lets the viewer place the glyphs
// (with DejaVu Sans installed the metrics are the same).
//
// Thread-safe: one process-wide Font (default_font()) behind a mutex.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "render/draw_list.h"

namespace hunt::render {

// A run of text at one size and baseline shift (what one SVG <tspan> holds).
struct TextRun {
  std::u32string text;
  std::string utf8;
  double scale = 1.0;  // of the style's size
  double shift = 0.0;  // baseline shift in em, positive = down (subscript)
};

// Splits text into runs (markup applied, or one run when markup is off).
std::vector<TextRun> parse_markup(const std::string& utf8, bool markup);
std::u32string utf8_decode(const std::string& s);  // invalid bytes become U+FFFD

// A glyph placed by layout, in the text's own frame: x along the baseline from the anchor
// point, y down, before rotation. Atlas rectangle in texels.
struct PlacedGlyph {
  double x = 0, y = 0;  // top-left of the bitmap
  int w = 0, h = 0;     // bitmap size (0 for spaces)
  int u = 0, v = 0;     // atlas position
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;
  double width = 0;        // advance width of the whole text, px
  double baseline_dy = 0;  // the baseline's offset from the anchor point (valign), px
  double x_start = 0;      // where the text starts relative to the anchor point (anchor), px
};

// Glyph atlas: 8-bit coverage, rows of `width` bytes; grows in height when full.
struct GlyphAtlas {
  int width = 1024, height = 1024;
  std::vector<uint8_t> pixels;
  uint64_t generation = 0;  // bumped whenever pixels change
};

class Font {
 public:
  // Loads DejaVuSans.ttf and DejaVuSans-Bold.ttf (optional) from `dir`. A missing font is
  // hunt::InputError (exit status 2) naming the file and $HUNT_FONT_DIR; a FreeType that
  // cannot start, std::runtime_error.
  explicit Font(const std::string& dir);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Lays out text (anchors and valign applied; rotation is the caller's business).
  TextLayout layout(const std::string& utf8, const TextStyle& style);
  double measure(const std::string& utf8, const TextStyle& style);  // advance width, px
  // Font metrics in em units.
  double cap_height() const { return cap_height_; }
  double descender() const { return descender_; }  // positive
  bool has_glyph(char32_t c) const;

  // The atlas (lock the mutex while reading it during an upload).
  const GlyphAtlas& atlas() const { return atlas_; }
  std::mutex& mutex() { return mu_; }
  // Baseline offset for a valign, px (the same number the SVG backend uses).
  double valign_offset(VAlign v, double size) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GlyphAtlas atlas_;
  std::mutex mu_;
  double cap_height_ = 0.729, descender_ = 0.236;
};

// The process-wide font, loaded on first use from font_dir(). Throws like Font(dir), and
// again on the next call (commands call it before they write anything, to fail early).
Font& default_font();
// $HUNT_FONT_DIR when set and not empty, else builtin_font_dir().
std::string font_dir();
// The font directory fixed at compile time (HUNT_FONT_DIR).
const char* builtin_font_dir();

}  // namespace hunt::render
