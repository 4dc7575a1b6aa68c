// The broad phase of the exact sensor, sight and clearance: a uniform grid over the agents'
// positions in double, rebuilt once per tick (after the physics step; O(N)), and over the
// static shapes' boxes, built once. A query square yields exactly the bodies whose own box
// (an agent's disc's, a static shape's in double) meets the square padded by kPad: what
// Box2D's tree yields for the same square once its fattened boxes (b2_aabbExtension = 0.1
// beyond each shape) are trimmed to the shapes' own, so every reading, sighting and
// clearance is the same (tests/physics/test_uniform_grid.cpp holds the two against each other
// on random layouts). Box2D keeps the bodies, contacts and the tree of its own step.
//
// Agents sit in the cell of their centre; a query reaches out by the largest agent radius.
// A static shape sits in every cell its box covers (one spanning more than kMaxStaticCells,
// such as a wall, is kept aside and tested on its box), and a query reports it once, from
// the cell holding the lower-left corner of where its box and the square meet.
#pragma once

#include <cstdint>
#include <vector>

#include "hunt/geometry.h"

namespace hunt::physics {

// A closed axis-aligned box.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool overlaps(const Box& b) const { return x0 <= b.x1 && b.x0 <= x1 && y0 <= b.y1 && b.y0 <= y1; }
};

class UniformGrid {
 public:
  // A query square grows by this much times (1 + its largest |coordinate|) on every side, so
  // that rounding in a shape's box never leaves out one the square touches: far below Box2D's
  // 0.1 fattening, so whatever the padded square holds Box2D's tree yields too.
  static constexpr double kPad = 1e-9;
  static constexpr int kMaxStaticCells = 64;

  // Cells of side `cell` (> 0): the largest sensing range serves best, as a sensing query then
  // spans 3 × 3 cells. `statics` are the static shapes' boxes, ids 0..size−1.
  void build_static(const std::vector<Box>& statics, double cell);
  // The agents (ids 0..size−1), placed anew: centres and radii.
  void build_agents(const std::vector<Vec2>& centres, const std::vector<double>& radii);

  // The square of half-width `half` about c, padded (kPad).
  static Box square(const Vec2& c, double half);
  // Agents (except `self`) whose disc's box meets `q`, and statics whose box meets `q`, each
  // once, in no particular order (appended).
  void query(const Box& q, int self, std::vector<int>& agents, std::vector<int>& statics) const;

 private:
  struct Layout {
    double x0 = 0.0, y0 = 0.0, cell = 1.0;
    int nx = 0, ny = 0;
    double inv = 1.0;  // 1 / cell
    // The cell column / row of x / y, clamped to the grid (monotone in x / y).
    int cx(double x) const { return clamp_cell((x - x0) * inv, nx); }
    int cy(double y) const { return clamp_cell((y - y0) * inv, ny); }
  };
  static int clamp_cell(double v, int n) {
    if (!(v >= 0.0)) return 0;  // also NaN
    if (v >= n - 1) return n - 1;
    return static_cast<int>(v);  // truncation is floor for v >= 0
  }
  static Layout layout(const Box& extent, double cell, size_t items);

  double cell_ = 1.0;
  // Agents: counting-sorted by cell.
  Layout agent_layout_;
  std::vector<int> agent_start_;  // nx·ny + 1 offsets into agent_ids_
  std::vector<int> agent_ids_;
  std::vector<int> agent_cell_;  // scratch: the cell of each agent
  std::vector<Vec2> centre_;
  std::vector<double> radius_;
  double max_radius_ = 0.0;
  // Statics.
  Layout static_layout_;
  std::vector<int> static_start_;
  std::vector<int> static_ids_;
  std::vector<int> large_;  // statics spanning too many cells, tested on their box
  std::vector<Box> static_box_;
};

}  // namespace hunt::physics
