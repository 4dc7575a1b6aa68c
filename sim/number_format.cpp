#include "sim/number_format.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace hunt {

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_double12(std::string& out, double v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
  std::string_view t(buf, r.ptr - buf);
  if (t == "-0") t = "0";
  out.append(t);
}

std::string fmt_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

std::string fmt_float(double v) {
  float f = static_cast<float>(v);
  if (f == 0.0f) f = 0.0f;
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, r.ptr);
}

}  // namespace hunt
