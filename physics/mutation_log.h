// The calls that changed a physics world since it was built, in order, so that the world
// can be rebuilt exactly. Box2D 2.4 cannot copy a world: its contacts carry warm-start
// impulses into the next step, and the shape of its broad-phase tree decides the order in
// which contacts are made and solved, so positions and velocities alone do not determine
// what the next step computes. Building the world again from its spec and replaying these
// calls does (Box2D is deterministic for one call sequence).
//
// Full chunks are immutable and shared between copies, so copying a log (a snapshot)
// costs one pointer per chunk and at most one chunk of entries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace hunt::physics {

struct Mutation {
  enum class Kind : uint8_t { Velocity, Teleport, Freeze, Step };
  Kind kind = Kind::Step;
  int agent = 0;            // Velocity, Teleport, Freeze
  double x = 0.0, y = 0.0;  // Velocity: the velocity; Teleport: the position; Step: x = dt
};

class MutationLog {
 public:
  void push(const Mutation& m) {
    tail_.push_back(m);
    if (tail_.size() == kChunk) {
      full_.push_back(std::make_shared<const std::vector<Mutation>>(std::move(tail_)));
      tail_ = {};
    }
  }
  std::size_t size() const { return full_.size() * kChunk + tail_.size(); }
  // f(const Mutation&) for every entry, oldest first.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& chunk : full_)
      for (const Mutation& m : *chunk) f(m);
    for (const Mutation& m : tail_) f(m);
  }

 private:
  static constexpr std::size_t kChunk = 4096;
  std::vector<std::shared_ptr<const std::vector<Mutation>>> full_;
  std::vector<Mutation> tail_;
};

}  // namespace hunt::physics
