// Deterministic, shortest round-trip number text for everything a person reads: world.yaml,
// summary.json, the CSV files, `hunt check` and `hunt probe`. In core because the world writer
// is here; every layer above uses the same functions.
#pragma once

#include <string>

#include "hunt/strategy_catalog.h"

namespace hunt {

// Shortest text that reads back to exactly `v`: the fewest digits, written fixed from 0.0001 to
// below 1e16 and scientific beyond (1e-05, 1e+16), as Python's repr; -0 as "0" ("nan"/"inf"
// never occur in our outputs, but are written as such if they do).
std::string fmt_double(double v);
void append_double(std::string& out, double v);
// The same with the sign of zero kept ("-0"): for files the loader reads back bit for bit.
std::string exact_double(double v);
// Positions come from Box2D in single precision: write the float exactly and briefly.
std::string fmt_float(double v);
void append_float(std::string& out, double v);
// Rounded to twelve significant digits, then the shortest text of that: derived quantities
// (angles in degrees, ideal points) whose last bits are noise from trigonometry.
std::string fmt_double12(double v);
void append_double12(std::string& out, double v);
// printf's %g: six significant digits, in exponent form beyond (1e+09, 1e-06): the limits and
// derived numbers in the texts of a world's problems, as world files' errors have always shown
// them.
std::string fmt_general(double v);
// Rounded to `digits` (1 to 17) significant digits for display, then the shortest text of that.
std::string fmt_significant(double v, int digits);
// An angle held in radians, in degrees without the conversion noise (30, not 29.999999999999996).
std::string fmt_degrees(double rad);
// An angle held in radians, in the shortest degrees that convert back to exactly `rad`
// (deg2rad of the text's value == rad); the noise-free degrees when they do.
std::string exact_degrees(double rad);
// How a strategy parameter (a double in Params) is written, as its catalog entry declares it:
// a boolean, a whole number for an integer that holds one, else a number. Without an entry
// (nullptr), a number.
enum class ParamForm { Bool, Integer, Number };
ParamForm param_form(double v, const ParamInfo* info);
// Its text: true/false, the whole number in full ("100000", not "1e+05"), else exact_double.
std::string param_text(double v, const ParamInfo* info);

}  // namespace hunt
