#include "render/png_writer.h"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "output/temp_file.h"

namespace hunt::render {

namespace {

struct MemSink {
  std::vector<uint8_t>* out;
};

void write_mem(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<MemSink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + n);
}
void flush_mem(png_structp) {}

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* buf = static_cast<char*>(png_get_error_ptr(png));
  if (buf) std::snprintf(buf, 256, "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

// libpng reports errors by longjmp: keep every object with a destructor out of the frames
// between setjmp and png_error. Returns false with `err` filled on failure.
bool encode_c(const Image& img, const PngOptions& opt, const png_bytep* rows,
              std::vector<uint8_t>* out, char* err) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, err, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  MemSink sink{out};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, write_mem, flush_mem);
  png_set_compression_level(png, opt.level);
  png_set_compression_strategy(png, opt.strategy);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, opt.filter ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               8, opt.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (!opt.alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);  // input is RGBA: strip A
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool decode_c(std::FILE* f, Image* img, std::vector<png_bytep>* rows, char* err) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, err, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img->bottom_up = false;
  img->resize(static_cast<int>(w), static_cast<int>(h));
  rows->resize(h);
  for (png_uint_32 y = 0; y < h; ++y)
    (*rows)[y] = img->rgba.data() + static_cast<size_t>(y) * w * 4;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

std::vector<uint8_t> encode_png(const Image& img, const PngOptions& opt) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() < static_cast<size_t>(img.width) * img.height * 4)
    throw std::runtime_error("PNG: empty or inconsistent image");
  std::vector<png_bytep> rows(img.height);
  for (int y = 0; y < img.height; ++y) rows[y] = const_cast<png_bytep>(img.row(y));  // flips
  std::vector<uint8_t> out;
  out.reserve(static_cast<size_t>(img.width) * img.height / 8 + 1024);
  char err[256] = "out of memory";
  if (!encode_c(img, opt, rows.data(), &out, err))
    throw std::runtime_error(std::string("PNG: ") + err);
  return out;
}

void write_file_replace(const std::string& path, const void* data, size_t size) {
  // The hidden name every hunt output is prepared under (output/temp_file.h): created with
  // O_EXCL, so a name planted in advance, or a symlink to another file, is never written.
  std::string templ = temp_template(path, "tmp");
  const int fd = ::mkostemp(templ.data(), O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("cannot create a file beside " + path + ": " + std::strerror(errno));
  const std::string tmp = templ;
  ::fchmod(fd, 0666 & ~process_umask());  // mkostemp made it 0600; give it the mode creat() would
  const char* bytes = static_cast<const char*>(data);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (done != size || !closed) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp + ": " +
                             std::strerror(done != size ? write_errno : errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename into " + path + ": " + std::strerror(e));
  }
}

void write_png(const std::string& path, const Image& img, const PngOptions& opt) {
  const std::vector<uint8_t> bytes = encode_png(img, opt);
  write_file_replace(path, bytes.data(), bytes.size());
}

Image read_png(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    std::fclose(f);
    throw std::runtime_error(path + ": not a PNG file");
  }
  std::rewind(f);
  Image img;
  std::vector<png_bytep> rows;
  char err[256] = "out of memory";
  const bool ok = decode_c(f, &img, &rows, err);
  std::fclose(f);
  if (!ok) throw std::runtime_error(path + ": " + err);
  return img;
}

}  // namespace hunt::render
