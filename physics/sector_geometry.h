// Exact sector distances in double, with no Box2D (the papers' range sensor, bcsla §4.6,
// lilcs §II-E): for a sensing agent at the origin and one convex shape, the distance to
// the nearest point of the shape that lies inside a 40° wedge. Box2dWorld feeds it the
// candidates Box2D's broad phase finds; tests compare it with dense ray sampling.
//
// A wedge is the closed convex cone between two unit directions u0 and u1, anticlockwise
// from u0 to u1, narrower than π. For a convex shape K (a disc or a convex polygon) the
// minimum of |x| over K ∩ wedge is either K's nearest point (when it lies in the wedge) or
// on one of the two bounding rays: that is all a reading needs. A body cut by a sector
// border is in both sectors, and a shape that contains the origin reads the distance to
// its boundary (an overlap shows up as a short reading instead of disappearing).
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "hunt/geometry.h"

namespace hunt::physics {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct Wedge {
  Vec2 u0, u1;  // unit; the wedge runs anticlockwise from u0 to u1 (width < π)
  bool contains(const Vec2& x) const { return cross(u0, x) >= 0.0 && cross(x, u1) >= 0.0; }
};

// One static or moving body as the sensor sees it, in double (world frame).
struct SensedShape {
  enum class Kind { Circle, Polygon };
  Kind kind = Kind::Circle;
  Vec2 center = Vec2::Zero();  // Circle
  double radius = 0.0;         // Circle; Polygon: radius of a disc about `center` holding it
  std::vector<Vec2> points;    // Polygon: counter-clockwise, convex

  static SensedShape circle(const Vec2& c, double r);
  static SensedShape polygon(std::vector<Vec2> ccw);  // sets center/radius to a bound
};

// Nearest point of the disc (c, r) inside the wedge, c relative to the apex; kNoHit if none.
double circle_in_wedge(const Vec2& c, double r, const Wedge& w);
// Nearest boundary point of a convex CCW polygon inside the wedge, vertices relative to the
// apex; kNoHit if none.
double polygon_in_wedge(const Vec2* v, int n, const Wedge& w);

// Distance from the apex along the unit ray u to the shape (first boundary point); kNoHit
// when the ray misses. The apex inside the shape reads the exit point.
double ray_to_circle(const Vec2& c, double r, const Vec2& u);
double ray_to_polygon(const Vec2* v, int n, const Vec2& u);

// Distance from p to the shape's boundary, negative inside (signed distance).
double signed_distance(const Vec2& p, const SensedShape& s);

// Whether the closed segment a–b meets the shape (its boundary or interior).
bool segment_meets(const Vec2& a, const Vec2& b, const SensedShape& s);

// The nine sector borders of a scan: border t is the direction heading − π + 40°·t, so
// sector t is the wedge from border t to border t + 1 (mod 9).
using SectorBorders = std::array<Vec2, 9>;
SectorBorders sector_borders(double heading);

// The sector (0..8) holding a direction, by the signs of its cross products with the
// borders (no trigonometry): t with cross(b_t, v) >= 0 > cross(b_t+1, v).
int sector_of(const Vec2& v, const SectorBorders& borders);

// One shape's exact readings within `range` from `apex`: the sectors it reaches and the
// distance in each. Sectors it cannot reach cost nothing beyond the span test.
struct ShapeReadings {
  int count = 0;
  std::array<int, 9> sector;
  std::array<double, 9> d;
  void add(int t, double v) {
    sector[static_cast<size_t>(count)] = t;
    d[static_cast<size_t>(count)] = v;
    ++count;
  }
};
void sector_distances(const Vec2& apex, const SectorBorders& borders, double range,
                      const SensedShape& s, ShapeReadings& out);
// A half-plane {x : n·x >= c} (n unit) seen from an apex outside it: a wall's inner face
// for an agent inside the arena. Cheaper than the wall's box and equal to it there.
void half_plane_distances(const Vec2& apex, const SectorBorders& borders, double range,
                          const Vec2& n, double c, ShapeReadings& out);

}  // namespace hunt::physics
