// PNG with libpng: zlib level 1–3 and PNG_FILTER_NONE by default (measured on this project's
// frames: ~5× faster than libpng's defaults at a similar size), written atomically (a temporary
// file beside the target, then rename: an interrupted run never leaves a truncated PNG under the
// final name).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace hunt::render {

struct PngOptions {
  int level = 3;        // zlib level
  bool filter = false;  // false: PNG_FILTER_NONE; true: libpng's adaptive filters
  bool alpha = false;   // false: write RGB (the picture is opaque), dropping A
  int strategy = 0;  // zlib strategy: 0 Z_DEFAULT_STRATEGY, 1 Z_FILTERED, 2 Z_HUFFMAN_ONLY, 3 Z_RLE
};

// Encodes to memory. Throws std::runtime_error.
std::vector<uint8_t> encode_png(const Image& img, const PngOptions& opt = {});
// Encodes and writes `path` atomically (no fsync: frames are many and disposable).
void write_png(const std::string& path, const Image& img, const PngOptions& opt = {});
// Reads any 8-bit PNG as top-down RGBA (tests, goldens). Throws std::runtime_error.
Image read_png(const std::string& path);

// Writes bytes to `path` through a temporary file and a rename (no fsync).
void write_file_replace(const std::string& path, const void* data, size_t size);
inline void write_file_replace(const std::string& path, const std::string& s) {
  write_file_replace(path, s.data(), s.size());
}

}  // namespace hunt::render
