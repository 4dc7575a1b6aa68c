#include "strategies/lilcs/local_prediction.h"

namespace hunt::lilcs {

Vec2 carry_point(const Vec2& p, double beta, double step) {
  return rotate(p - step * unit(beta), -beta);
}

Vec2 carry_direction(const Vec2& d, double beta) { return rotate(d, -beta); }

void LocalPrediction::observe(const Vec2& evader) {
  valid_ = true;
  point_ = evader;
  const double r = evader.norm();
  dir_ = r > 0.0 ? Vec2(evader / r) : Vec2(Vec2::UnitX());
}

void LocalPrediction::carry(double beta, double step) {
  if (!valid_) return;
  point_ = carry_point(point_, beta, step);
  dir_ = carry_direction(dir_, beta);
}

void LocalPrediction::advance(double evader_step) {
  if (valid_) point_ += evader_step * dir_;
}

}  // namespace hunt::lilcs
