#include "recording/shapes_reader.h"

#include "recording/step_csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "recording/csv_text.h"
#include "recording/trace_reader.h"

namespace hunt {

namespace {

const char* const kHeader = "step,shape,x,y,radius,x2,y2,label";

}  // namespace

ShapesReader::ShapesReader(const std::string& path)
    : path_(path), present_(open_step_csv(path, kHeader, "shapes.csv", in_)) {}

bool ShapesReader::read(Row& r) {
  std::string s;
  while (std::getline(in_, s)) {
    ++line_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (s.empty()) continue;
    const std::string where = path_ + ":" + std::to_string(line_) + ": ";
    // An odd number of quotes: a quoted label left open.
    const std::vector<std::string> f = csv_split(s);
    if (std::count(s.begin(), s.end(), '"') % 2 != 0 || f.size() != 8)
      throw TraceError(where + "expected 8 fields: " + kHeader);
    auto number = [&](const std::string& text, const char* column) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw TraceError(where + column + ": '" + text + "' is not a finite number");
      return v;
    };
    const double step = number(f[0], "step");
    if (step != std::floor(step) || step < 0 || step > std::numeric_limits<int>::max())
      throw TraceError(where + "step: '" + f[0] + "' is not a step number");
    r.step = static_cast<int>(step);
    if (r.step < last_step_)
      throw TraceError(where + "step " + f[0] + " comes after step " + std::to_string(last_step_));
    last_step_ = r.step;
    r.a = Vec2(number(f[2], "x"), number(f[3], "y"));
    if (f[1] == "circle") {
      r.circle = true;
      r.radius = number(f[4], "radius");
      if (r.radius < 0) throw TraceError(where + "radius: '" + f[4] + "' is negative");
      if (!f[5].empty() || !f[6].empty()) throw TraceError(where + "a circle leaves x2, y2 empty");
    } else if (f[1] == "line") {
      r.circle = false;
      if (!f[4].empty()) throw TraceError(where + "a line leaves radius empty");
      r.b = Vec2(number(f[5], "x2"), number(f[6], "y2"));
    } else {
      throw TraceError(where + "shape: '" + f[1] + "' (expected circle or line)");
    }
    r.label = f[7];
    return true;
  }
  return false;
}

void ShapesReader::fill(SceneFrame& frame) {
  frame.circles.clear();
  frame.lines.clear();
  if (!present_) return;
  for (;;) {
    if (!next_) {
      Row r;
      if (!read(r)) return;
      next_ = std::move(r);
    }
    if (next_->step > frame.step) return;
    if (next_->step == frame.step) {
      if (next_->circle)
        frame.circles.push_back({next_->a, next_->radius, next_->label});
      else
        frame.lines.push_back({next_->a, next_->b, next_->label});
    }
    next_.reset();
  }
}

}  // namespace hunt
