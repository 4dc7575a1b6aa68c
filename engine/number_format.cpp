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

// A number to_chars wrote in scientific form ([-]d[.ddd]e±XX), laid out fixed: the digits
// are the same, only the point moves (0.0015, 123450). Done here rather than by a second
// to_chars in fixed form, which gives these very characters (tests/engine/test_number_format
// checks it on millions of values) at twice the cost; only where the integer part has room
// for all digits (exponent below `fixed_exact`), since above that to_chars' fixed form may
// write the value's exact integer instead.
bool relayout_fixed(std::string& out, const char* b, const char* e, int fixed_exact) {
  const bool neg = *b == '-';
  const char* p = neg ? b + 1 : b;
  char digits[40];
  int n = 0;
  for (; p < e && *p != 'e'; ++p)
    if (*p != '.') digits[n++] = *p;
  if (p == e) return false;
  ++p;
  const bool eneg = *p == '-';
  int exp = 0;
  for (++p; p < e; ++p) exp = exp * 10 + (*p - '0');
  if (eneg) exp = -exp;
  if (exp >= fixed_exact) return false;
  if (neg) out += '-';
  if (exp < 0) {
    out += "0.";
    out.append(static_cast<size_t>(-exp - 1), '0');
    out.append(digits, static_cast<size_t>(n));
  } else if (n > exp + 1) {
    out.append(digits, static_cast<size_t>(exp + 1));
    out += '.';
    out.append(digits + exp + 1, static_cast<size_t>(n - exp - 1));
  } else {
    out.append(digits, static_cast<size_t>(n));
    out.append(static_cast<size_t>(exp + 1 - n), '0');
  }
  return true;
}

// The exponent of a scientific to_chars text.
int exponent_of(const char* b, const char* e) {
  const char* x = std::find(b, e, 'e') + 1;
  int exp = 0;
  std::from_chars(*x == '+' ? x + 1 : x, e, exp);
  return exp;
}

// The shortest digits that read back to exactly v, laid out as Python's repr: fixed for
// exponents -4 up to below `sci_from` (0.0001, 100000; to_chars' shortest would write 1e-04
// and 1e+05), else scientific (1e-05, 1e+16). Doubles switch at 16 as Python does; floats,
// with their 9 digits, at 9, so that no float takes more than 15 characters (the width
// recording/trace_budget.cpp allows a trace position). `fixed_exact`: see relayout_fixed.
template <class T>
void append_shortest(std::string& out, T v, int sci_from, int fixed_exact) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (std::isfinite(v)) {
    const int exp = exponent_of(buf, r.ptr);
    if (exp >= -4 && exp < sci_from) {
      if (relayout_fixed(out, buf, r.ptr, fixed_exact)) return;
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    }
  }
  out.append(buf, r.ptr);
}

// Doubles below 10^15 (< 2^53) and floats below 10^7 (< 2^24) hold no integer that to_chars
// could write exactly with other digits than the shortest.
constexpr int kDoubleFixedExact = 15;
constexpr int kFloatFixedExact = 7;

}  // namespace

std::string fmt_general(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

std::string exact_double(double v) {
  std::string s;
  append_shortest(s, v, 16, kDoubleFixedExact);
  return s;
}

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  append_shortest(out, v, 16, kDoubleFixedExact);
}

std::string fmt_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

void append_double12(std::string& out, double v) {
  // The shortest text of the double nearest a decimal of at most 12 significant digits is
  // that decimal (doubles tell every decimal of up to 15 digits apart), so its digits are
  // to_chars' 12 without their trailing zeros: no round trip through from_chars needed.
  // Where that does not hold (zero, tiny or huge values, nan, inf): the long way.
  const double m = std::fabs(v);
  if (!(m >= 1e-290 && m <= 1e290)) {
    append_double(out, round_significant(v, 12));
    return;
  }
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 11);
  char* e = std::find(buf, r.ptr, 'e');
  char* last = e;
  while (last[-1] == '0') --last;
  if (last[-1] == '.') --last;
  // buf..last: the digits; e..r.ptr: the exponent.
  char text[48];
  char* t = std::copy(buf, last, text);
  t = std::copy(static_cast<const char*>(e), static_cast<const char*>(r.ptr), t);
  const int exp = exponent_of(text, t);
  if (exp >= -4 && exp < 16 && relayout_fixed(out, text, t, kDoubleFixedExact)) return;
  if (exp >= -4 && exp < 16) {
    append_double(out, round_significant(v, 12));
    return;
  }
  out.append(text, t);
}

std::string fmt_double12(double v) {
  std::string s;
  append_double12(s, v);
  return s;
}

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

void append_float(std::string& out, double v) {
  float f = static_cast<float>(v);
  if (f == 0.0f) f = 0.0f;
  append_shortest(out, f, 9, kFloatFixedExact);
}

std::string fmt_float(double v) {
  std::string s;
  append_float(s, v);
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
