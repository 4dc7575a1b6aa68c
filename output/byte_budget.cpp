#include "output/byte_budget.h"

#include <cstdio>
#include <limits>

namespace hunt {

ByteBudget::ByteBudget(uint64_t limit, std::string where, std::string source)
    : limit_(limit), where_(std::move(where)), source_(std::move(source)) {}

uint64_t ByteBudget::left() const {
  const uint64_t u = used_.load();
  return u >= limit_ ? 0 : limit_ - u;
}

void ByteBudget::take(uint64_t n, const std::string& what) {
  uint64_t u = used_.load();
  do {
    if (n > limit_ || u > limit_ - n) refuse(n, what);
  } while (!used_.compare_exchange_weak(u, u + n));
}

void ByteBudget::refuse(uint64_t n, const std::string& what) const {
  throw OutputBudgetError(
      what + ": writing " + human_bytes(n) + " more would pass the " + human_bytes(limit_) +
      " the outputs in " + where_ + " may take (" + source_ + "; " + human_bytes(used_.load()) +
      " written so far); the command was stopped and the earlier outputs are kept. Free "
      "some space, raise --max-bytes, or write less (a larger --every, a smaller --size, "
      "a lower max_steps)");
}

std::string human_bytes(uint64_t b) {
  if (b == std::numeric_limits<uint64_t>::max()) return "more than 16 EiB";
  char buf[64];
  const auto n = static_cast<unsigned long long>(b);
  if (b < 1000)
    std::snprintf(buf, sizeof buf, "%llu bytes", n);
  else if (b < 1000000)
    std::snprintf(buf, sizeof buf, "%.1f kB (%llu bytes)", b / 1e3, n);
  else if (b < 1000000000)
    std::snprintf(buf, sizeof buf, "%.1f MB (%llu bytes)", b / 1e6, n);
  else
    std::snprintf(buf, sizeof buf, "%.1f GB (%llu bytes)", b / 1e9, n);
  return buf;
}

uint64_t parse_byte_size(const std::string& s) {
  const std::string bad = "--max-bytes " + s +
                          ": expected a whole number of bytes, optionally with K, M, G or T "
                          "(powers of 1024), e.g. 500M";
  size_t digits = 0;
  while (digits < s.size() && s[digits] >= '0' && s[digits] <= '9') ++digits;
  if (digits == 0 || s.size() - digits > 1) throw std::invalid_argument(bad);
  int shift = 0;
  if (digits < s.size()) {
    switch (s[digits]) {
      case 'K':
      case 'k':
        shift = 10;
        break;
      case 'M':
      case 'm':
        shift = 20;
        break;
      case 'G':
      case 'g':
        shift = 30;
        break;
      case 'T':
      case 't':
        shift = 40;
        break;
      default:
        throw std::invalid_argument(bad);
    }
  }
  uint64_t v = 0;
  for (size_t i = 0; i < digits; ++i)
    if (__builtin_mul_overflow(v, 10, &v) ||
        __builtin_add_overflow(v, static_cast<uint64_t>(s[i] - '0'), &v))
      throw std::invalid_argument("--max-bytes " + s + ": more than 2^64 - 1 bytes");
  if (shift > 0 && v > (std::numeric_limits<uint64_t>::max() >> shift))
    throw std::invalid_argument("--max-bytes " + s + ": more than 2^64 - 1 bytes");
  if ((v << shift) == 0) throw std::invalid_argument("--max-bytes " + s + ": must be more than 0");
  return v << shift;
}

}  // namespace hunt
