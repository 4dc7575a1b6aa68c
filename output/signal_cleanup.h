// Temporary outputs that are live right now (a trace being written, a frames staging
// directory), removed by the SIGINT, SIGTERM and SIGHUP handlers of install_cleanup_handlers()
// (output/interrupts.h: a program installs them, the library never does) before the process ends
// with that signal: an interrupted `hunt` run leaves no hidden file behind. A SIGKILLed run cannot
// clean up; the next run into that directory does (output/temp_names.h).
//
// The handler only calls async-signal-safe functions (unlink, and for a directory open,
// getdents64, unlinkat, rmdir) on paths copied into fixed slots when they were registered.
#pragma once

#include <string>

namespace hunt {

class TempRegistration {
 public:
  enum class Kind { File, Directory };  // a directory is emptied (one level) and removed

  TempRegistration() = default;
  // Registers `path`. A path longer than PATH_MAX or a
  // full registry is not registered: the stale-temp sweep of the next run still removes it.
  explicit TempRegistration(const std::string& path, Kind kind = Kind::File);
  ~TempRegistration();  // unregisters; never removes anything
  TempRegistration(TempRegistration&& other) noexcept;
  TempRegistration& operator=(TempRegistration&& other) noexcept;
  TempRegistration(const TempRegistration&) = delete;
  TempRegistration& operator=(const TempRegistration&) = delete;

  bool registered() const { return slot_ >= 0; }

 private:
  void release();
  int slot_ = -1;
};

}  // namespace hunt
