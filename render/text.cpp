#include "render/text.h"

#include <optional>

#include "output/regular_file.h"

#include "hunt/errors.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>

namespace hunt::render {

std::u32string utf8_decode(const std::string& s) {
  std::u32string out;
  out.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xe0) == 0xc0) {
      n = 1;
      cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2;
      cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3;
      cp = c & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      if (i + k >= s.size()) {
        ok = false;
        break;
      }
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xc0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (cc & 0x3f);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(cp);
    i += n + 1;
  }
  return out;
}

namespace {

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xc0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xe0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else {
    out += static_cast<char>(0xf0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (c & 0x3f));
  }
}

constexpr double kSubScale = 0.7, kSubShift = 0.25, kSupShift = -0.38;

}  // namespace

std::vector<TextRun> parse_markup(const std::string& utf8, bool markup) {
  const std::u32string s = utf8_decode(utf8);
  std::vector<TextRun> runs;
  auto add = [&](char32_t c, double scale, double shift) {
    if (runs.empty() || runs.back().scale != scale || runs.back().shift != shift)
      runs.push_back(TextRun{{}, {}, scale, shift});
    runs.back().text.push_back(c);
    append_utf8(runs.back().utf8, c);
  };
  if (!markup) {
    for (char32_t c : s) add(c, 1.0, 0.0);
    return runs;
  }
  for (size_t i = 0; i < s.size(); ++i) {
    const char32_t c = s[i];
    if (c == U'\\' && i + 1 < s.size()) {
      add(s[++i], 1.0, 0.0);
      continue;
    }
    if ((c == U'_' || c == U'^') && i + 1 < s.size()) {
      const double shift = c == U'_' ? kSubShift : kSupShift;
      if (s[i + 1] == U'{') {
        size_t j = i + 2;
        for (; j < s.size() && s[j] != U'}'; ++j) {
          if (s[j] == U'\\' && j + 1 < s.size()) ++j;
          add(s[j], kSubScale, shift);
        }
        i = j;  // at '}' (or the end)
      } else {
        add(s[++i], kSubScale, shift);
      }
      continue;
    }
    add(c, 1.0, 0.0);
  }
  return runs;
}

struct Font::Impl {
  FT_Library lib = nullptr;
  FT_Face face[2] = {nullptr, nullptr};  // regular, bold
  // Here rather than in ~Font, so a constructor that throws (a missing font) frees them too.
  ~Impl() {
    for (FT_Face f : face)
      if (f) FT_Done_Face(f);
    if (lib) FT_Done_FreeType(lib);
  }
  struct Glyph {
    int w = 0, h = 0, u = 0, v = 0;
    int left = 0, top = 0;
    double advance = 0;  // px, unhinted
    FT_UInt index = 0;
  };
  std::map<std::tuple<int, char32_t, long>, Glyph> cache;  // (face, char, size in 1/64 px)
  int shelf_x = 1, shelf_y = 1, shelf_h = 0;
  long current_size[2] = {-1, -1};

  void set_size(int f, long size64) {
    if (current_size[f] == size64) return;
    FT_Set_Char_Size(face[f], 0, size64, 72, 72);
    current_size[f] = size64;
  }
};

Font::Font(const std::string& dir) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->lib) != 0) throw std::runtime_error("FreeType: cannot initialise");
  const char* files[2] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"};
  for (int f = 0; f < 2; ++f) {
    const std::string path = dir + "/" + files[f];
    // FreeType would block on a FIFO and read a device for ever: a regular file only.
    const std::optional<std::string> kind = regular_file_problem(path, kMaxReadBackBytes);
    if (kind && f == 0 && kind->rfind("cannot be opened", 0) != 0)
      throw InputError(path, 0, 0, "",
                       *kind + ", not a font: set $HUNT_FONT_DIR to a directory holding " +
                           std::string(files[0]));
    if (kind || FT_New_Face(impl_->lib, path.c_str(), 0, &impl_->face[f]) != 0) {
      if (f == 1 && impl_->face[0]) {  // no bold face: fall back to the regular one
        impl_->face[1] = nullptr;
        break;
      }
      // A bad input, not an internal failure (exit 2): the place to look and what to set.
      throw InputError(path, 0, 0, "",
                       "cannot load the font: set $HUNT_FONT_DIR to a directory holding " +
                           std::string(files[0]) + " (the build's default " + HUNT_FONT_DIR +
                           " comes with Debian's fonts-dejavu-core)");
    }
  }
  FT_Face f0 = impl_->face[0];
  if (const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(f0, FT_SFNT_OS2));
      os2 && os2->sCapHeight > 0)
    cap_height_ = static_cast<double>(os2->sCapHeight) / f0->units_per_EM;
  descender_ = -static_cast<double>(f0->descender) / f0->units_per_EM;
  atlas_.pixels.assign(static_cast<size_t>(atlas_.width) * atlas_.height, 0);
}

Font::~Font() = default;

bool Font::has_glyph(char32_t c) const { return FT_Get_Char_Index(impl_->face[0], c) != 0; }

double Font::valign_offset(VAlign v, double size) const {
  switch (v) {
    case VAlign::Baseline:
      return 0.0;
    case VAlign::Top:
      return cap_height_ * size;
    case VAlign::Middle:
      return cap_height_ * size / 2;
    case VAlign::Bottom:
      return -descender_ * size;
  }
  return 0.0;
}

TextLayout Font::layout(const std::string& utf8, const TextStyle& style) {
  std::lock_guard<std::mutex> lock(mu_);
  Impl& m = *impl_;
  const int f = style.bold && m.face[1] ? 1 : 0;
  FT_Face face = m.face[f];
  TextLayout out;
  double pen = 0;
  FT_UInt prev = 0;
  for (const TextRun& run : parse_markup(utf8, style.markup)) {
    const double size = style.size * run.scale;
    const long size64 = std::max(64L, std::lround(size * 4) * 16);  // quarter pixels
    const double shift_px = std::round(run.shift * style.size);
    prev = 0;  // no kerning across size changes
    for (char32_t c : run.text) {
      auto key = std::make_tuple(f, c, size64);
      auto it = m.cache.find(key);
      if (it == m.cache.end()) {
        m.set_size(f, size64);
        Impl::Glyph g;
        g.index = FT_Get_Char_Index(face, c);
        if (FT_Load_Glyph(face, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
          const FT_GlyphSlot slot = face->glyph;
          const FT_Bitmap& bm = slot->bitmap;
          g.w = static_cast<int>(bm.width);
          g.h = static_cast<int>(bm.rows);
          g.left = slot->bitmap_left;
          g.top = slot->bitmap_top;
          g.advance = slot->linearHoriAdvance / 65536.0;
          if (g.w > 0 && g.h > 0 && bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
            if (m.shelf_x + g.w + 1 > atlas_.width) {
              m.shelf_x = 1;
              m.shelf_y += m.shelf_h + 1;
              m.shelf_h = 0;
            }
            while (m.shelf_y + g.h + 1 > atlas_.height) {
              atlas_.height *= 2;
              atlas_.pixels.resize(static_cast<size_t>(atlas_.width) * atlas_.height, 0);
            }
            g.u = m.shelf_x;
            g.v = m.shelf_y;
            for (int y = 0; y < g.h; ++y)
              std::memcpy(&atlas_.pixels[static_cast<size_t>(g.v + y) * atlas_.width + g.u],
                          bm.buffer + static_cast<ptrdiff_t>(y) * bm.pitch, g.w);
            m.shelf_x += g.w + 1;
            m.shelf_h = std::max(m.shelf_h, g.h);
            ++atlas_.generation;
          } else {
            g.w = g.h = 0;
          }
        }
        it = m.cache.emplace(key, g).first;
      }
      const Impl::Glyph& g = it->second;
      if (prev && g.index && FT_HAS_KERNING(face)) {
        m.set_size(f, size64);
        FT_Vector k;
        if (FT_Get_Kerning(face, prev, g.index, FT_KERNING_UNFITTED, &k) == 0) pen += k.x / 64.0;
      }
      if (g.w > 0) {
        PlacedGlyph p;
        p.x = std::floor(pen + g.left + 0.5);
        p.y = shift_px - g.top;
        p.w = g.w;
        p.h = g.h;
        p.u = g.u;
        p.v = g.v;
        out.glyphs.push_back(p);
      }
      pen += g.advance;
      prev = g.index;
    }
  }
  out.width = pen;
  out.x_start = style.anchor == Anchor::Left     ? 0.0
                : style.anchor == Anchor::Center ? -pen / 2
                                                 : -pen;
  out.baseline_dy = valign_offset(style.valign, style.size);
  return out;
}

double Font::measure(const std::string& utf8, const TextStyle& style) {
  return layout(utf8, style).width;
}

std::string font_dir() {
  const char* env = std::getenv("HUNT_FONT_DIR");
  return env && *env ? env : HUNT_FONT_DIR;
}

const char* builtin_font_dir() { return HUNT_FONT_DIR; }

Font& default_font() {
  static Font font(font_dir());
  return font;
}

}  // namespace hunt::render
