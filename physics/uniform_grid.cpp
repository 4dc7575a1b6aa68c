#include "physics/uniform_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hunt::physics {

namespace {

// Cells along an axis: at most this many in all, so a sparse world's grid stays small.
constexpr double kMaxCellsPerItem = 4.0;
constexpr double kMinCells = 64.0;

}  // namespace

UniformGrid::Layout UniformGrid::layout(const Box& extent, double cell, size_t items) {
  Layout l;
  l.x0 = extent.x0;
  l.y0 = extent.y0;
  const double w = std::max(0.0, extent.x1 - extent.x0);
  const double h = std::max(0.0, extent.y1 - extent.y0);
  // Widen the cells until the grid holds at most a few cells per item.
  const double cap = std::max(kMinCells, kMaxCellsPerItem * static_cast<double>(items));
  double c = cell;
  while ((std::floor(w / c) + 1.0) * (std::floor(h / c) + 1.0) > cap) c *= 2.0;
  l.cell = c;
  l.inv = 1.0 / c;
  l.nx = static_cast<int>(std::floor(w / c)) + 1;
  l.ny = static_cast<int>(std::floor(h / c)) + 1;
  return l;
}

void UniformGrid::build_static(const std::vector<Box>& statics, double cell) {
  cell_ = cell > 0.0 && std::isfinite(cell) ? cell : 1.0;
  static_box_ = statics;
  large_.clear();
  static_ids_.clear();
  Box extent{0.0, 0.0, 0.0, 0.0};
  if (!statics.empty()) {
    extent = statics[0];
    for (const Box& b : statics) {
      extent.x0 = std::min(extent.x0, b.x0);
      extent.y0 = std::min(extent.y0, b.y0);
      extent.x1 = std::max(extent.x1, b.x1);
      extent.y1 = std::max(extent.y1, b.y1);
    }
  }
  static_layout_ = layout(extent, cell_, statics.size());
  const Layout& l = static_layout_;
  std::vector<int> count(static_cast<size_t>(l.nx) * static_cast<size_t>(l.ny) + 1, 0);
  std::vector<char> is_large(statics.size(), 0);
  for (size_t s = 0; s < statics.size(); ++s) {
    const Box& b = statics[s];
    const long cells =
        static_cast<long>(l.cx(b.x1) - l.cx(b.x0) + 1) * (l.cy(b.y1) - l.cy(b.y0) + 1);
    if (cells > kMaxStaticCells) {
      is_large[s] = 1;
      large_.push_back(static_cast<int>(s));
      continue;
    }
    for (int y = l.cy(b.y0); y <= l.cy(b.y1); ++y)
      for (int x = l.cx(b.x0); x <= l.cx(b.x1); ++x) ++count[static_cast<size_t>(y * l.nx + x)];
  }
  static_start_.assign(count.size(), 0);
  int sum = 0;
  for (size_t k = 0; k + 1 < count.size(); ++k) {
    static_start_[k] = sum;
    sum += count[k];
  }
  static_start_.back() = sum;
  static_ids_.assign(static_cast<size_t>(sum), 0);
  std::vector<int> fill(static_start_.begin(), static_start_.end() - 1);
  for (size_t s = 0; s < statics.size(); ++s) {
    if (is_large[s]) continue;
    const Box& b = statics[s];
    for (int y = l.cy(b.y0); y <= l.cy(b.y1); ++y)
      for (int x = l.cx(b.x0); x <= l.cx(b.x1); ++x)
        static_ids_[static_cast<size_t>(fill[static_cast<size_t>(y * l.nx + x)]++)] =
            static_cast<int>(s);
  }
}

void UniformGrid::build_agents(const std::vector<Vec2>& centres, const std::vector<double>& radii) {
  centre_ = centres;
  radius_ = radii;
  max_radius_ = 0.0;
  Box extent{0.0, 0.0, 0.0, 0.0};
  if (!centres.empty())
    extent = Box{centres[0].x(), centres[0].y(), centres[0].x(), centres[0].y()};
  for (size_t i = 0; i < centres.size(); ++i) {
    extent.x0 = std::min(extent.x0, centres[i].x());
    extent.y0 = std::min(extent.y0, centres[i].y());
    extent.x1 = std::max(extent.x1, centres[i].x());
    extent.y1 = std::max(extent.y1, centres[i].y());
    max_radius_ = std::max(max_radius_, radii[i]);
  }
  agent_layout_ = layout(extent, cell_, centres.size());
  const Layout& l = agent_layout_;
  const size_t cells = static_cast<size_t>(l.nx) * static_cast<size_t>(l.ny);
  agent_start_.assign(cells + 1, 0);
  agent_cell_.resize(centres.size());
  for (size_t i = 0; i < centres.size(); ++i) {
    const int c = l.cy(centres[i].y()) * l.nx + l.cx(centres[i].x());
    agent_cell_[i] = c;
    ++agent_start_[static_cast<size_t>(c) + 1];
  }
  for (size_t k = 0; k < cells; ++k) agent_start_[k + 1] += agent_start_[k];
  agent_ids_.resize(centres.size());
  // Filled from the back so that each cell lists its agents in ascending order.
  std::vector<int>& end = agent_cell_;
  std::vector<int> next(agent_start_.begin() + 1, agent_start_.end());
  for (size_t i = centres.size(); i-- > 0;)
    agent_ids_[static_cast<size_t>(--next[static_cast<size_t>(end[i])])] = static_cast<int>(i);
}

Box UniformGrid::square(const Vec2& c, double half) {
  const double pad = kPad * (1.0 + std::max(std::abs(c.x()), std::abs(c.y())) + half);
  const double h = half + pad;
  return Box{c.x() - h, c.y() - h, c.x() + h, c.y() + h};
}

void UniformGrid::query(const Box& q, int self, std::vector<int>& agents,
                        std::vector<int>& statics) const {
  if (!centre_.empty()) {
    const Layout& l = agent_layout_;
    const double r = max_radius_;
    const int x0 = l.cx(q.x0 - r), x1 = l.cx(q.x1 + r);
    const int y0 = l.cy(q.y0 - r), y1 = l.cy(q.y1 + r);
    for (int y = y0; y <= y1; ++y) {
      const size_t row = static_cast<size_t>(y) * static_cast<size_t>(l.nx);
      for (int k = agent_start_[row + static_cast<size_t>(x0)];
           k < agent_start_[row + static_cast<size_t>(x1) + 1]; ++k) {
        const int i = agent_ids_[static_cast<size_t>(k)];
        if (i == self) continue;
        const Vec2& p = centre_[static_cast<size_t>(i)];
        const double ri = radius_[static_cast<size_t>(i)];
        if (p.x() + ri >= q.x0 && p.x() - ri <= q.x1 && p.y() + ri >= q.y0 && p.y() - ri <= q.y1)
          agents.push_back(i);
      }
    }
  }
  for (int s : large_)
    if (static_box_[static_cast<size_t>(s)].overlaps(q)) statics.push_back(s);
  if (static_ids_.empty()) return;
  const Layout& l = static_layout_;
  const int x0 = l.cx(q.x0), x1 = l.cx(q.x1), y0 = l.cy(q.y0), y1 = l.cy(q.y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const size_t c = static_cast<size_t>(y * l.nx + x);
      for (int k = static_start_[c]; k < static_start_[c + 1]; ++k) {
        const int s = static_ids_[static_cast<size_t>(k)];
        const Box& b = static_box_[static_cast<size_t>(s)];
        if (!b.overlaps(q)) continue;
        // Once: from the cell of the lower-left corner of the box ∩ the square.
        if (l.cx(std::max(b.x0, q.x0)) == x && l.cy(std::max(b.y0, q.y0)) == y)
          statics.push_back(s);
      }
    }
}

}  // namespace hunt::physics
