#include "io/scalar_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>

#include "io/map_reader.h"

namespace hunt {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

// YAML 1.2 core-schema decimal spellings; infinities and NaN are recognised only to be
// refused with a clear message.
NumberParse parse_number(const std::string& s, double& out) {
  std::string t = s;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t = t.substr(1);
  const std::string lt = lower(t);
  if (lt == ".inf" || lt == ".nan" || lt == "inf" || lt == "nan" || lt == "infinity")
    return NumberParse::NonFinite;
  // digits [. digits] [e [sign] digits], with at least one mantissa digit
  size_t i = 0, mantissa = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa;
  }
  if (mantissa == 0) return NumberParse::NotANumber;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const size_t exp_start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    if (i == exp_start) return NumberParse::NotANumber;
  }
  if (i != t.size()) return NumberParse::NotANumber;
  const std::string digits = s[0] == '+' ? s.substr(1) : s;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(out))
    return NumberParse::OutOfRange;
  return res.ec == std::errc() ? NumberParse::Ok : NumberParse::NotANumber;
}

double read_number(const Ctx& ctx, const Val& v) {
  // A quoted "2.5" is a string in YAML, and a tag says what the writer meant a value to be:
  // accepting either would hide a type error.
  if (!plain_untagged(v.node)) ctx.fail(v, "expected a number, got " + describe(v.node));
  double x = 0.0;
  switch (parse_number(v.node.Scalar(), x)) {
    case NumberParse::Ok:
      return x;
    case NumberParse::NonFinite:
      ctx.fail(v, "non-finite number '" + v.node.Scalar() + "' is not allowed");
    case NumberParse::OutOfRange:
      ctx.fail(v, "number '" + clip(v.node.Scalar()) + "' is out of range");
    case NumberParse::NotANumber:
      break;
  }
  ctx.fail(v, "expected a number, got " + describe(v.node));
}

double read_positive(const Ctx& ctx, const Val& v) {
  const double x = read_number(ctx, v);
  if (!(x > 0.0)) ctx.fail(v, "must be > 0, got " + v.node.Scalar());
  return x;
}

int read_int(const Ctx& ctx, const Val& v, int lo, int hi) {
  const double x = read_number(ctx, v);
  if (x != std::floor(x)) ctx.fail(v, "expected a whole number, got " + v.node.Scalar());
  if (hi == INT_MAX && x > hi)
    ctx.fail(v, "is too large (at most " + std::to_string(INT_MAX) + "), got " + v.node.Scalar());
  if (x < lo || x > hi) {
    const std::string range = hi == INT_MAX
                                  ? ">= " + std::to_string(lo)
                                  : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    ctx.fail(v, "must be " + range + ", got " + v.node.Scalar());
  }
  return static_cast<int>(x);
}

int read_whole(const Ctx& ctx, const Val& v, bool clamp_high) {
  const double x = read_number(ctx, v);
  if (x != std::floor(x)) ctx.fail(v, "expected a whole number, got " + v.node.Scalar());
  if (!clamp_high && x > INT_MAX)
    ctx.fail(v, "is too large (at most " + std::to_string(INT_MAX) + "), got " + v.node.Scalar());
  return static_cast<int>(
      std::clamp(x, static_cast<double>(INT_MIN), static_cast<double>(INT_MAX)));
}

uint64_t read_seed(const Ctx& ctx, const Val& v) {
  const double x = read_number(ctx, v);
  const std::string& s = v.node.Scalar();
  if (x != std::floor(x) || x < 0) ctx.fail(v, "expected a non-negative integer, got " + s);
  // Exact for plain digits up to 2^64-1; other spellings (1e3) go through double.
  uint64_t seed = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), seed);
  if (res.ec == std::errc() && res.ptr == s.data() + s.size()) return seed;
  if (x >= 18446744073709551616.0) ctx.fail(v, "seed is too large (max 2^64 - 1), got " + s);
  return static_cast<uint64_t>(x);
}

std::string read_string(const Ctx& ctx, const Val& v) {
  if (!v.node.IsScalar()) ctx.fail(v, "expected a string, got " + describe(v.node));
  return v.node.Scalar();
}

std::vector<Val> read_list(const Ctx& ctx, const Val& v, const std::string& of) {
  if (!v.node.IsSequence()) ctx.fail(v, "expected a list of " + of + ", got " + describe(v.node));
  std::vector<Val> out;
  for (size_t i = 0; i < v.node.size(); ++i) out.push_back(ctx.element(v, i, v.node[i]));
  return out;
}

std::vector<Val> read_list_at_most(const Ctx& ctx, const Val& v, const std::string& of, size_t most,
                                   const std::string& limit) {
  if (v.node.IsSequence() && v.node.size() > most)
    ctx.fail(v, std::to_string(v.node.size()) + " " + of + ", more than " + std::to_string(most) +
                    " (engine limit " + limit + ")");
  return read_list(ctx, v, of);
}

std::vector<double> read_numbers(const Ctx& ctx, const Val& v, size_t n, const std::string& shape) {
  const std::string want = "expected " + std::to_string(n) + " numbers " + shape + ", got ";
  if (!v.node.IsSequence()) ctx.fail(v, want + describe(v.node));
  if (v.node.size() != n) ctx.fail(v, want + std::to_string(v.node.size()));
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) out.push_back(read_number(ctx, ctx.element(v, i, v.node[i])));
  return out;
}

Vec2 read_vec2(const Ctx& ctx, const Val& v) {
  const std::vector<double> x = read_numbers(ctx, v, 2, "[x, y]");
  return {x[0], x[1]};
}

Pose read_pose(const Ctx& ctx, const Val& v) {
  const std::vector<double> x = read_numbers(ctx, v, 3, "[x, y, heading_deg]");
  return {Vec2(x[0], x[1]), deg2rad(x[2])};
}

Kinematics read_kinematics(const Ctx& ctx, const Val& v) {
  const std::string s = read_string(ctx, v);
  const std::vector<std::string> names{"step", "omni", "differential"};
  if (s == "step") return Kinematics::Step;
  if (s == "omni") return Kinematics::Omni;
  if (s == "differential") return Kinematics::Differential;
  ctx.fail(v, unknown_problem(s, names, "kinematics", ""));
}

SensorModel read_sensor_model(const Ctx& ctx, const Val& v) {
  const std::string s = read_string(ctx, v);
  if (s == "exact") return SensorModel::Exact;
  if (s == "rays") return SensorModel::Rays;
  ctx.fail(v, unknown_problem(s, {"exact", "rays"}, "sensor model", ""));
}

bool plain_number(const std::string& text, double& x) {
  return parse_number(text, x) == NumberParse::Ok;
}

}  // namespace hunt
