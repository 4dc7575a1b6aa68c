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

// The values are converted only: their ranges are check_world's (the loader reports its problems
// at the same nodes, in the order it reads them).
double read_number(const Ctx& ctx, const Val& v);
// A number > 0: for a body's v_max and b, where 0 stands for "none given".
double read_positive(const Ctx& ctx, const Val& v);
// A whole number in [lo, hi] (the robot id of a `fail` event: any int).
int read_int(const Ctx& ctx, const Val& v, int lo, int hi);
// A whole number for a field check_world bounds: one beyond int is held as INT_MIN below (the
// check names the bound, quoting the file), and above as INT_MAX with clamp_high, else refused as
// too large.
int read_whole(const Ctx& ctx, const Val& v, bool clamp_high = false);
uint64_t read_seed(const Ctx& ctx, const Val& v);
std::string read_string(const Ctx& ctx, const Val& v);
std::vector<Val> read_list(const Ctx& ctx, const Val& v, const std::string& of);
// A list of at most `most` items (the engine limit `limit`), checked before any is read: the
// reading stays bounded (check_world counts a spec made otherwise).
std::vector<Val> read_list_at_most(const Ctx& ctx, const Val& v, const std::string& of, size_t most,
                                   const std::string& limit);
// Exactly n numbers written as a list; `shape` spells them for the message ("[x, y]").
std::vector<double> read_numbers(const Ctx& ctx, const Val& v, size_t n, const std::string& shape);
// [x, y]; [x, y, heading_deg], the heading converted to radians.
Vec2 read_vec2(const Ctx& ctx, const Val& v);
Pose read_pose(const Ctx& ctx, const Val& v);
Kinematics read_kinematics(const Ctx& ctx, const Val& v);
SensorModel read_sensor_model(const Ctx& ctx, const Val& v);

}  // namespace hunt
