// How large trace.csv can grow, known before a run starts: one row per agent per step, each
// row at most as wide as its columns' longest text. A run whose bound does not fit in the
// output directory's free space, or exceeds kMaxTraceBytes, is refused (exit 2) before
// anything is written, instead of filling the disk with a hidden temporary file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "output/byte_budget.h"
#include "hunt/world_spec.h"

namespace hunt {

// The largest trace.csv `hunt run` writes: 4 GiB (of the bound below; a real trace is about half
// its bound). Lower max_steps, or run the episodes with `hunt batch`, which keeps no trace.
constexpr uint64_t kMaxTraceBytes = uint64_t{4} << 30;
// The longest strategy state name the bound allows for; a longer one is counted as it is written.
constexpr int kMaxStateChars = 32;

struct TraceBound {
  uint64_t rows = 0;   // (max_steps + 1) × agents
  uint64_t bytes = 0;  // header and rows, each row at its widest (saturates at UINT64_MAX)
};

TraceBound trace_size_bound(const WorldSpec& spec, size_t team_columns, size_t evader_columns,
                            bool sensors);
// The bytes an unprivileged writer may still use on the filesystem of `dir` (statvfs; of its
// nearest existing parent while `dir` does not exist yet).
uint64_t free_bytes(const std::string& dir);
// The bytes the trace may take: the smaller of the free space and the cap. Throws UsageError,
// naming the bound, the free space and the cap, unless `bound` fits in it.
// `free_is_max_bytes`: `free` is --max-bytes, lower than the free space (for the message).
uint64_t check_trace_fits(const TraceBound& bound, uint64_t free, const std::string& dir,
                          uint64_t cap = kMaxTraceBytes, bool free_is_max_bytes = false);
// The budget all outputs of one command in `dir` share (output/byte_budget.h): the free space of
// `dir` now, or `max_bytes` (--max-bytes) when that is lower.
ByteBudget output_budget(const std::string& dir, std::optional<uint64_t> max_bytes);

}  // namespace hunt
