// A sorted, disjoint list of turn-angle intervals held in place: eq. 7's ∩ over nine
// sectors runs every tick for every agent, so it must not allocate.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>

namespace hunt {

// A closed interval of turn angles [lo, hi] (radians).
struct Interval {
  double lo, hi;
};

class IntervalSet {
 public:
  // Ω starts as one interval and each sector's θ(t) (at most two intervals) adds at most
  // one to an intersection: nine sectors give at most ten.
  static constexpr std::size_t kCapacity = 16;

  void clear() { n_ = 0; }
  void push_back(const Interval& iv) {
    if (n_ == kCapacity) throw std::logic_error("IntervalSet full");
    v_[n_++] = iv;
  }
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  const Interval& operator[](std::size_t i) const { return v_[i]; }
  const Interval* begin() const { return v_.data(); }
  const Interval* end() const { return v_.data() + n_; }

 private:
  std::array<Interval, kCapacity> v_{};
  std::size_t n_ = 0;
};

}  // namespace hunt
