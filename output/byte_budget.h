// The bytes the outputs of one command may still take, shared by everything that writes them
// (trace.csv, frames, the video, the summary and world; with `hunt batch --traces`, every
// episode's). The limit is the output directory's free space when the command starts, or
// --max-bytes when it is lower (a quota the filesystem does not report). A write that would
// pass it is refused before it happens: the command stops with OutputBudgetError (exit 2) and
// the earlier outputs stay as they were, instead of a full disk half way through replacing
// them. Writers on several threads charge it (the frame encoders, batch workers).
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace hunt {

class OutputBudgetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteBudget {
 public:
  // `where`: the output directory, for the message; `source`: how the limit was chosen.
  ByteBudget(uint64_t limit, std::string where, std::string source);
  // Moved only before anyone charges it (returned by recording/trace_budget.h's output_budget).
  ByteBudget(ByteBudget&& o) noexcept
      : used_(o.used_.load()), limit_(o.limit_), where_(o.where_), source_(o.source_) {}
  // Charges `n` bytes of `what` (a file name), or throws OutputBudgetError naming the limit and
  // what was already written, charging nothing.
  void take(uint64_t n, const std::string& what);
  // The same refusal, for a writer that found out afterwards (ffmpeg at its -fs limit).
  [[noreturn]] void refuse(uint64_t n, const std::string& what) const;
  uint64_t used() const { return used_.load(); }
  uint64_t limit() const { return limit_; }
  uint64_t left() const;

 private:
  std::atomic<uint64_t> used_{0};
  const uint64_t limit_;
  const std::string where_, source_;
};

// "12.3 MB (12345678 bytes)": byte counts as messages show them.
std::string human_bytes(uint64_t b);
// --max-bytes SIZE: a whole number of bytes, or with a suffix K, M, G or T (powers of 1024).
// Throws std::invalid_argument naming what is wrong; never wraps.
uint64_t parse_byte_size(const std::string& s);

}  // namespace hunt
