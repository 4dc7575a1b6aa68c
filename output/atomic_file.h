// Outputs are written to a temporary name beside the target and renamed into place, so
// an interrupted run never leaves a truncated file that looks complete, and an earlier
// result stays intact until its replacement is whole.
//
// The file lives in an output folder held by its descriptor (output/output_dir.h): the
// temporary (output/temp_names.h) is created there with O_CREAT|O_EXCL|O_NOFOLLOW and renamed
// with renameat, and a link, directory or FIFO at the target's name is refused before anything
// is written. The temporary is removed by the destructor, and by the SIGINT/SIGTERM handler
// (output/signal_cleanup.h) while it lives.
//
// Several outputs that belong together are switched together (output/output_set.h): finish()
// each (written and synced, any failure seen), then switch them as one set.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "output/output_dir.h"
#include "output/signal_cleanup.h"

namespace hunt {

class AtomicFile {
 public:
  // NAME in DIR (which must outlive the file). Throws UsageError (exit 2) naming the target
  // when it is a link, a directory or not a regular file, OutputFaultError when the temporary
  // cannot be created.
  AtomicFile(const OutputDir& dir, std::string name);
  // PATH's folder is opened as the user named it (for a file outside any output folder).
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless it was committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return f_; }
  void write(const std::string& s);
  void write(const char* data, size_t n);
  // Flushes, syncs and closes the temporary: the contents are whole on disk, not yet in place.
  // Throws OutputFaultError (a full disk, …) naming the file.
  void finish();
  // finish() if not done yet, then renames into place. Throws UsageError / OutputFaultError.
  void commit();
  const std::string& path() const { return path_; }
  std::string temp_path() const;
  const std::string& name() const { return name_; }
  const std::string& temp_name() const { return tmp_; }
  int dir_fd() const { return dir_fd_; }
  uint64_t bytes() const { return bytes_; }  // written so far
  // The set switch moved the temporary into place itself.
  void switched() {
    committed_ = true;
    registration_ = TempRegistration();
  }

 private:
  void create();
  int dir_fd_ = -1;
  std::string path_, dir_path_, name_, tmp_;
  std::FILE* f_ = nullptr;
  bool finished_ = false, committed_ = false;
  uint64_t bytes_ = 0;
  TempRegistration registration_;
};

// Writes a whole file atomically.
void write_file_atomic(const OutputDir& dir, const std::string& name, const std::string& content);
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace hunt
