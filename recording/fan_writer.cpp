#include "recording/fan_writer.h"

#include <cmath>

#include "hunt/geometry.h"

namespace hunt {

std::vector<int> fan_centidegrees(const std::vector<double>& directions) {
  std::vector<int> out;
  out.reserve(directions.size());
  // Wrapped first (a Python evader may give any finite angle): the fan is drawn by cos and sin.
  for (double d : directions)
    out.push_back(static_cast<int>(std::lround(rad2deg(wrap_pi(d)) * 100.0)));
  return out;
}

std::vector<double> fan_radians(const std::vector<int>& centidegrees) {
  std::vector<double> out;
  out.reserve(centidegrees.size());
  for (int c : centidegrees) out.push_back(deg2rad(c / 100.0));
  return out;
}

std::string fan_text(const std::vector<int>& c) {
  std::string s;
  size_t i = 0;
  while (i < c.size()) {
    // The longest run of one spacing from i (three or more make A:D:N worth it).
    size_t j = i + 1;
    if (i + 1 < c.size()) {
      const long d = static_cast<long>(c[i + 1]) - c[i];
      while (j < c.size() && static_cast<long>(c[j]) - c[j - 1] == d) ++j;
    }
    if (!s.empty()) s += ' ';
    if (j - i >= 3) {
      s += std::to_string(c[i]) + ':' + std::to_string(c[i + 1] - c[i]) + ':' +
           std::to_string(j - i);
      i = j;
    } else {
      s += std::to_string(c[i]);
      ++i;
    }
  }
  return s;
}

FanWriter::FanWriter(std::filesystem::path file, ByteBudget* budget)
    : file_(std::move(file), "step,directions", "the evader's directions", budget) {}

void FanWriter::record(const WorldSpec&, const SimState& state, const TickRecord& tick) {
  if (!tick.evader || tick.evader->directions.empty()) return;
  line_ = std::to_string(state.tick);
  line_ += ',';
  line_ += fan_text(fan_centidegrees(tick.evader->directions));
  line_ += '\n';
  file_.append(line_);  // bounded like a trace (recording/step_csv.h)
}

void FanWriter::finish() { file_.finish(); }

void FanWriter::commit() { file_.commit(); }

}  // namespace hunt
