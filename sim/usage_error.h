// A bad option or an unusable output location (exit status 2). In the library layer because
// writing outputs (sim/atomic_file.h, sim/output_lock.h, write_run) refuses with it too.
#pragma once

#include <stdexcept>

namespace hunt {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hunt
