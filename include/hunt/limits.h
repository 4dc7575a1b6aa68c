// The ranges every input value must lie in: what Box2D (float32, 2.4) represents with useful
// precision, and what keeps a run's work bounded. The world loader and the sweep parser
// refuse a value outside them at its line:column, naming the limit (docs/worlds.md "Limits").
// core/ cannot include Box2D, so its constants are mirrored here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hunt::limits {

// Box2D 2.4's b2_linearSlop: its collision tolerance, below which it welds vertices.
inline constexpr double kBox2dLinearSlop = 0.005;
// Box2D 2.4's b2_maxTranslation: the farthest it moves a body in one step.
inline constexpr double kBox2dMaxTranslation = 2.0;

// |x| and |y| of every position (poses, bounds, centres, polygon vertices, teleport
// targets). A float's spacing at 1e4 is 2^-10 ≈ 0.001, a fifth of the linear slop; farther
// out Box2D's contacts and the float positions of distinct agents blur together.
inline constexpr double kMaxCoordinate = 1e4;
// Sizes, radii and ranges (sensing_range, sense_sigma): the diagonal of the largest world,
// beyond which a longer range sees nothing more (and float distances lose their digits).
inline constexpr double kMaxLength = 3e4;
// Smallest radius or box side: Box2D's polygon skin (2 × linear slop); anything thinner is
// below its contact tolerance.
inline constexpr double kMinSize = 2 * kBox2dLinearSlop;
// Polygons, checked on their float32 vertices as Box2D receives them: no two vertices
// closer than the linear slop (Box2D welds them) and every vertex at least half the slop
// off the line of every edge it is not on (Box2D drops collinear points and asserts when
// fewer than three are left, or when the area vanishes).
inline constexpr double kPolygonMinEdge = kBox2dLinearSlop;
inline constexpr double kPolygonMinOffset = 0.5 * kBox2dLinearSlop;
// For a large polygon the offset is also at least this fraction of its diameter: Box2D's
// float hull test (a cross product of vertex differences) errs by a few float epsilons
// (6e-8) of the diameter, so a thinner sliver could be misjudged collinear.
inline constexpr double kPolygonRelativeOffset = 1e-5;

// Length an agent may move in one tick: max_step (step kinematics) and v_max × dt (omni,
// differential). Box2D clamps a body's step at b2_maxTranslation, so more would not move it.
inline constexpr double kMaxStepLength = kBox2dMaxTranslation;
// Seconds per tick. Below 1e-6 a tick's motion is under a float's resolution of the
// positions; above 100 the per-tick motion limit leaves no useful speed.
inline constexpr double kMinDt = 1e-6;
inline constexpr double kMaxDt = 100.0;
// |angle| in degrees (headings, angle_deg): ten turns. Beyond, the float angle Box2D gets
// loses its low digits (and 1e308 degrees overflows float to infinity).
inline constexpr double kMaxAngleDeg = 3600.0;

// Noise: wheel slip multiplies each wheel's travel by 1 + N(0, σ), so σ > 1 is no longer
// slip; perception noise is a length.
inline constexpr double kMaxSlipSigma = 1.0;
inline constexpr double kMaxSenseSigma = kMaxLength;
// Any other strategy number: gains and lengths squared stay far inside double and float.
inline constexpr double kMaxParamMagnitude = 1e9;
// Any strategy integer (counts of steps or of candidates a tick loops over): a tick's work
// stays bounded and the value fits an int.
inline constexpr double kMaxIntegerParam = 1e6;
// The evader's candidate escape directions Q (each is tested against every sector every
// tick): 0.1° apart at most.
inline constexpr int kMaxDirections = 3600;

// Ticks per run (max_steps): 1e7 ticks keep a run's time and trace bounded.
inline constexpr int kMaxSteps = 10'000'000;
// Rays per 40° sector (`sensor: {model: rays}`).
inline constexpr int kMaxRays = 64;
// Robots per world: memory (about 2 KB each, Box2D's body included) and a tick's time (the
// broad phase is a uniform grid, so a tick's cost grows with N, not N²) allow more; 100,000
// keeps a trace's rows (≈ 60 bytes per robot per step) and a world file within reach. The
// load-time placement checks use the same grid.
inline constexpr size_t kMaxRobots = 100'000;
// Obstacles and events per world.
inline constexpr size_t kMaxObstacles = 10000;
inline constexpr size_t kMaxEvents = 10000;
inline constexpr size_t kMaxPlugins = 100;  // a world's or a sweep's `plugins:`

// A sweep: seeds, grid points (the product of the axes' lengths, counted before any point
// is built) and episodes (points × seeds).
inline constexpr uint64_t kMaxSeeds = 1'000'000;
inline constexpr uint64_t kMaxGridPoints = 1'000'000;
inline constexpr uint64_t kMaxEpisodes = 10'000'000;

// World and sweep files are read whole: at most 32 MiB (the shipped ones are a few KiB; a world
// of kMaxRobots robots written one per line takes about 5 MiB).
inline constexpr size_t kMaxInputBytes = 32u << 20;
// A name (world or sweep) is one path component of the output folder: at most 255 bytes,
// the common file-name limit.
inline constexpr size_t kMaxNameBytes = 255;

}  // namespace hunt::limits
