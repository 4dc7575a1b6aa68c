// A fault of the system under the outputs (a full disk, no inodes left, a quota, a read-only
// filesystem), reported as what it is: the file, what was being done, what the system said,
// and that the earlier outputs are kept. It is a UsageError (exit status 2, the same as the
// byte budget's refusal, which exists to prevent it), never an "internal error": nothing is
// wrong with hunt, and every writer leaves the earlier outputs whole when it is thrown.
#pragma once

#include <filesystem>
#include <string>

#include "hunt/errors.h"

namespace hunt {

class OutputFaultError : public UsageError {
 public:
  using UsageError::UsageError;
};

// "PATH: DOING: the disk is full (No space left on device); the earlier outputs are kept".
// ENOSPC while creating a file or directory says the filesystem may be out of inodes.
[[noreturn]] void throw_output_fault(const std::filesystem::path& path, const std::string& doing,
                                     int err);
// The words for `err` as a fault of the outputs ("the disk is full", …).
std::string output_fault_text(int err, bool creating);

}  // namespace hunt
