// Small convex-polygon and disc tests used to validate worlds before Box2D sees them:
// strict convexity (Box2D's b2PolygonShape silently welds or drops bad input), box
// corners, and whether an agent's disc overlaps an obstacle.
#pragma once

#include <vector>

#include "hunt/geometry.h"

namespace hunt {

// Box2D welds polygon vertices closer than half its linear slop (0.005); we reject
// points closer than the whole slop so no weld can ever make a polygon degenerate.
constexpr double kPolygonWeldDistance = 0.005;

struct PolygonDefect {
  enum class Kind { None, Duplicate, Collinear, NotConvex };
  Kind kind = Kind::None;
  int vertex = -1;  // the offending vertex (Duplicate: the later of the two)
  int other = -1;   // Duplicate: the earlier equal vertex; Collinear/NotConvex: edge start
};

// The first defect that keeps `pts` from being a strictly convex polygon in either
// winding: duplicate points (closer than weld_distance), a vertex on the line of an
// edge, or a vertex on the wrong side of an edge (non-convex or self-intersecting).
// Needs at least 3 points.
// line_tolerance: how far off an edge's line a vertex must be; < 0 means a relative 1e-9 of
// the polygon's extent (only exact collinearity).
PolygonDefect find_polygon_defect(const std::vector<Vec2>& pts,
                                  double weld_distance = kPolygonWeldDistance,
                                  double line_tolerance = -1.0);

// The points as Box2D receives them: each coordinate rounded to float32.
std::vector<Vec2> rounded_to_float(const std::vector<Vec2>& pts);

// Positive for counter-clockwise winding.
double signed_area(const std::vector<Vec2>& pts);
std::vector<Vec2> counter_clockwise(std::vector<Vec2> pts);

// The four world-space corners of a box (full extents `size`, rotated by `angle`
// radians about `center`), counter-clockwise.
std::vector<Vec2> box_corners(const Vec2& center, const Vec2& size, double angle);

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

// True when the open disc (c, r) and the counter-clockwise convex polygon share area:
// the centre is inside, or closer than r to the boundary. Touching is not overlapping.
bool disc_overlaps_convex(const Vec2& c, double r, const std::vector<Vec2>& ccw);

}  // namespace hunt
