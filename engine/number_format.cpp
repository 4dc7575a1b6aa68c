#include "engine/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "hunt/geometry.h"

namespace hunt {

namespace {

// Bit for bit: -0 is not 0 here (a heading of -0 is another episode's in atan2).
bool same(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

double round_significant(double v, int digits) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  double x = v;
  std::from_chars(buf, r.ptr, x);  // nan/inf: to_chars wrote "nan"/"inf", x keeps v
  return x;
}

// The shortest digits that read back to exactly v, laid out as Python's repr: fixed for
// exponents -4 up to below `sci_from` (0.0001, 100000; to_chars' shortest would write 1e-04
// and 1e+05), else scientific (1e-05, 1e+16). Doubles switch at 16 as Python does; floats,
// with their 9 digits, at 9, so that no float takes more than 15 characters (the width
// recording/trace_budget.cpp allows a trace position).
template <class T>
void append_shortest(std::string& out, T v, int sci_from) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (std::isfinite(v)) {
    const char* e = std::find(buf, r.ptr, 'e') + 1;
    int exp = 0;
    std::from_chars(*e == '+' ? e + 1 : e, r.ptr, exp);
    if (exp >= -4 && exp < sci_from)
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  }
  out.append(buf, r.ptr);
}

}  // namespace

std::string fmt_general(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

std::string exact_double(double v) {
  std::string s;
  append_shortest(s, v, 16);
  return s;
}

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  append_shortest(out, v, 16);
}

std::string fmt_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

void append_double12(std::string& out, double v) { append_double(out, round_significant(v, 12)); }

std::string fmt_double12(double v) { return fmt_double(round_significant(v, 12)); }

std::string fmt_significant(double v, int digits) {
  return fmt_double(round_significant(v, digits));
}

std::string fmt_degrees(double rad) { return fmt_double12(rad2deg(rad)); }

std::string exact_degrees(double rad) {
  const double d = rad2deg(rad);
  // What a person wrote (30 for the radians of 30°) whenever it converts back exactly.
  const double rounded = round_significant(d, 12);
  if (same(deg2rad(rounded), rad)) return exact_double(rounded);
  // Else the shortest of the doubles next to d that do (rad2deg alone misses by an ulp for
  // about one angle in twenty); the nearest to d among equally short ones.
  std::string best;
  bool found = false;
  auto consider = [&](double c) {
    if (!same(deg2rad(c), rad)) return;
    std::string t = exact_double(c);
    if (!found || t.size() < best.size()) best = std::move(t), found = true;
  };
  consider(d);
  double up = d, down = d;
  for (int i = 0; i < 8; ++i) {
    up = std::nextafter(up, HUGE_VAL);
    down = std::nextafter(down, -HUGE_VAL);
    consider(up);
    consider(down);
  }
  return found ? best : exact_double(d);
}

std::string fmt_float(double v) {
  float f = static_cast<float>(v);
  if (f == 0.0f) f = 0.0f;
  std::string s;
  append_shortest(s, f, 9);
  return s;
}

ParamForm param_form(double v, const ParamInfo* info) {
  if (info && info->type == ParamInfo::Type::Bool) return ParamForm::Bool;
  // Below 2^63 a whole double is a long long exactly.
  if (info && info->type == ParamInfo::Type::Integer && v == std::floor(v) && std::fabs(v) < 9e18)
    return ParamForm::Integer;
  return ParamForm::Number;
}

std::string param_text(double v, const ParamInfo* info) {
  switch (param_form(v, info)) {
    case ParamForm::Bool:
      return v != 0.0 ? "true" : "false";
    case ParamForm::Integer:
      return std::to_string(static_cast<long long>(v));
    case ParamForm::Number:
      break;
  }
  return exact_double(v);
}

}  // namespace hunt
