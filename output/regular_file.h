// Reading a file that must be a regular file: a FIFO planted where a results.csv, sweep.json,
// summary.json, trace or font is expected would block the open or the read for ever, and a
// device (/dev/zero) never ends. One check for every input hunt reads, world and sweep files
// included (io/yaml_document.cpp turns its refusal into an InputError at 1:1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace hunt {

// The cap on a file hunt wrote and reads back (results.csv of 10^7 episodes is ~2 GiB).
inline constexpr uint64_t kMaxReadBackBytes = uint64_t{4} << 30;

// Why PATH cannot be read as a regular file of at most `max_bytes` ("is a directory", "is
// not a regular file (a FIFO, device or socket)", "is N bytes, over the … limit", "cannot
// be opened (missing or unreadable)"), or nothing when it can. stat only: never opens it.
std::optional<std::string> regular_file_problem(const std::filesystem::path& path,
                                                uint64_t max_bytes);

// The whole of PATH: stat first, then open with O_NONBLOCK and fstat what was opened (a file
// swapped in between is caught too), then read at most max_bytes. On a refusal `problem` gets
// the reason (as above) and the result is empty; else `problem` is left empty.
std::string read_regular_file(const std::filesystem::path& path, uint64_t max_bytes,
                              std::string& problem);

// read_regular_file, throwing UsageError "PATH: PROBLEM, not a WHAT" on refusal.
std::string read_regular_file_or_throw(const std::filesystem::path& path, const std::string& what,
                                       uint64_t max_bytes = kMaxReadBackBytes);

// Throws the same UsageError unless PATH is a regular file (for inputs another library opens
// by name: fonts, traces).
void require_regular_file(const std::filesystem::path& path, const std::string& what,
                          uint64_t max_bytes = kMaxReadBackBytes);

}  // namespace hunt
