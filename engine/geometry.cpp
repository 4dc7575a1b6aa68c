#include "hunt/geometry.h"

namespace hunt {

double wrap_2pi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r -= kTwoPi;  // fmod of a tiny negative can round up to 2π
  return r;
}

double wrap_pi(double a) {
  double r = wrap_2pi(a + kPi) - kPi;
  if (r >= kPi) r -= kTwoPi;
  return r;
}

double angle_between(const Vec2& a, const Vec2& b) {
  // atan2 of cross and dot is accurate near 0 and π, unlike acos of the normalised dot.
  return std::abs(std::atan2(cross(a, b), a.dot(b)));
}

Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Vec2 PolarFrame::to_local(const Vec2& world) const { return rotate(world - pole, -axis); }

Vec2 PolarFrame::to_world(const Vec2& local) const { return pole + rotate(local, axis); }

Vec2 PolarFrame::polar(const Vec2& world) const {
  const Vec2 l = to_local(world);
  return Vec2(l.norm(), wrap_2pi(angle_of(l)));
}

Vec2 PolarFrame::from_polar(double rho, double theta) const {
  return pole + rho * unit(axis + theta);
}

}  // namespace hunt
