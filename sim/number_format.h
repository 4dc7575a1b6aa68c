// Deterministic, shortest round-trip number text for output files.
#pragma once

#include <string>

namespace hunt {

// Shortest text that reads back to exactly `v` ("nan"/"inf" never occur in our outputs,
// but are written as such if they do).
std::string fmt_double(double v);
// Positions come from Box2D in single precision: write the float exactly and briefly.
std::string fmt_float(double v);
void append_double(std::string& out, double v);
// Twelve significant digits: derived quantities (angles in degrees, ideal points) whose
// last bits are noise from trigonometry.
void append_double12(std::string& out, double v);

}  // namespace hunt
