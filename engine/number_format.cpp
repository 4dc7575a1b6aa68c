#include "engine/number_format.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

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

namespace {

// `digits` digit characters d laid out as relayout_fixed does for a number whose first digit
// has decimal exponent `exp` (-4 <= exp < kDoubleFixedExact).
void append_fixed(std::string& out, bool neg, const char* d, int digits, int exp) {
  char text[48];
  char* t = text;
  if (neg) *t++ = '-';
  if (exp < 0) {
    *t++ = '0';
    *t++ = '.';
    for (int i = 0; i < -exp - 1; ++i) *t++ = '0';
    t = std::copy(d, d + digits, t);
  } else if (digits > exp + 1) {
    t = std::copy(d, d + exp + 1, t);
    *t++ = '.';
    t = std::copy(d + exp + 1, d + digits, t);
  } else {
    t = std::copy(d, d + digits, t);
    for (int i = 0; i < exp + 1 - digits; ++i) *t++ = '0';
  }
  out.append(text, t);
}

// Whole numbers below 10^15 are their own shortest text: every integer there is a double, so
// no fewer digits name this one (a shorter decimal is another integer).
bool append_whole(std::string& out, double v) {
  if (!(std::fabs(v) < 1e15) || v != std::trunc(v)) return false;
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
  out.append(buf, r.ptr);
  return true;
}

}  // namespace

void append_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  if (append_whole(out, v)) return;
  append_shortest(out, v, 16, kDoubleFixedExact);
}

namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// The twelve decimal digits of n < 10^12, two at a time from a table and the two halves
// independently (a chain of twelve divisions by 10 would cost more than all the rest).
void write12(char* d, uint64_t n) {
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  uint32_t hi = static_cast<uint32_t>(n / 1'000'000), lo = static_cast<uint32_t>(n % 1'000'000);
  for (int i = 4; i >= 0; i -= 2) {
    const uint32_t a = hi % 100, b = lo % 100;
    hi /= 100;
    lo /= 100;
    d[i] = kPairs[2 * a];
    d[i + 1] = kPairs[2 * a + 1];
    d[i + 6] = kPairs[2 * b];
    d[i + 7] = kPairs[2 * b + 1];
  }
}

// floor(log10 m) or one less, for a positive finite m: 1233/4096 is log10(2) to 1e-5, good
// for binary exponents up to 1e4.
int decimal_exponent_estimate(double m) {
  const int b = static_cast<int>((std::bit_cast<uint64_t>(m) >> 52) & 0x7ff) - 1023;
  return (b * 1233) >> 12;  // an arithmetic shift: floor for negative b too
}

// The twelve significant digits to_chars(v, scientific, 11) rounds |v| to, as an integer
// 10^11 <= n < 10^12 and the decimal exponent of its first digit, computed in double: the
// scaled value m·10^(11−exp) is one correctly rounded product or quotient of exact powers of
// ten, off by less than 2^-53·10^12 ≈ 1.2e-4, so its nearest integer is to_chars' rounding of
// the exact value wherever that lies farther than 10^-3 from a half (or from the bounds that fix
// exp). False there (about one value in 500), and outside 10^-4 <= |v| < 10^14.
bool twelve_digits(double m, uint64_t& n, int& exp) {
  if (!(m >= 1e-4 && m < 1e14)) return false;
  // From the binary exponent: log10(2^b) rounded down is at most one below the decimal one.
  exp = decimal_exponent_estimate(m);
  double s = 0.0;
  for (int tries = 0; tries < 3; ++tries) {
    const int k = 11 - exp;
    if (k < -15 || k > 15) return false;
    s = k >= 0 ? m * kPow10[k] : m / kPow10[-k];
    if (s < 1e11)
      --exp;
    else if (s >= 1e12)
      ++exp;
    else
      break;
  }
  if (!(s >= 1e11 + 1e-3 && s < 1e12 - 1e-2)) return false;
  const double whole = static_cast<double>(static_cast<int64_t>(s));  // floor: s > 0
  const double frac = s - whole;                                      // exact: s < 2^53
  if (std::fabs(frac - 0.5) < 1e-3) return false;
  n = static_cast<uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
  if (n == 1'000'000'000'000ULL) {  // 9.999999999996 → 10.0000000000
    n = 100'000'000'000ULL;
    ++exp;
  }
  return true;
}

}  // namespace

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
  uint64_t n = 0;
  int e10 = 0;
  if (twelve_digits(m, n, e10)) {  // most numbers: the digits without to_chars
    char d[12];
    write12(d, n);
    int digits = 12;
    while (d[digits - 1] == '0') --digits;
    append_fixed(out, v < 0.0, d, digits, e10);
    return;
  }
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
