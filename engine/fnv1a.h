// FNV-1a over bytes (not words): the same 64-bit value on every machine, whatever its byte
// order. What identifies a sweep (experiments/sweep_identity.h) and a plugin's file
// (include/hunt/plugin_loader.h): a change detector, not a cryptographic hash.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace hunt {

class Fnv1a {
 public:
  void bytes(std::string_view s) {
    for (const unsigned char c : s) {
      h_ ^= c;
      h_ *= 0x100000001b3ULL;
    }
  }
  // Length-prefixed, so that "ab" + "c" and "a" + "bc" differ.
  void field(std::string_view s) {
    bytes(std::to_string(s.size()) + ":");
    bytes(s);
  }
  uint64_t value() const { return h_; }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  uint64_t h_ = 0xcbf29ce484222325ULL;  // the offset basis
};

}  // namespace hunt
