#include "physics/box2d_world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/convex_polygon.h"
#include "physics/mutation_log.h"
#include "physics/sector_geometry.h"
#include "physics/uniform_grid.h"

namespace hunt::physics {
namespace {

// What a fixture (or body) is, packed into its user data: kind in the low two bits, index
// (agent index, obstacle index or wall id) above. Kinds, not body types, tell a frozen robot
// (a static body) from an obstacle.
enum class Tag : uintptr_t { Agent = 1, Obstacle = 2, Wall = 3 };

uintptr_t encode(Tag tag, int index) {
  return (static_cast<uintptr_t>(index) << 2) | static_cast<uintptr_t>(tag);
}
Tag tag_of(b2Fixture* f) { return static_cast<Tag>(f->GetUserData().pointer & 3u); }
int index_of(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer >> 2); }

b2Vec2 to_b2(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }
b2Vec2 to_b2(const Vec2& v) { return to_b2(v.x(), v.y()); }
Vec2 to_vec(const b2Vec2& v) { return Vec2(v.x, v.y); }

// Body transform applied in double (exact for the identity of static bodies).
Vec2 apply(const b2Transform& xf, const b2Vec2& v) {
  const double c = xf.q.c, s = xf.q.s;
  return Vec2(xf.p.x + (c * v.x - s * v.y), xf.p.y + (s * v.x + c * v.y));
}

// Thick enough that a body pushed at Box2D's 2 l.u./step limit cannot cross it.
constexpr double kWallThickness = 2.0;

std::invalid_argument bad_obstacle(int i, const std::string& why) {
  return std::invalid_argument("obstacle " + std::to_string(i) + ": " + why);
}

// Box2D's b2PolygonShape::Set silently replaces degenerate input by a unit box and takes the
// hull of non-convex input, so reject both here.
void check_polygon(const std::vector<Vec2>& pts, int i) {
  const size_t n = pts.size();
  if (n < 3 || n > static_cast<size_t>(b2_maxPolygonVertices))
    throw bad_obstacle(i, "polygon needs 3.." + std::to_string(b2_maxPolygonVertices) + " points");
  double area2 = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = pts[k];
    const Vec2& b = pts[(k + 1) % n];
    const Vec2& c = pts[(k + 2) % n];
    area2 += cross(a, b);
    // Box2D welds vertices closer than half its linear slop; keep a margin.
    if ((b - a).norm() < b2_linearSlop) throw bad_obstacle(i, "polygon edge too short");
    if (cross(b - a, c - b) < 0.0)
      throw bad_obstacle(i, "polygon not convex and counter-clockwise");
  }
  if (!(area2 > 0.0)) throw bad_obstacle(i, "polygon has no area");
}

// Distance along the unit ray (o, u) to a circle fixture's surface. Box2D's float ray–circle
// test loses digits to cancellation (errors up to ~1e-4 at a 3.0 range near grazing), so the
// hit it found is redone in double; `fallback` (Box2D's own) when double says it just misses.
double ray_circle(const Vec2& o, const Vec2& u, b2Fixture* f, double fallback) {
  const auto* circle = static_cast<const b2CircleShape*>(f->GetShape());
  const Vec2 s = o - apply(f->GetBody()->GetTransform(), circle->m_p);
  const double b = s.dot(u);
  const double r = circle->m_radius;
  const double disc = r * r - (s - b * u).squaredNorm();  // r² − (distance of the line)²
  if (disc < 0.0) return fallback;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : fallback;
}

// Closest hit along a ray, skipping the caster's own fixture: b2World::RayCast's callback in
// the reference path (BroadPhase::Box2dTree), which the rays' own walk is tested against.
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Fixture* self) : self_(self) {}
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fr) override {
    if (f == self_) return -1.0f;  // ignore, keep the ray as is
    fixture = f;
    fraction = fr;
    return fr;  // clip the ray: only closer hits are reported from now on
  }
  b2Fixture* fixture = nullptr;
  float fraction = 1.0f;

 private:
  const b2Fixture* self_;
};

// Whether a static obstacle or wall crosses a segment; agents (frozen ones too) don't block.
class SightBlocked final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float) override {
    if (tag_of(f) == Tag::Agent) return -1.0f;
    blocked = true;
    return 0.0f;  // done
  }
  bool blocked = false;
};

// One leaf of Box2D's broad-phase tree: a fixture's proxy.
struct Leaf {
  b2Fixture* fixture;
  int32 proxy;
  int32 child;
};

// Every fixture whose (fat) AABB overlaps a query box, except the caller's own, in the tree's
// order. Walks Box2D's broad-phase tree through its template query (what b2World::QueryAABB
// does, in the same order, without a virtual call per fixture).
class Collect {
 public:
  Collect(const b2BroadPhase& bp, const b2Fixture* self, std::vector<Leaf>& out)
      : bp_(bp), self_(self), out_(out) {}
  bool QueryCallback(int32 proxy_id) {
    const auto* p = static_cast<const b2FixtureProxy*>(bp_.GetUserData(proxy_id));
    if (p->fixture != self_) out_.push_back({p->fixture, proxy_id, p->childIndex});
    return true;
  }
  void query(const b2AABB& box) { bp_.Query(this, box); }

 private:
  const b2BroadPhase& bp_;
  const b2Fixture* self_;
  std::vector<Leaf>& out_;
};

b2AABB to_b2(const Box& b) {
  b2AABB box;
  box.lowerBound = to_b2(b.x0, b.y0);
  box.upperBound = to_b2(b.x1, b.y1);
  return box;
}

Box box_of(const SensedShape& s) {
  if (s.kind == SensedShape::Kind::Circle)
    return Box{s.center.x() - s.radius, s.center.y() - s.radius, s.center.x() + s.radius,
               s.center.y() + s.radius};
  Box b{s.points[0].x(), s.points[0].y(), s.points[0].x(), s.points[0].y()};
  for (const Vec2& p : s.points) {
    b.x0 = std::min(b.x0, p.x());
    b.y0 = std::min(b.y0, p.y());
    b.x1 = std::max(b.x1, p.x());
    b.y1 = std::max(b.y1, p.y());
  }
  return b;
}

// Order of hit kinds for equal distances, so a reading never depends on tree order.
int kind_rank(HitKind k) { return static_cast<int>(k); }

class ContactCounter final : public b2ContactListener {
 public:
  void BeginContact(b2Contact* c) override {
    if (c->IsTouching() &&
        (tag_of(c->GetFixtureA()) == Tag::Agent || tag_of(c->GetFixtureB()) == Tag::Agent))
      ++begun;
  }
  int begun = 0;
};

}  // namespace

struct Box2dWorld::Impl {
  // Built from `spec`; every mutating call after that is in `log`.
  explicit Impl(std::shared_ptr<const WorldSpec> spec);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  struct Agent {
    b2Body* body = nullptr;
    b2Fixture* fixture = nullptr;
    double range = 0.0;
    double radius = 0.0;
    HitKind kind = HitKind::Robot;
    int id = 0;
    bool frozen = false;
    Vec2 pos = Vec2::Zero();  // the authoritative position, in double
    Vec2 vel = Vec2::Zero();  // commanded for the next step
  };
  // What one broad-phase candidate is: its kind and index (agent, obstacle or wall).
  struct Candidate {
    Tag tag;
    int index;
  };

  std::shared_ptr<const WorldSpec> spec;
  MutationLog log;
  bool logging = true;      // false after disable_snapshots()
  ContactCounter contacts;  // declared before the world, which points to it
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<Agent> agents;
  std::vector<SensedShape> obstacles;  // by obstacle index, in double from the spec
  std::vector<SensedShape> walls;      // by wall id
  std::optional<Bounds> bounds;
  // Wall w's inner face as the half-plane {x : n·x >= c} it occupies.
  std::array<Vec2, 4> wall_normal{Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
  std::array<double, 4> wall_offset{};
  SensorModel model = SensorModel::Exact;
  int rays_per_sector = 1;
  // Unit ray directions relative to the heading, sector-major: computed once, rotated per scan.
  std::vector<Vec2> ray_dirs;
  BroadPhase broad_phase = BroadPhase::Grid;
  UniformGrid grid;  // agents placed anew after every step and teleport
  bool grid_built = false;

  const Agent& agent(int i) const { return agents.at(static_cast<size_t>(i)); }
  Agent& agent(int i) { return agents.at(static_cast<size_t>(i)); }

  void add_agent(const AgentSpec& spec, HitKind kind, int index);
  void add_obstacle(const Obstacle& o, int index);
  void add_walls(const Bounds& b);

  const SensedShape& static_shape(Tag tag, int index) const {
    return tag == Tag::Wall ? walls[static_cast<size_t>(index)]
                            : obstacles[static_cast<size_t>(index)];
  }
  // The static shapes in the grid's numbering: obstacles, then walls.
  Candidate static_candidate(int s) const {
    const int n = static_cast<int>(obstacles.size());
    return s < n ? Candidate{Tag::Obstacle, s} : Candidate{Tag::Wall, s - n};
  }
  void build_static_grid();
  void place_agents_in_grid();
  // The leaves of Box2D's tree whose fat boxes meet `box`, except agent `self`'s (−1: none).
  void tree_query(int self, const Box& box, std::vector<Leaf>& out) const {
    out.clear();
    const b2Fixture* own = self >= 0 ? agents[static_cast<size_t>(self)].fixture : nullptr;
    Collect(world.GetContactManager().m_broadPhase, own, out).query(to_b2(box));
  }
  // The bodies that may touch `box`, except agent `self` (−1: none): from the grid, exactly
  // those whose own box meets it (padded; physics/uniform_grid.h), or from Box2D's tree.
  void query(int self, const Box& box, std::vector<Candidate>& out) const {
    query(self, box, out, broad_phase);
  }
  void query(int self, const Box& box, std::vector<Candidate>& out, BroadPhase with) const {
    out.clear();
    if (with == BroadPhase::Grid) {
      thread_local std::vector<int> near_agents, near_statics;
      near_agents.clear();
      near_statics.clear();
      grid.query(box, self, near_agents, near_statics);
      for (int i : near_agents) out.push_back({Tag::Agent, i});
      for (int k : near_statics) out.push_back(static_candidate(k));
      return;
    }
    thread_local std::vector<Leaf> leaves;
    tree_query(self, box, leaves);
    for (const Leaf& l : leaves) out.push_back({tag_of(l.fixture), index_of(l.fixture)});
  }
  // Whether a static obstacle or wall among `cands` meets the segment a–b.
  bool blocked(const Vec2& a, const Vec2& b, const std::vector<Candidate>& cands) const {
    for (const Candidate& c : cands)
      if (c.tag != Tag::Agent && segment_meets(a, b, static_shape(c.tag, c.index))) return true;
    return false;
  }
  // The mutations, unlogged (Box2dWorld's methods log them; a replay must not).
  void set_velocity(int agent, const Vec2& v);
  void teleport(int agent, const Vec2& p);
  void freeze(int agent);
  void step(double dt);
  void apply(const Mutation& m);

  void exact_scan(const Agent& a, double heading, const std::vector<Candidate>& cands,
                  SectorScan& out) const;
  void ray_scan(const Agent& a, double heading, const std::vector<Leaf>& leaves,
                SectorScan& out) const;
  // b2World::RayCast from p1 to p2 with the closest-hit rule, over `leaves` (the tree's own
  // walk with BroadPhase::Box2dTree).
  void ray_cast(const b2Vec2& p1, const b2Vec2& p2, const b2Fixture* self,
                const std::vector<Leaf>& leaves, b2Fixture*& hit, float& fraction) const;
  void place(Agent& a, const Vec2& p) {
    a.pos = p;
    const b2Vec2 f = to_b2(p);
    if (!(a.body->GetPosition() == f)) a.body->SetTransform(f, 0.0f);
  }
};

void Box2dWorld::Impl::add_agent(const AgentSpec& spec, HitKind kind, int index) {
  if (!(spec.radius > 0.0)) throw std::invalid_argument("agent radius must be positive");
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = to_b2(spec.pose.p);
  bd.fixedRotation = true;  // the heading is simulation state, not Box2D's angle
  // No bullets: Box2D's time-of-impact sub-stepping between many touching dynamic bodies
  // costs ~0.5 ms per body per step in a crowd. Agents still get it against static bodies.
  bd.bullet = false;
  bd.linearDamping = 0.0f;
  bd.angularDamping = 0.0f;
  bd.userData.pointer = encode(Tag::Agent, index);
  b2Body* body = world.CreateBody(&bd);

  b2CircleShape circle;
  circle.m_radius = static_cast<float>(spec.radius);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.userData.pointer = encode(Tag::Agent, index);
  Agent a;
  a.body = body;
  a.fixture = body->CreateFixture(&fd);
  a.range = spec.sensing_range;
  a.radius = spec.radius;
  a.kind = kind;
  a.id = kind == HitKind::Evader ? 0 : spec.id;
  a.pos = spec.pose.p;
  agents.push_back(a);
}

void Box2dWorld::Impl::add_obstacle(const Obstacle& o, int index) {
  // Static bodies stay at the origin with shapes in world coordinates, so ray casts and
  // distances need no transform (no float rounding from one).
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.userData.pointer = encode(Tag::Obstacle, index);
  b2PolygonShape poly;
  b2CircleShape circle;
  b2FixtureDef fd;
  switch (o.kind) {
    case Obstacle::Kind::Box:
      if (!(o.size.x() > 0.0 && o.size.y() > 0.0))
        throw bad_obstacle(index, "box needs a positive size");
      poly.SetAsBox(static_cast<float>(o.size.x() / 2), static_cast<float>(o.size.y() / 2),
                    to_b2(o.center), static_cast<float>(o.angle));
      fd.shape = &poly;
      obstacles.push_back(SensedShape::polygon(
          o.points.size() == 4 ? o.points : box_corners(o.center, o.size, o.angle)));
      break;
    case Obstacle::Kind::Circle:
      if (!(o.radius > 0.0)) throw bad_obstacle(index, "circle needs a positive radius");
      circle.m_p = to_b2(o.center);
      circle.m_radius = static_cast<float>(o.radius);
      fd.shape = &circle;
      obstacles.push_back(SensedShape::circle(o.center, o.radius));
      break;
    case Obstacle::Kind::Polygon: {
      check_polygon(o.points, index);
      b2Vec2 v[b2_maxPolygonVertices];
      for (size_t k = 0; k < o.points.size(); ++k) v[k] = to_b2(o.points[k]);
      poly.Set(v, static_cast<int32>(o.points.size()));
      fd.shape = &poly;
      obstacles.push_back(SensedShape::polygon(o.points));
      break;
    }
  }
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.userData.pointer = encode(Tag::Obstacle, index);
  world.CreateBody(&bd)->CreateFixture(&fd);
}

void Box2dWorld::Impl::add_walls(const Bounds& b) {
  if (!(b.xmax > b.xmin && b.ymax > b.ymin)) throw std::invalid_argument("empty bounds");
  bounds = b;
  wall_offset = {-b.ymin, b.xmax, b.ymax, -b.xmin};
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.userData.pointer = encode(Tag::Wall, 0);
  b2Body* body = world.CreateBody(&bd);
  const double t = kWallThickness;
  // Corners given directly (not SetAsBox's centre ± half extent) so each inner face is the
  // bound's float value exactly. Bottom and top span the corners.
  const double rect[4][4] = {{b.xmin - t, b.ymin - t, b.xmax + t, b.ymin},  // 0 bottom
                             {b.xmax, b.ymin, b.xmax + t, b.ymax},          // 1 right
                             {b.xmin - t, b.ymax, b.xmax + t, b.ymax + t},  // 2 top
                             {b.xmin - t, b.ymin, b.xmin, b.ymax}};         // 3 left
  for (int w = 0; w < 4; ++w) {
    const double* r = rect[w];
    const b2Vec2 v[4] = {to_b2(r[0], r[1]), to_b2(r[2], r[1]), to_b2(r[2], r[3]),
                         to_b2(r[0], r[3])};
    b2PolygonShape poly;
    poly.Set(v, 4);
    b2FixtureDef fd;
    fd.shape = &poly;
    fd.friction = 0.0f;
    fd.restitution = 0.0f;
    fd.userData.pointer = encode(Tag::Wall, w);
    body->CreateFixture(&fd);
    // The sensor sees the wall's inner face at the bound itself, in double.
    walls.push_back(SensedShape::polygon(
        {Vec2(r[0], r[1]), Vec2(r[2], r[1]), Vec2(r[2], r[3]), Vec2(r[0], r[3])}));
  }
}

void Box2dWorld::Impl::exact_scan(const Agent& a, double heading,
                                  const std::vector<Candidate>& cands, SectorScan& out) const {
  const SectorBorders borders = sector_borders(heading);
  // Inside the arena a wall is the half-plane beyond its inner face: whatever of the half-
  // plane lies past the wall box's ends is farther than the neighbouring wall.
  const bool inside = bounds && a.pos.x() > bounds->xmin && a.pos.x() < bounds->xmax &&
                      a.pos.y() > bounds->ymin && a.pos.y() < bounds->ymax;
  // Nearest first, roughly: candidates whose lower bound on distance lies within half the
  // range are read first; the rest are skipped once every sector already reads closer
  // than their bound (strictly, so ties keep the kind/id rule). Readings are exactly those
  // of reading every candidate.
  struct Cand {
    Candidate f;
    double lb;
  };
  thread_local std::vector<Cand> order;
  order.clear();
  for (const Candidate& f : cands) {
    const Tag tag = f.tag;
    const int idx = f.index;
    double lb;
    if (tag == Tag::Agent) {
      const Agent& o = agents[static_cast<size_t>(idx)];
      lb = (o.pos - a.pos).norm() - o.radius;
    } else if (tag == Tag::Wall && inside) {
      lb = wall_offset[static_cast<size_t>(idx)] - wall_normal[static_cast<size_t>(idx)].dot(a.pos);
    } else {
      const SensedShape& sh = static_shape(tag, idx);
      lb = (sh.center - a.pos).norm() - sh.radius;
    }
    if (lb <= a.range) order.push_back({f, lb});
  }
  ShapeReadings r;
  const auto read = [&](const Candidate& f) {
    const Tag tag = f.tag;
    const int idx = f.index;
    HitKind kind;
    int id;
    if (tag == Tag::Agent) {
      const Agent& o = agents[static_cast<size_t>(idx)];
      SensedShape disc;
      disc.center = o.pos;
      disc.radius = o.radius;
      sector_distances(a.pos, borders, a.range, disc, r);
      kind = o.kind;
      id = o.id;
    } else if (tag == Tag::Wall && inside) {
      half_plane_distances(a.pos, borders, a.range, wall_normal[static_cast<size_t>(idx)],
                           wall_offset[static_cast<size_t>(idx)], r);
      kind = HitKind::Wall;
      id = idx;
    } else {
      sector_distances(a.pos, borders, a.range, static_shape(tag, idx), r);
      kind = tag == Tag::Wall ? HitKind::Wall : HitKind::Obstacle;
      id = idx;
    }
    for (int q = 0; q < r.count; ++q) {
      const double d = r.d[static_cast<size_t>(q)];
      SectorReading& s = out.sectors[static_cast<size_t>(r.sector[static_cast<size_t>(q)])];
      const bool better = !s.hit || d < s.distance ||
                          (d == s.distance &&
                           (kind_rank(kind) < kind_rank(s.what) || (kind == s.what && id < s.id)));
      if (!better) continue;
      s.hit = true;
      s.distance = d;
      s.what = kind;
      s.id = id;
    }
  };
  const double near = 0.5 * a.range;
  for (const Cand& c : order)
    if (c.lb < near) read(c.f);
  double worst = 0.0;  // the farthest sector reading so far (the range where none)
  for (const SectorReading& s : out.sectors) worst = std::max(worst, s.hit ? s.distance : a.range);
  for (const Cand& c : order) {
    if (c.lb < near || c.lb > worst) continue;
    read(c.f);
    worst = 0.0;
    for (const SectorReading& s : out.sectors)
      worst = std::max(worst, s.hit ? s.distance : a.range);
  }
}

void Box2dWorld::Impl::ray_cast(const b2Vec2& p1, const b2Vec2& p2, const b2Fixture* self,
                                const std::vector<Leaf>& leaves, b2Fixture*& hit,
                                float& fraction) const {
  if (broad_phase == BroadPhase::Box2dTree) {
    ClosestHit closest(self);
    world.RayCast(&closest, p1, p2);
    hit = closest.fixture;
    fraction = closest.fraction;
    return;
  }
  // b2DynamicTree::RayCast's own tests and clipping, leaf by leaf in the tree's order: a leaf
  // the tree would not reach fails them too, or its shape lies too far off the ray to be hit.
  const b2BroadPhase& bp = world.GetContactManager().m_broadPhase;
  b2Vec2 r = p2 - p1;
  r.Normalize();
  const b2Vec2 v = b2Cross(1.0f, r);
  const b2Vec2 abs_v = b2Abs(v);
  float max_fraction = 1.0f;
  b2AABB segment;
  const auto clip = [&] {
    const b2Vec2 t = p1 + max_fraction * (p2 - p1);
    segment.lowerBound = b2Min(p1, t);
    segment.upperBound = b2Max(p1, t);
  };
  clip();
  hit = nullptr;
  fraction = 1.0f;
  for (const Leaf& leaf : leaves) {
    const b2AABB& box = bp.GetFatAABB(leaf.proxy);
    if (!b2TestOverlap(box, segment)) continue;
    const b2Vec2 c = box.GetCenter();
    const b2Vec2 h = box.GetExtents();
    if (b2Abs(b2Dot(v, p1 - c)) - b2Dot(abs_v, h) > 0.0f) continue;
    b2RayCastInput in;
    in.p1 = p1;
    in.p2 = p2;
    in.maxFraction = max_fraction;
    b2RayCastOutput out;
    if (!leaf.fixture->RayCast(&out, in, leaf.child)) continue;
    if (leaf.fixture == self) continue;  // the caster's own body: the ray goes on unclipped
    hit = leaf.fixture;                  // the closest so far: the ray is clipped there
    fraction = out.fraction;
    if (out.fraction == 0.0f) return;  // Box2D stops at a zero fraction
    max_fraction = out.fraction;
    clip();
  }
}

void Box2dWorld::Impl::ray_scan(const Agent& a, double heading, const std::vector<Leaf>& leaves,
                                SectorScan& out) const {
  const b2Vec2 origin = a.body->GetPosition();
  const double ox = origin.x, oy = origin.y;
  const double ch = std::cos(heading), sh = std::sin(heading);
  const int k_rays = rays_per_sector;
  for (int t = 0; t < kSectors; ++t) {
    SectorReading& r = out.sectors[static_cast<size_t>(t)];
    for (int k = 0; k < k_rays; ++k) {
      const Vec2& u = ray_dirs[static_cast<size_t>(t * k_rays + k)];
      const double dx = ch * u.x() - sh * u.y(), dy = sh * u.x() + ch * u.y();
      // Only a hit closer than the sector's best so far can change the reading.
      const double len = r.hit ? r.distance : a.range;
      const b2Vec2 end = to_b2(ox + len * dx, oy + len * dy);
      if (end == origin) break;  // nothing can be closer (and Box2D rejects empty rays)
      b2Fixture* hit = nullptr;
      float fraction = 1.0f;
      ray_cast(origin, end, a.fixture, leaves, hit, fraction);
      if (hit == nullptr) continue;
      // Polygons: the fraction along the float ray's own length is accurate (~1e-7).
      const double ex = end.x - ox, ey = end.y - oy;
      double d = fraction * std::sqrt(ex * ex + ey * ey);
      if (hit->GetShape()->GetType() == b2Shape::e_circle)
        d = ray_circle(Vec2(ox, oy), Vec2(dx, dy), hit, d);
      d = std::min(d, a.range);
      if (r.hit && d >= r.distance) continue;
      r.hit = true;
      r.distance = d;
      const int idx = index_of(hit);
      switch (tag_of(hit)) {
        case Tag::Agent:
          r.what = agents[static_cast<size_t>(idx)].kind;
          r.id = agents[static_cast<size_t>(idx)].id;
          break;
        case Tag::Obstacle:
          r.what = HitKind::Obstacle;
          r.id = idx;
          break;
        case Tag::Wall:
          r.what = HitKind::Wall;
          r.id = idx;
          break;
      }
    }
  }
}

void Box2dWorld::Impl::build_static_grid() {
  std::vector<Box> boxes;
  for (const SensedShape& o : obstacles) boxes.push_back(box_of(o));
  for (const SensedShape& w : walls) boxes.push_back(box_of(w));
  // A sensing query then spans about 3 × 3 cells.
  double cell = 0.0;
  for (const Agent& a : agents) cell = std::max(cell, std::max(a.range, 2.0 * a.radius));
  grid.build_static(boxes, cell);
}

void Box2dWorld::Impl::place_agents_in_grid() {
  thread_local std::vector<Vec2> centres;
  thread_local std::vector<double> radii;
  centres.clear();
  radii.clear();
  for (const Agent& a : agents) {
    centres.push_back(a.pos);
    radii.push_back(a.radius);
  }
  grid.build_agents(centres, radii);
}

Box2dWorld::Impl::Impl(std::shared_ptr<const WorldSpec> built_from) : spec(std::move(built_from)) {
  Impl& m = *this;
  const WorldSpec& spec = *this->spec;
  m.world.SetContactListener(&m.contacts);
  // Velocities are zeroed after every step, so at dt = 1 a body would fall asleep after a
  // single tick and stop resolving overlaps at Box2D's "solved" tolerance (3 × slop).
  m.world.SetAllowSleeping(false);
  if (spec.rays_per_sector < 1) throw std::invalid_argument("rays_per_sector must be >= 1");
  m.model = spec.sensor_model;
  m.rays_per_sector = spec.rays_per_sector;
  const int k_rays = m.rays_per_sector;
  m.ray_dirs.reserve(static_cast<size_t>(kSectors * k_rays));
  for (int t = 0; t < kSectors; ++t)
    for (int k = 0; k < k_rays; ++k)
      m.ray_dirs.push_back(unit(sector_lo(t) + (k + 0.5) * kSectorWidth / k_rays));

  // Creation order fixes Box2D's internal order, hence bit-identical replays.
  m.agents.reserve(spec.robots.size() + 1);
  for (size_t i = 0; i < spec.robots.size(); ++i)
    m.add_agent(spec.robots[i], HitKind::Robot, static_cast<int>(i));
  m.add_agent(spec.evader, HitKind::Evader, static_cast<int>(spec.robots.size()));
  for (size_t i = 0; i < spec.obstacles.size(); ++i)
    m.add_obstacle(spec.obstacles[i], static_cast<int>(i));
  if (spec.bounds) m.add_walls(*spec.bounds);
  m.build_static_grid();
  m.place_agents_in_grid();
}

Box2dWorld::Box2dWorld(const WorldSpec& spec)
    : impl_(std::make_unique<Impl>(std::make_shared<const WorldSpec>(spec))) {}

Box2dWorld::~Box2dWorld() = default;
Box2dWorld::Box2dWorld(Box2dWorld&&) noexcept = default;
Box2dWorld& Box2dWorld::operator=(Box2dWorld&&) noexcept = default;

int Box2dWorld::agent_count() const { return static_cast<int>(impl_->agents.size()); }

Vec2 Box2dWorld::position(int agent) const { return impl_->agent(agent).pos; }

SectorScan Box2dWorld::scan(int agent, double heading) const {
  SectorScan out;
  std::vector<int> visible;
  sense(agent, heading, true, out, visible);
  return out;
}

void Box2dWorld::sense(int agent, double heading, bool only_evader, SectorScan& scan,
                       std::vector<int>& visible) const {
  const Impl& m = *impl_;
  const Impl::Agent& a = m.agent(agent);
  scan = empty_scan(a.range);
  visible.clear();
  if (!(a.range > 0.0)) return;
  // One broad-phase query over the sensing disc: the candidates for the readings and for
  // sight. A body reaching into the disc overlaps its bounding square; a segment from the
  // centre to an agent in range lies inside the disc, so whatever blocks it is here too.
  thread_local std::vector<Impl::Candidate> cands;
  const Box square = UniformGrid::square(a.pos, a.range);
  if (m.model == SensorModel::Exact) {
    m.query(agent, square, cands);
    m.exact_scan(a, heading, cands, scan);
  } else {
    // The rays: one query of Box2D's tree, whose leaves every ray of the scan then walks.
    thread_local std::vector<Leaf> leaves;
    m.tree_query(agent, square, leaves);
    m.ray_scan(a, heading, leaves, scan);
    cands.clear();
    for (const Leaf& l : leaves) cands.push_back({tag_of(l.fixture), index_of(l.fixture)});
  }

  const int evader = static_cast<int>(m.agents.size()) - 1;
  for (const Impl::Candidate& c : cands) {
    if (c.tag != Tag::Agent) continue;
    const int j = c.index;
    if (only_evader && j != evader) continue;
    const Vec2& q = m.agents[static_cast<size_t>(j)].pos;
    if ((q - a.pos).norm() > a.range) continue;
    if (!m.blocked(a.pos, q, cands)) visible.push_back(j);
  }
  std::sort(visible.begin(), visible.end());
}

bool Box2dWorld::sees(int from, int to) const {
  const Impl& m = *impl_;
  const Impl::Agent& a = m.agent(from);
  const Impl::Agent& b = m.agent(to);
  const Vec2 d = b.pos - a.pos;
  if (d.norm() > a.range) return false;
  thread_local std::vector<Impl::Candidate> cands;
  // The segment's box, padded as a sensing square is.
  const Vec2 mid = 0.5 * (a.pos + b.pos);
  const Box around = UniformGrid::square(mid, 0.5 * std::max(std::abs(d.x()), std::abs(d.y())));
  m.query(from, around, cands);
  return !m.blocked(a.pos, b.pos, cands);
}

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}
bool same_bits(float a, float b) {
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

}  // namespace

void Box2dWorld::Impl::set_velocity(int agent, const Vec2& v) {
  Agent& a = this->agent(agent);
  if (a.frozen) return;
  a.vel = v;
  a.body->SetLinearVelocity(to_b2(v));
}

void Box2dWorld::Impl::teleport(int agent, const Vec2& p) {
  Agent& a = this->agent(agent);
  place(a, p);
  a.body->SetAwake(true);
  place_agents_in_grid();
}

void Box2dWorld::Impl::freeze(int agent) {
  Agent& a = this->agent(agent);
  if (a.frozen) return;
  a.frozen = true;
  a.vel = Vec2::Zero();
  a.body->SetType(b2_staticBody);
}

void Box2dWorld::Impl::step(double dt) {
  Impl& m = *this;
  m.contacts.begun = 0;
  m.world.Step(static_cast<float>(dt), 8, 3);
  // The agents are kinematic (every paper): a free agent ends exactly where its commanded
  // velocity takes it, integrated in double. Only where Box2D resolved a contact (a touching
  // contact, or its 2-unit translation clamp) does its float answer stand.
  for (auto& a : m.agents) {
    if (a.frozen) continue;
    bool free = (a.vel * dt).norm() <= b2_maxTranslation;
    for (b2ContactEdge* e = a.body->GetContactList(); free && e; e = e->next)
      if (e->contact->IsTouching() && e->contact->IsEnabled()) free = false;
    m.place(a, free ? Vec2(a.pos + a.vel * dt) : to_vec(a.body->GetPosition()));
    // Velocity-commanded agents: contact impulses must not carry over into the next tick.
    a.vel = Vec2::Zero();
    a.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  }
  m.place_agents_in_grid();  // the one spatial pass of the tick: every query reads it
}

void Box2dWorld::Impl::apply(const Mutation& m) {
  switch (m.kind) {
    case Mutation::Kind::Velocity:
      set_velocity(m.agent, Vec2(m.x, m.y));
      return;
    case Mutation::Kind::Teleport:
      teleport(m.agent, Vec2(m.x, m.y));
      return;
    case Mutation::Kind::Freeze:
      freeze(m.agent);
      return;
    case Mutation::Kind::Step:
      step(m.x);
      return;
  }
}

void Box2dWorld::set_velocity(int agent, const Vec2& v) {
  Impl& m = *impl_;
  const Impl::Agent& a = m.agent(agent);
  if (a.frozen) return;
  // Setting zero on a body at rest with the very same bits changes nothing (Box2D only
  // wakes a body for a non-zero velocity): most agents at rest, most ticks, are not logged.
  const b2Vec2 now = a.body->GetLinearVelocity();
  const bool no_op = same_bits(v.x(), 0.0) && same_bits(v.y(), 0.0) && same_bits(a.vel.x(), 0.0) &&
                     same_bits(a.vel.y(), 0.0) && same_bits(now.x, 0.0f) && same_bits(now.y, 0.0f);
  if (m.logging && !no_op) m.log.push({Mutation::Kind::Velocity, agent, v.x(), v.y()});
  m.set_velocity(agent, v);
}

void Box2dWorld::teleport(int agent, const Vec2& p) {
  impl_->agent(agent);  // out of range throws before anything is logged
  if (impl_->logging) impl_->log.push({Mutation::Kind::Teleport, agent, p.x(), p.y()});
  impl_->teleport(agent, p);
}

void Box2dWorld::freeze(int agent) {
  impl_->agent(agent);
  if (impl_->logging) impl_->log.push({Mutation::Kind::Freeze, agent, 0.0, 0.0});
  impl_->freeze(agent);
}

void Box2dWorld::step(double dt) {
  if (impl_->logging) impl_->log.push({Mutation::Kind::Step, 0, dt, 0.0});
  impl_->step(dt);
}

namespace {

struct Box2dSnapshot final : PhysicsSnapshot {
  std::shared_ptr<const WorldSpec> spec;
  MutationLog log;
};

}  // namespace

std::shared_ptr<const PhysicsSnapshot> Box2dWorld::snapshot() const {
  if (!impl_->logging)
    throw std::logic_error("Box2dWorld::snapshot: snapshots were disabled for this world");
  auto s = std::make_shared<Box2dSnapshot>();
  s->spec = impl_->spec;
  s->log = impl_->log;
  return s;
}

void Box2dWorld::disable_snapshots() {
  impl_->logging = false;
  impl_->log = MutationLog();
}

void Box2dWorld::restore(const PhysicsSnapshot& snapshot) {
  const auto* s = dynamic_cast<const Box2dSnapshot*>(&snapshot);
  if (!s) throw std::invalid_argument("Box2dWorld::restore: not a snapshot of a Box2dWorld");
  const size_t agents = s->spec->robots.size() + 1;
  if (agents != impl_->agents.size())
    throw std::invalid_argument("Box2dWorld::restore: the snapshot's world has " +
                                std::to_string(agents) + " agents, this one " +
                                std::to_string(impl_->agents.size()));
  auto fresh = std::make_unique<Impl>(s->spec);
  s->log.for_each([&](const Mutation& m) { fresh->apply(m); });
  fresh->log = s->log;
  impl_ = std::move(fresh);  // a restored world keeps its log again, whatever this one did
}

void Box2dWorld::set_broad_phase(BroadPhase b) { impl_->broad_phase = b; }

std::vector<NearBody> Box2dWorld::bodies_near(const Vec2& c, double half, int self,
                                              BroadPhase b) const {
  const Impl& m = *impl_;
  std::vector<Impl::Candidate> cands;
  m.query(self, UniformGrid::square(c, half), cands, b);
  std::vector<NearBody> out;
  for (const Impl::Candidate& k : cands)
    out.push_back({k.tag == Tag::Agent      ? NearBody::Kind::Agent
                   : k.tag == Tag::Obstacle ? NearBody::Kind::Obstacle
                                            : NearBody::Kind::Wall,
                   k.index});
  std::sort(out.begin(), out.end());
  return out;
}

std::array<double, 4> Box2dWorld::body_box(const NearBody& body) const {
  const Impl& m = *impl_;
  Box b;
  if (body.kind == NearBody::Kind::Agent) {
    const Impl::Agent& a = m.agent(body.index);
    b = Box{a.pos.x() - a.radius, a.pos.y() - a.radius, a.pos.x() + a.radius, a.pos.y() + a.radius};
  } else {
    b = box_of(
        m.static_shape(body.kind == NearBody::Kind::Wall ? Tag::Wall : Tag::Obstacle, body.index));
  }
  return {b.x0, b.y0, b.x1, b.y1};
}

int Box2dWorld::contacts_begun_last_step() const { return impl_->contacts.begun; }

double Box2dWorld::min_clearance() const {
  return min_clearance_below(std::numeric_limits<double>::infinity());
}

double Box2dWorld::min_clearance_below(double bound) const {
  const Impl& m = *impl_;
  double best = std::numeric_limits<double>::infinity();
  thread_local std::vector<Impl::Candidate> cands;
  for (size_t i = 0; i < m.agents.size(); ++i) {
    const auto& a = m.agents[i];
    // Only gaps below the bound matter; never look past the sensing range.
    const double margin = std::max(0.0, std::min(a.range, std::min(bound, best)));
    m.query(static_cast<int>(i), UniformGrid::square(a.pos, a.radius + margin), cands);
    for (const Impl::Candidate& c : cands) {
      double g;
      if (c.tag == Tag::Agent) {
        const auto& o = m.agents[static_cast<size_t>(c.index)];
        g = (o.pos - a.pos).norm() - a.radius - o.radius;
      } else {
        g = signed_distance(a.pos, m.static_shape(c.tag, c.index)) - a.radius;
      }
      if (g <= margin) best = std::min(best, g);
    }
  }
  return best;
}

}  // namespace hunt::physics
