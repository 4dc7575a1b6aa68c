// Shared helpers for end-to-end tests: run the real `hunt` binary, make temp dirs.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace hunt_test {

inline const std::string& source_dir() {
  static const std::string dir = HUNT_SOURCE_DIR;  // a reference, not a temporary: see world()
  return dir;
}
// Strings here are built with += rather than a chain of +: GCC 12 warns falsely about the
// inlined chain (-Warray-bounds on char_traits::copy, GCC bug 105651).
inline std::string world(const std::string& name) {
  std::string p = source_dir();
  p += "/worlds/";
  p += name;
  return p;
}

struct Proc {
  int status = -1;
  std::string out;  // stdout + stderr
};

// Runs a shell command line, capturing its stdout (and whatever it redirects there).
inline Proc run_command(const std::string& cmd) {
  Proc p;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return p;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) p.out.append(buf, n);
  const int st = pclose(f);
  p.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return p;
}

// Runs `hunt ARGS` through the shell, capturing both streams.
inline Proc run_hunt(const std::string& args) {
  std::string cmd = HUNT_EXE;
  cmd += " ";
  cmd += args;
  cmd += " 2>&1";
  return run_command(cmd);
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

// Starts `hunt ARGS` in the background, its output discarded, after the child has run
// `before(its pid)` (which exec keeps); returns its pid (for kill and waitpid).
template <class F>
inline pid_t spawn_hunt_after(const std::vector<std::string>& args, F before) {
  const pid_t pid = fork();
  if (pid == 0) {
    before(::getpid());
    std::string exe = HUNT_EXE;
    std::vector<std::string> copy = args;
    std::vector<char*> argv{exe.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

inline pid_t spawn_hunt(const std::vector<std::string>& args) {
  return spawn_hunt_after(args, [](pid_t) {});
}

// Lines in a file (0 when it does not exist yet).
inline size_t line_count(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  size_t n = 0;
  for (char c; in.get(c);) n += c == '\n';
  return n;
}

// Waits (up to ~20 s) until a file has at least n lines; false if it never does.
inline bool wait_for_lines(const std::filesystem::path& p, size_t n) {
  for (int i = 0; i < 4000; ++i) {
    if (line_count(p) >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "hunt-test-XXXXXX").string();
    char* d = mkdtemp(tmpl.data());
    path_ = d ? d : "";
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

}  // namespace hunt_test
