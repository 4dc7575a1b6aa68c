// What the fuzz targets share: the shipped files they start from, and the one way a target
// treats an input the project rejects. An InputError (or a TraceError for traces) is the
// expected answer to bad input; everything else that escapes a target — another exception
// type, an abort, a sanitizer report, a hang — is a finding that libFuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <algorithm>
#include <cstdlib>
#include <unistd.h>

namespace hunt_fuzz {

// The source tree, compiled in (fuzz/CMakeLists.txt), so targets find worlds/ and sweeps/
// whatever their working directory.
inline std::string source_dir() { return HUNT_SOURCE_DIR; }

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ShippedFile {
  std::string path, text;
};

// worlds/*.yaml in name order (stable across machines, so a crash input replays the same).
inline const std::vector<ShippedFile>& shipped_worlds() {
  static const std::vector<ShippedFile> worlds = [] {
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(source_dir() + "/worlds"))
      if (e.path().extension() == ".yaml") paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    std::vector<ShippedFile> out;
    for (const auto& p : paths) out.push_back({p.string(), slurp(p)});
    return out;
  }();
  return worlds;
}

// A scratch directory for the targets that must hand a path to the code under test, one per
// process (libFuzzer's -fork runs several), removed at exit: under $HUNT_FUZZ_SCRATCH
// (scripts/fuzz.sh makes one and removes it with whatever a crashed process left), else on
// tmpfs when there is one.
inline std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* env = std::getenv("HUNT_FUZZ_SCRATCH");
    std::filesystem::path base = env && *env ? std::filesystem::path(env)
                                 : std::filesystem::is_directory("/dev/shm")
                                     ? std::filesystem::path("/dev/shm")
                                     : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("hunt-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  static const bool cleanup = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return true;
  }();
  (void)cleanup;
  return dir;
}

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace hunt_fuzz
