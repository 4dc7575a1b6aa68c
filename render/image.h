// An RGBA8 image as read back from the GL backend. Rows are stored bottom-up when
// `bottom_up` is set (OpenGL's order; the PNG writer flips them through libpng's row
// pointers at no cost), top-down otherwise. row(y) always counts from the top.
#pragma once

#include <cstdint>
#include <vector>

namespace hunt::render {

struct Image {
  int width = 0, height = 0;
  bool bottom_up = false;
  std::vector<uint8_t> rgba;  // width * height * 4

  void resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<size_t>(w) * h * 4);
  }
  const uint8_t* row(int y) const {
    const int r = bottom_up ? height - 1 - y : y;
    return rgba.data() + static_cast<size_t>(r) * width * 4;
  }
  uint8_t* row(int y) { return const_cast<uint8_t*>(static_cast<const Image&>(*this).row(y)); }
  // The pixel at column x, row y (from the top): 4 bytes RGBA.
  const uint8_t* at(int x, int y) const { return row(y) + static_cast<size_t>(x) * 4; }
};

}  // namespace hunt::render
