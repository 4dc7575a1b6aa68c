#include "recording/trace_budget.h"

#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>

#include "output/byte_budget.h"
#include "hunt/errors.h"
#include "hunt/sensing.h"

namespace hunt {

namespace {

uint64_t sat_mul(uint64_t a, uint64_t b) {
  uint64_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? std::numeric_limits<uint64_t>::max() : r;
}
uint64_t sat_add(uint64_t a, uint64_t b) {
  uint64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? std::numeric_limits<uint64_t>::max() : r;
}

}  // namespace

TraceBound trace_size_bound(const WorldSpec& spec, size_t team_columns, size_t evader_columns,
                            bool sensors) {
  // The widest text of each column (engine/number_format.h): shortest round-trip doubles are at
  // most 24 characters ("-2.2250738585072014e-308"), floats 15, twelve-digit doubles 19.
  constexpr uint64_t kDouble = 24, kFloat = 15, kDouble12 = 19, kInt = 11;
  const uint64_t step = std::to_string(std::max(0, spec.max_steps)).size();
  uint64_t row = step + kDouble + kInt + 6 /*evader*/ + 2 * kFloat + kDouble12 + kMaxStateChars +
                 kInt /*leader*/ + 2 * kDouble12 + 1 /*failed*/;
  const uint64_t extra = team_columns + evader_columns + (sensors ? kSectors : 0);
  row += extra * kDouble;
  row += 12 + extra;  // 11 + extra commas and the line end
  TraceBound b;
  const uint64_t agents = spec.robots.size() + 1;
  b.rows = sat_mul(static_cast<uint64_t>(std::max(0, spec.max_steps)) + 1, agents);
  b.bytes = sat_add(sat_mul(b.rows, row), 200 + extra * 32);  // the header
  return b;
}

uint64_t free_bytes(const std::string& dir) {
  // A directory not made yet is on the filesystem of its nearest existing parent.
  std::filesystem::path p = std::filesystem::absolute(dir.empty() ? "." : dir).lexically_normal();
  std::error_code ec;
  while (!std::filesystem::exists(p, ec) && p.has_parent_path() && p != p.parent_path())
    p = p.parent_path();
  struct statvfs v {};
  if (::statvfs(p.c_str(), &v) != 0)
    throw UsageError(
        dir + ": cannot read the free space of this output directory: " + std::strerror(errno));
  return sat_mul(v.f_bavail, v.f_frsize);
}

uint64_t check_trace_fits(const TraceBound& bound, uint64_t free, const std::string& dir,
                          uint64_t cap, bool free_is_max_bytes) {
  const std::string what = "trace.csv of this run could take up to " + human_bytes(bound.bytes) +
                           " (" + std::to_string(bound.rows) +
                           " rows: max_steps + 1 steps × agents)";
  if (bound.bytes > cap)
    throw UsageError(
        what + ", more than the " + human_bytes(cap) +
        " a run's trace may take; lower max_steps (or use `hunt batch`, which writes no trace)");
  if (bound.bytes > free)
    throw UsageError(what + ", more than the " + human_bytes(free) +
                     (free_is_max_bytes ? " --max-bytes allows" : " free in " + dir) + "; " +
                     (free_is_max_bytes ? "raise --max-bytes" : "free some space") +
                     ", lower max_steps or choose another --out");
  return std::min(cap, free);
}

ByteBudget output_budget(const std::string& dir, std::optional<uint64_t> max_bytes) {
  const uint64_t free = free_bytes(dir);
  if (max_bytes && *max_bytes < free)
    return ByteBudget(*max_bytes, dir, "--max-bytes " + std::to_string(*max_bytes));
  return ByteBudget(free, dir, "its free space when the command began");
}

}  // namespace hunt
