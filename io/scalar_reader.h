// The values of a world file: numbers in YAML 1.2's decimal spellings (a quoted "2.5" is a
// string), whole numbers, seeds, strings, lists of them, poses, and the names of kinematics and
// sensor models; each read at its located node, a bad one an InputError there. Internal to io/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/world_spec.h"
#include "io/located_value.h"

namespace hunt {

enum class NumberParse { Ok, NotANumber, NonFinite, OutOfRange };

// YAML 1.2 core-schema decimal spellings; infinities and NaN are recognised only to be
// refused with a clear message.
NumberParse parse_number(const std::string& s, double& out);
// `text` is a plain number (x set to it).
bool plain_number(const std::string& text, double& x);

double read_number(const Ctx& ctx, const Val& v);
double read_positive(const Ctx& ctx, const Val& v);
// A number in [lo, hi], the range of the engine limit named `limit` (include/hunt/limits.h).
double read_limited(const Ctx& ctx, const Val& v, double lo, double hi, const std::string& limit);
double read_coordinate(const Ctx& ctx, const Val& v);
// A radius, side or half wheel base: > 0, then within [kMinSize, kMaxLength].
double read_size(const Ctx& ctx, const Val& v);
// An angle in degrees, bounded, converted to radians.
double read_angle_deg(const Ctx& ctx, const Val& v);
int read_int(const Ctx& ctx, const Val& v, int lo, int hi);
uint64_t read_seed(const Ctx& ctx, const Val& v);
std::string read_string(const Ctx& ctx, const Val& v);
std::vector<Val> read_list(const Ctx& ctx, const Val& v, const std::string& of);
// A list of at most `most` items (the engine limit `limit`), checked before any is read.
std::vector<Val> read_list_at_most(const Ctx& ctx, const Val& v, const std::string& of, size_t most,
                                   const std::string& limit);
// Exactly n numbers written as a list; `shape` spells them for the message ("[x, y]").
std::vector<double> read_numbers(const Ctx& ctx, const Val& v, size_t n, const std::string& shape);
// A position: both coordinates within kMaxCoordinate.
Vec2 read_vec2(const Ctx& ctx, const Val& v);
Pose read_pose(const Ctx& ctx, const Val& v);
Kinematics read_kinematics(const Ctx& ctx, const Val& v);
SensorModel read_sensor_model(const Ctx& ctx, const Val& v);

}  // namespace hunt
