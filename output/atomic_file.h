// Outputs are written to a temporary name beside the target and renamed into place, so
// an interrupted run never leaves a truncated file that looks complete, and an earlier
// result stays intact until its replacement is whole.
//
// The temporary (output/temp_names.h) is created with mkostemp: O_CREAT|O_EXCL, a random name,
// never a planted symlink followed. It is removed by the destructor, and by the SIGINT/SIGTERM
// handler (output/signal_cleanup.h) while it lives.
//
// Several outputs that belong together are switched together: finish() each (written and
// synced, any failure seen), then commit() each (only renames are left).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "output/signal_cleanup.h"

namespace hunt {

class AtomicFile {
 public:
  // Throws UsageError (exit 2) naming the directory when the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return f_; }
  void write(const std::string& s);
  void write(const char* data, size_t n);
  // Flushes, syncs and closes the temporary: the contents are whole on disk, not yet in place.
  // Throws std::runtime_error on failure.
  void finish();
  // finish() if not done yet, then renames into place. Throws std::runtime_error on failure.
  void commit();
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return tmp_; }
  uint64_t bytes() const { return bytes_; }  // written so far

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool finished_ = false, committed_ = false;
  uint64_t bytes_ = 0;
  TempRegistration registration_;
};

// Writes a whole file atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace hunt
