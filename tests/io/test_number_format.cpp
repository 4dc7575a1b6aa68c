// The number text of every output (engine/number_format.h) and of world.yaml (io/world_writer.h):
// the shortest digits that read back exactly, without the 17-digit noise (0.20000000000000001)
// or the radian→degree noise (29.999999999999996), and a world written and read back is the
// same world bit for bit.
#include "engine/number_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/world_writer.h"
#include "hunt/registry.h"
#include "hunt/world_loader.h"

namespace hunt {
namespace {

double parse(const std::string& s) {
  double x = std::nan("");
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  EXPECT_EQ(r.ec, std::errc()) << s;
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return x;
}

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The awkward doubles: a sum that is not 0.3, the tiny, the smallest subnormal, negative zero,
// and 2^53 + 1 (which rounds to 2^53 as a double).
const double kAwkward[] = {0.1 + 0.2, 1e-300, 5e-324, -0.0, 9007199254740993.0};

TEST(NumberFormat, ShortestTextThatReadsBack) {
  EXPECT_EQ(fmt_double(0.2), "0.2");
  EXPECT_EQ(fmt_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(fmt_double(1e-300), "1e-300");
  EXPECT_EQ(fmt_double(5e-324), "5e-324");
  EXPECT_EQ(fmt_double(9007199254740993.0), "9007199254740992");
  EXPECT_EQ(fmt_double(2.0), "2");
  EXPECT_EQ(fmt_double(-1.5), "-1.5");
  // Laid out as Python's repr: fixed from 1e-4 to below 1e16, else scientific.
  EXPECT_EQ(fmt_double(0.0001), "0.0001");
  EXPECT_EQ(fmt_double(0.00001), "1e-05");
  EXPECT_EQ(fmt_double(100000.0), "100000");
  EXPECT_EQ(fmt_double(1e15), "1000000000000000");
  EXPECT_EQ(fmt_double(1e16), "1e+16");
  EXPECT_EQ(fmt_double(1.25e-7), "1.25e-07");
  // Negative zero reads "0" in tables and summaries; exact_double keeps its sign.
  EXPECT_EQ(fmt_double(-0.0), "0");
  EXPECT_EQ(exact_double(-0.0), "-0");
  EXPECT_EQ(exact_double(0.0), "0");
  EXPECT_EQ(fmt_float(0.1f), "0.1");
  EXPECT_EQ(fmt_float(-0.0), "0");
  EXPECT_EQ(fmt_float(100000.0), "100000");
  EXPECT_EQ(fmt_float(1e9), "1e+09");
  EXPECT_EQ(fmt_float(0.0001), "0.0001");
}

// The text as it was first defined: to_chars' shortest scientific form, then to_chars again in
// fixed form for exponents -4 .. below `sci_from`; twelve digits by a round trip through
// from_chars. The writers lay the fixed form out themselves, take twelve digits from one scaled
// product and write whole numbers as integers (trace.csv
// writes four of these numbers per row): the bytes must not change.
template <class T>
std::string reference_shortest(T v, int sci_from) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (std::isfinite(v)) {
    const char* e = std::find(buf, r.ptr, 'e') + 1;
    int exp = 0;
    std::from_chars(*e == '+' ? e + 1 : e, r.ptr, exp);
    if (exp >= -4 && exp < sci_from)
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  }
  return std::string(buf, r.ptr);
}

std::string reference_double(double v) { return reference_shortest(v == 0.0 ? 0.0 : v, 16); }

std::string reference_double12(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
  double x = v;
  std::from_chars(buf, r.ptr, x);
  return reference_double(x);
}

std::string reference_float(double v) {
  float f = static_cast<float>(v);
  if (f == 0.0f) f = 0.0f;
  return reference_shortest(f, 9);
}

TEST(NumberFormat, FastPathsWriteTheBytesOfTheTwoPassDefinition) {
  std::mt19937_64 g(28);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exp10(-30, 30);
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                0.3,
                                1e-4,
                                9.99995e-5,
                                1e-5,
                                99999.99999999,
                                1e15,
                                9.99999999999e14,
                                1e16,
                                123456789.0,
                                16777216.0,
                                16777217.0,
                                1e7,
                                9999999.5,
                                2.5e-310,
                                1e308,
                                -1.7976931348623157e308,
                                4.9e-324,
                                std::nan(""),
                                HUGE_VAL,
                                -HUGE_VAL};
  for (int k = 0; k < 1'500'000; ++k) {
    const double m = unit(g);
    switch (k % 7) {
      case 4:  // whole numbers (append_double writes them as integers)
        values.push_back(std::round(m * std::pow(10.0, exp10(g) % 16)));
        continue;
      case 5: {  // exact halves at the 13th significant digit, and their neighbours: the ties
        // and near-ties that append_double12 leaves to to_chars
        const double t = (std::round(std::fabs(m) * 1e12) + 0.5) * std::ldexp(1.0, -(k % 12));
        values.push_back(k % 3 == 0 ? t : std::nextafter(t, k % 3 == 1 ? 1e300 : -1e300));
        continue;
      }
      case 6: {  // a few ulps about powers of ten, where the twelve digits carry into a thirteenth
        const double p = std::pow(10.0, exp10(g) % 16) * (1.0 + (k % 11 - 5) * 1e-13);
        values.push_back(m < 0.0 ? -p : p);
        continue;
      }
      default:
        break;
    }
    switch (k % 4) {
      case 0:  // positions and angles as a run writes them
        values.push_back(m * 400.0);
        break;
      case 1:
        values.push_back(m * std::pow(10.0, exp10(g)));
        break;
      case 2:  // random bits: every exponent and mantissa
        values.push_back(std::bit_cast<double>(g()));
        break;
      default:  // short decimals and their neighbours
        values.push_back(std::nextafter(std::round(m * 1e6) / 1e3, k % 8 < 4 ? 1e300 : -1e300));
    }
  }
  size_t checked = 0;
  for (const double v : values) {
    std::string got;
    append_double(got, v);
    ASSERT_EQ(got, reference_double(v)) << "append_double " << std::hexfloat << v;
    got.clear();
    append_double12(got, v);
    ASSERT_EQ(got, reference_double12(v)) << "append_double12 " << std::hexfloat << v;
    ASSERT_EQ(fmt_double12(v), got);
    got.clear();
    append_float(got, v);
    ASSERT_EQ(got, reference_float(v)) << "append_float " << std::hexfloat << v;
    ASSERT_EQ(fmt_float(v), got);
    ++checked;
  }
  EXPECT_EQ(checked, values.size());
}

TEST(NumberFormat, ExactDoubleRoundTripsBitForBit) {
  for (const double v : kAwkward)
    EXPECT_EQ(bits(parse(exact_double(v))), bits(v)) << exact_double(v);
  std::mt19937_64 rng(16);
  for (int i = 0; i < 200000; ++i) {
    uint64_t b = rng();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string t = exact_double(v);
    ASSERT_EQ(bits(parse(t)), b) << t;
    ASSERT_LE(t.size(), 24u)
        << t;  // the widest the trace budget allows (recording/trace_budget.cpp)
    if (v != 0.0) {
      ASSERT_EQ(parse(fmt_double(v)), v) << t;
    }
    // A float's text reads back to the float, in at most 15 characters (the trace budget's).
    float f;
    const uint32_t fb = static_cast<uint32_t>(b);
    std::memcpy(&f, &fb, sizeof f);
    if (!std::isfinite(f) || f == 0.0f) continue;
    const std::string ft = fmt_float(f);
    float back = 0;
    std::from_chars(ft.data(), ft.data() + ft.size(), back);
    ASSERT_EQ(back, f) << ft;
    ASSERT_LE(ft.size(), 15u) << ft;
  }
}

TEST(NumberFormat, TwelveDigitsHideTheConversionNoise) {
  const double thirty = deg2rad(30);
  ASSERT_NE(rad2deg(thirty), 30.0);  // 29.999999999999996: the case to hide
  EXPECT_EQ(fmt_degrees(thirty), "30");
  EXPECT_EQ(fmt_degrees(deg2rad(-90)), "-90");
  EXPECT_EQ(fmt_degrees(deg2rad(12.5)), "12.5");
  EXPECT_EQ(fmt_degrees(0.1), "5.72957795131");
  EXPECT_EQ(fmt_degrees(-0.0), "0");
  EXPECT_EQ(fmt_double12(45.000000000000007), "45");
  EXPECT_EQ(fmt_double12(1.0 / 3.0), "0.333333333333");
  EXPECT_EQ(fmt_significant(0.123456, 3), "0.123");
  EXPECT_EQ(fmt_significant(6.318234e-05, 4), "6.318e-05");
  EXPECT_EQ(fmt_significant(123456.0, 3), "123000");
  EXPECT_EQ(fmt_significant(0.9999999999999999, 3), "1");
  std::string s = "x=";
  append_double12(s, 2.0 / 3.0);
  EXPECT_EQ(s, "x=0.666666666667");
}

TEST(NumberFormat, ExactDegreesAreShortAndConvertBack) {
  // Every angle a person writes in whole or tenth degrees reads as written...
  for (int tenth = -7200; tenth <= 7200; ++tenth) {
    const double deg = tenth / 10.0;
    const std::string t = exact_degrees(deg2rad(deg));
    ASSERT_EQ(t, fmt_double(deg)) << deg;
    ASSERT_EQ(bits(deg2rad(parse(t))), bits(deg2rad(deg))) << t;
  }
  // ...and any degrees (a drawn heading) come back as radians exactly, in no more digits than
  // the degrees had. (Not every double of radians is some double of degrees times pi/180: from
  // 256° up the degrees are coarser than the radians, so only angles that came in degrees can be
  // written exactly in degrees; every angle of a world file does.)
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  for (int i = 0; i < 100000; ++i) {
    const double deg = angle(rng), rad = deg2rad(deg);
    const std::string t = exact_degrees(rad);
    ASSERT_EQ(bits(deg2rad(parse(t))), bits(rad)) << t;
    ASSERT_LE(t.size(), fmt_double(deg).size()) << t << " for " << fmt_double(deg);
  }
  EXPECT_EQ(exact_degrees(-0.0), "-0");
}

TEST(NumberFormat, ParametersInTheirDeclaredKind) {
  ParamInfo flag, count, gain;
  flag.type = ParamInfo::Type::Bool;
  count.type = ParamInfo::Type::Integer;
  EXPECT_EQ(param_text(0.0, &flag), "false");
  EXPECT_EQ(param_text(1.0, &flag), "true");
  EXPECT_EQ(param_text(24.0, &count), "24");
  EXPECT_EQ(param_text(100000.0, &count), "100000");
  EXPECT_EQ(param_text(-1.0, &count), "-1");
  EXPECT_EQ(param_text(0.2, &gain), "0.2");
  EXPECT_EQ(param_text(1.0, nullptr), "1");
  EXPECT_EQ(param_form(1.0, &flag), ParamForm::Bool);
  EXPECT_EQ(param_form(3.0, &count), ParamForm::Integer);
  EXPECT_EQ(param_form(3.0, &gain), ParamForm::Number);
}

const char* kWorld = R"(name: numbers
seed: 9007199254740993
dt: 0.2
bounds: [-8, -8, 8, 8]
obstacles:
  - box: {center: [0.2, -5.2], size: [0.6, 0.7], angle_deg: 30}
  - circle: {center: [-3, 3], radius: 0.3}
robots:
  - {id: 1, pose: [-2.1, 2.2, 29.9], radius: 0.2, max_step: 0.1, sensing_range: 2.2}
  - {id: 2, pose: [0.30000000000000004, 1e-300, 45]}
  - {id: 3, pose: [-3, 5e-324, -0.0]}
evader:
  pose: [-0.0, 4.4, 180]
  strategy: safety-motion
  params: {Q: 24, L_safe: 0.39}
team:
  strategy: bcsla
  params: {catch_exit: true, r_s: 2.2, n_prediction: 20}
)";

WorldSpec load(const std::string& text) {
  return load_world_text(text, "numbers.yaml", {}, strategy_catalog());
}

TEST(WorldWriter, WritesTheShortestNumbersAndDeclaredKinds) {
  const std::string text = world_to_yaml(load(kWorld), &strategy_catalog());
  EXPECT_NE(text.find("dt: 0.2\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("{id: 1, pose: [-2.1, 2.2, 29.9], radius: 0.2, max_step: 0.1, sensing_range: 2.2"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("{box: {center: [0.2, -5.2], size: [0.6, 0.7], angle_deg: 30}}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("pose: [0.30000000000000004, 1e-300, 45]"), std::string::npos) << text;
  EXPECT_NE(text.find("pose: [-3, 5e-324, -0]"), std::string::npos) << text;  // the sign kept
  EXPECT_NE(text.find("seed: 9007199254740993\n"), std::string::npos) << text;
  EXPECT_NE(text.find("catch_exit: true"), std::string::npos) << text;
  EXPECT_NE(text.find("n_prediction: 20,"), std::string::npos) << text;
  EXPECT_NE(text.find("Q: 24,"), std::string::npos) << text;
  for (const char* noise :
       {"0.20000000000000001", "0.10000000000000001", "2.2000000000000002", "29.899999"})
    EXPECT_EQ(text.find(noise), std::string::npos) << noise << " in\n" << text;
  // The default catch_exit (false) is written as a boolean too.
  const std::string plain = world_to_yaml(
      load_world_text(kWorld, "numbers.yaml", {"team.params.catch_exit=false"}, strategy_catalog()),
      &strategy_catalog());
  EXPECT_NE(plain.find("catch_exit: false"), std::string::npos) << plain;
}

TEST(WorldWriter, RoundTripIsExact) {
  const WorldSpec a = load(kWorld);
  const std::string text = world_to_yaml(a, &strategy_catalog());
  const WorldSpec b = load_world_text(text, "world.yaml", {}, strategy_catalog());
  EXPECT_EQ(b.seed, 9007199254740993u);
  EXPECT_EQ(bits(b.dt), bits(a.dt));
  ASSERT_EQ(b.robots.size(), a.robots.size());
  for (size_t i = 0; i < a.robots.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(bits(b.robots[i].pose.p.x()), bits(a.robots[i].pose.p.x()));
    EXPECT_EQ(bits(b.robots[i].pose.p.y()), bits(a.robots[i].pose.p.y()));
    EXPECT_EQ(bits(b.robots[i].pose.heading), bits(a.robots[i].pose.heading));
    EXPECT_EQ(bits(b.robots[i].sensing_range), bits(a.robots[i].sensing_range));
  }
  // The awkward doubles survived: 0.1 + 0.2, 1e-300, 5e-324 and the negative zeros.
  EXPECT_EQ(bits(b.robots[1].pose.p.x()), bits(0.1 + 0.2));
  EXPECT_EQ(bits(b.robots[1].pose.p.y()), bits(1e-300));
  EXPECT_EQ(bits(b.robots[2].pose.p.y()), bits(5e-324));
  EXPECT_EQ(bits(b.robots[2].pose.heading), bits(-0.0));
  EXPECT_EQ(bits(b.evader.pose.p.x()), bits(-0.0));
  ASSERT_EQ(b.obstacles.size(), a.obstacles.size());
  EXPECT_EQ(bits(b.obstacles[0].angle), bits(a.obstacles[0].angle));
  EXPECT_EQ(bits(b.obstacles[0].center.x()), bits(0.2));
  EXPECT_EQ(bits(b.obstacles[0].size.y()), bits(0.7));
  EXPECT_EQ(b.team.params, a.team.params);
  EXPECT_EQ(b.evader_strategy.params, a.evader_strategy.params);
  EXPECT_EQ(world_to_yaml(b, &strategy_catalog()), text);  // the writer is a fixed point
}

}  // namespace
}  // namespace hunt
