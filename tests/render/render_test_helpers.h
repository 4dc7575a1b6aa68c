// Helpers for the renderer's tests: goldens (HUNT_UPDATE_GOLDEN=1 rewrites them), image
// comparisons and pixel probes.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "test_helpers.h"
#include "render/image.h"
#include "render/png_writer.h"

namespace render_test {

inline std::string golden_path(const std::string& name) {
  std::string p = hunt_test::source_dir();  // += rather than +: see tests/test_helpers.h
  p += "/tests/render/golden/";
  p += name;
  return p;
}
inline bool update_goldens() {
  const char* e = std::getenv("HUNT_UPDATE_GOLDEN");
  return e && *e && std::string(e) != "0";
}

// Pixels whose channels differ by more than `tol`; compares RGB only.
inline size_t count_differing(const hunt::render::Image& a, const hunt::render::Image& b, int tol) {
  size_t bad = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t* p = a.at(x, y);
      const uint8_t* q = b.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > tol) {
          ++bad;
          break;
        }
    }
  return bad;
}

// True when every channel of the pixel is within tol/255 of the colour.
inline bool pixel_is(const hunt::render::Image& img, int x, int y, float r, float g, float b,
                     int tol = 3) {
  const uint8_t* p = img.at(x, y);
  const int e[3] = {int(std::lround(r * 255)), int(std::lround(g * 255)),
                    int(std::lround(b * 255))};
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[c]) - e[c]) > tol) return false;
  return true;
}

inline std::string pixel_str(const hunt::render::Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
}

// Distinct colours and the share of non-background pixels: a picture is "not blank".
inline size_t non_background(const hunt::render::Image& img) {
  const uint8_t* bg = img.at(0, 0);
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) ++n;
    }
  return n;
}

}  // namespace render_test
