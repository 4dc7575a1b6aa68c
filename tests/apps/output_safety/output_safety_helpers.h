// What the output-safety tests share: the arena world, a run that goes on until signalled,
// snapshots of a directory's files and temporaries, an earlier complete run, a fake ffmpeg.
#pragma once

#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "test_helpers.h"

namespace hunt_test {

namespace fs = std::filesystem;

inline const std::string kArena = world("greedy_arena.yaml");
// Robots that barely move: the episode runs to max_steps, long enough to be signalled mid-run.
inline const std::vector<std::string> kLong = {"--set", "max_steps=1000000", "--set",
                                               "robot_defaults.max_step=0.000001"};

// Every regular file under `dir` (relative path → contents).
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".hunt.lock")
      m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

// Names in `dir` (not recursive) that are temporaries or staging directories.
inline std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp.") != std::string::npos || n.find(".staging.") != std::string::npos)
      v.push_back(n);
  }
  return v;
}

inline bool has_trace_temp(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".trace.csv.tmp", 0) == 0) return true;
  return false;
}

// Waits (bounded: never a timing assertion, only a stop for a process that never gets there)
// until `ready()` or the child ended.
template <class F>
inline bool wait_until(pid_t pid, F ready) {
  for (int i = 0; i < 6000; ++i) {
    if (ready()) return true;
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) return ready();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

inline int wait_status(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return st;
}

// `hunt ARGS` in a child that first runs `before(pid)` (with its own pid, which exec keeps)
// Returns the exit status (-1 unless it exited).
template <class F>
inline int run_hunt_in_child(const std::vector<std::string>& args, F before) {
  const int st = wait_status(spawn_hunt_after(args, before));
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// An earlier run's complete output set in DIR (a different seed from what the tests run next).
inline void earlier_run(const fs::path& dir, const std::string& extra = "") {
  const Proc p = run_hunt("run " + kArena + " --out " + q(dir) +
                          " --seed 1 --set max_steps=300 -q --reproducible " + extra);
  ASSERT_EQ(p.status, 0) << p.out;
}

// The same, with frames drawn afterwards by `hunt render --every 100`.
inline void earlier_rendered_run(const fs::path& dir) {
  earlier_run(dir);
  ASSERT_EQ(run_hunt("render " + q(dir) + " --every 100 -q").status, 0);
}

// A directory with an `ffmpeg` running `script` (sh), for PATH.
inline fs::path fake_ffmpeg(const TempDir& d, const std::string& script) {
  const fs::path bin = d / "bin";
  fs::create_directories(bin);
  spit(bin / "ffmpeg", "#!/bin/sh\n" + script);
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  return bin;
}

// A directory with an `ffmpeg` that fails, for PATH: a failure after every other output is made.
inline fs::path failing_ffmpeg(const TempDir& d) {
  return fake_ffmpeg(d, "echo 'ffmpeg: simulated failure' >&2\nexit 1\n");
}

}  // namespace hunt_test
