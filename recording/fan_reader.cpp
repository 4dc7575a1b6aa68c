#include "recording/fan_reader.h"

#include <charconv>
#include <limits>

#include "recording/step_csv.h"
#include "recording/fan_writer.h"
#include "recording/trace_reader.h"

namespace hunt {

namespace {

const char* const kHeader = "step,directions";
// At most this many directions a step (the largest candidate count a strategy takes).
constexpr long kMaxFan = 100000;

bool whole(const std::string& s, size_t a, size_t b, long& v) {
  if (a >= b) return false;
  const auto r = std::from_chars(s.data() + a, s.data() + b, v);
  return r.ec == std::errc() && r.ptr == s.data() + b;
}

}  // namespace

std::vector<int> parse_fan_text(const std::string& text, const std::string& where) {
  std::vector<int> out;
  size_t i = 0;
  auto bad = [&](const std::string& token, const std::string& why) {
    throw TraceError(where + "directions: '" + token + "' " + why);
  };
  while (i < text.size()) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string token = text.substr(i, j - i);
    const size_t c1 = token.find(':');
    long a = 0, d = 0, n = 1;
    if (c1 == std::string::npos) {
      if (!whole(token, 0, token.size(), a)) bad(token, "is not a whole number (of 0.01 degrees)");
    } else {
      const size_t c2 = token.find(':', c1 + 1);
      if (c2 == std::string::npos || !whole(token, 0, c1, a) || !whole(token, c1 + 1, c2, d) ||
          !whole(token, c2 + 1, token.size(), n) || n < 1)
        bad(token, "is not A:D:N (whole numbers, N at least 1)");
    }
    if (static_cast<long>(out.size()) + n > kMaxFan)
      bad(token, "makes more than " + std::to_string(kMaxFan) + " directions in a step");
    const long last = a + d * (n - 1);
    if (a < -18000 || a > 18000 || last < -18000 || last > 18000)
      bad(token, "leaves [-18000, 18000] (0.01 degrees)");
    for (long k = 0; k < n; ++k) out.push_back(static_cast<int>(a + d * k));
    i = j + 1;
  }
  return out;
}

FanReader::FanReader(const std::string& path)
    : path_(path), present_(open_step_csv(path, kHeader, "fan.csv", in_)) {}

bool FanReader::read(Row& r) {
  std::string s;
  while (std::getline(in_, s)) {
    ++line_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (s.empty()) continue;
    const std::string where = path_ + ":" + std::to_string(line_) + ": ";
    const size_t comma = s.find(',');
    if (comma == std::string::npos || s.find(',', comma + 1) != std::string::npos)
      throw TraceError(where + "expected 2 fields: " + kHeader);
    long step = 0;
    if (!whole(s, 0, comma, step) || step < 0 || step > std::numeric_limits<int>::max())
      throw TraceError(where + "step: '" + s.substr(0, comma) + "' is not a step number");
    if (step <= last_step_)
      throw TraceError(where + "step " + std::to_string(step) + " comes after step " +
                       std::to_string(last_step_));
    last_step_ = static_cast<int>(step);
    r.step = static_cast<int>(step);
    r.centidegrees = parse_fan_text(s.substr(comma + 1), where);
    return true;
  }
  return false;
}

void FanReader::fill(SceneFrame& frame) {
  frame.evader_directions.clear();
  if (!present_) return;
  for (;;) {
    if (!next_) {
      Row r;
      if (!read(r)) return;
      next_ = std::move(r);
    }
    if (next_->step > frame.step) return;
    if (next_->step == frame.step) frame.evader_directions = fan_radians(next_->centidegrees);
    next_.reset();
  }
}

}  // namespace hunt
