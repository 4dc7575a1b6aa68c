// Outputs are written to a temporary name beside the target and renamed into place, so
// an interrupted run never leaves a truncated file that looks complete, and an earlier
// result stays intact until its replacement is whole.
#pragma once

#include <cstdio>
#include <string>

namespace hunt {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return f_; }
  void write(const std::string& s);
  void write(const char* data, size_t n);
  // Flushes, syncs and renames into place. Throws std::runtime_error on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
};

// Writes a whole file atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace hunt
