// Vocabulary geometry on Eigen: angles, poses and polar frames used by every strategy.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace hunt {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

inline double deg2rad(double d) { return d * (kPi / 180.0); }
inline double rad2deg(double r) { return r * (180.0 / kPi); }

// Wraps to [0, 2π).
double wrap_2pi(double a);
// Wraps to [-π, π).
double wrap_pi(double a);
// Unsigned angle between two directions, in [0, π].
double angle_between(const Vec2& a, const Vec2& b);
// Angle of a vector, atan2(y, x), in (-π, π].
inline double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }
inline Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }
// Counter-clockwise rotation of v by a.
Vec2 rotate(const Vec2& v, double a);
// z of the 2D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Pose {
  Vec2 p = Vec2::Zero();
  double heading = 0.0;  // radians, CCW from +x; also the moving direction

  bool operator==(const Pose& o) const { return p == o.p && heading == o.heading; }
};

// A polar frame: pole plus the direction of its polar axis (both in the parent frame).
// Local cartesian coordinates have +x along the axis.
struct PolarFrame {
  Vec2 pole = Vec2::Zero();
  double axis = 0.0;

  static PolarFrame of_pose(const Pose& pose) { return {pose.p, pose.heading}; }

  Vec2 to_local(const Vec2& world) const;  // parent cartesian -> local cartesian
  Vec2 to_world(const Vec2& local) const;  // local cartesian -> parent cartesian
  double dir_to_local(double world_angle) const { return world_angle - axis; }
  double dir_to_world(double local_angle) const { return local_angle + axis; }
  // Polar coordinates (rho, theta) of a parent-frame point; theta in [0, 2π).
  Vec2 polar(const Vec2& world) const;
  // Parent-frame point from local polar coordinates.
  Vec2 from_polar(double rho, double theta) const;
};

}  // namespace hunt
