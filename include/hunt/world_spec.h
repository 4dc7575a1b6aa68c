// The immutable description of one scenario (like MuJoCo's mjModel): arena, obstacles,
// agents, strategies with their parameters, scripted events and limits. Loaded once from
// a world file (include/hunt/world_loader.h), never mutated by a run; the evolving state lives in
// include/hunt/sim_state.h.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hunt/agent_body.h"
#include "hunt/geometry.h"
#include "hunt/randomize.h"

namespace hunt {

enum class Role { Robot, Evader };

const char* to_string(Role r);

// An agent of the world: its body (radius, max_step, ...: include/hunt/agent_body.h), who it is
// and where it starts.
struct AgentSpec : AgentBody {
  int id = 0;  // robots: positive, unique; the evader: 0
  Role role = Role::Robot;
  Pose pose;                   // initial pose (heading in radians)
  std::optional<int> fail_at;  // tick at which the robot becomes dysfunctional

  bool operator==(const AgentSpec&) const = default;
};

struct Obstacle {
  enum class Kind { Box, Circle, Polygon };
  Kind kind = Kind::Circle;
  // Box: center, size (full extents), angle (radians). Circle: center, radius.
  // Polygon: points. For Box, `points` also holds the four world-space corners
  // (counter-clockwise) so consumers can treat boxes as polygons.
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2::Zero();
  double angle = 0.0;
  double radius = 0.0;
  std::vector<Vec2> points;  // counter-clockwise after loading

  bool operator==(const Obstacle&) const = default;
};

struct Bounds {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool contains(const Vec2& p, double margin = 0.0) const {
    return p.x() - margin >= xmin && p.x() + margin <= xmax && p.y() - margin >= ymin &&
           p.y() + margin <= ymax;
  }
  bool operator==(const Bounds&) const = default;
};

// Parameters are numbers (booleans are stored as 0/1, integers as whole doubles);
// every key has a default from the papers, the file only overrides.
using Params = std::map<std::string, double>;

struct StrategySpec {
  std::string name;
  Params params;  // complete after loading: defaults merged with the file's values

  bool operator==(const StrategySpec&) const = default;
};

struct Event {
  enum class Kind { TeleportEvader, Fail };
  int at = 0;  // tick, applied before that tick's decisions
  Kind kind = Kind::Fail;
  Vec2 position = Vec2::Zero();  // TeleportEvader
  int robot = 0;                 // Fail: robot id

  bool operator==(const Event&) const = default;
};

// How a sector reading is computed (docs/worlds.md "Sensor"). Exact: the true minimum
// distance to any surface point inside the 40° sector (the papers' sensor). Rays: the
// nearest hit of K rays spread evenly over the sector (kept to show the sensitivity).
enum class SensorModel { Exact, Rays };
const char* to_string(SensorModel m);

// Why `name` cannot name a world or a sweep, or "" when it can: a name is one component of
// the output path, so it is non-empty, at most limits::kMaxNameBytes bytes, not "." or "..",
// and is UTF-8 text with no '/', '\\', control character (U+0000-U+001F, U+007F-U+009F) or NUL.
std::string name_problem(const std::string& name);

// Where a value was written: the world file (or the `--set KEY=VALUE` argument that wrote
// it) and a 1-based line and column; line 0 when unknown (a world built in code).
struct KeyLocation {
  std::string file;
  int line = 0, col = 0;

  bool operator==(const KeyLocation&) const = default;
};

struct WorldSpec {
  std::string name;
  std::string description;
  std::string source;  // path of the world file it came from ("" if built in code)
  // `narrative: NAME`: the paper's narrated run this world stands for (engine/narratives.h).
  // The loader only checks that it is a non-empty string; the apps check the name and that
  // the world fits it, and judge every run against it. "" when the world names none.
  std::string narrative;
  KeyLocation narrative_at;  // where the name is written, for those checks' errors
  // `plugins:`: the plugins the world loads (include/hunt/plugin_loader.h), as absolute paths,
  // loaded by the loader before it reads the strategies.
  std::vector<std::string> plugins;
  uint64_t seed = 1;
  int max_steps = 4000;
  double dt = 1.0;
  SensorModel sensor_model = SensorModel::Exact;  // `sensor: {model: exact | rays}`
  int rays_per_sector = 5;  // `sensor: {model: rays, rays: K}`: rays cast per 40° sector
  std::optional<Bounds> bounds;
  std::vector<Obstacle> obstacles;
  std::vector<AgentSpec> robots;  // in file order
  AgentSpec evader;
  StrategySpec team;
  StrategySpec evader_strategy;
  std::vector<Event> events;  // sorted by `at`, stable
  // The world file's `randomize:` block, still to be drawn (WorldTemplate::draw); empty in a
  // drawn world, which lists what was drawn for its seed in `drawn` instead.
  std::vector<RandomizeEntry> randomize;
  std::vector<DrawnValue> drawn;

  // Every field equal: the same world (a snapshot fits only an episode of the same world).
  bool operator==(const WorldSpec&) const = default;

  const AgentSpec* robot_by_id(int id) const {
    for (const auto& r : robots)
      if (r.id == id) return &r;
    return nullptr;
  }
};

}  // namespace hunt
