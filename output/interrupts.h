// Signals belong to the program, not to the library: no library call installs a handler. A
// long command reads StopFlags; whoever owns the process decides what sets them.
//
// - The command line (apps/cli.cpp) calls install_cleanup_handlers() once: SIGINT, SIGTERM and
//   SIGHUP then remove the live temporary outputs (output/signal_cleanup.h) and end the process
//   by that signal. `hunt batch` puts a StopSignalScope over that for its duration.
// - Python's hunt.batch holds a StopSignalScope while it runs and restores what was there.
#pragma once

#include <atomic>
#include <csignal>

namespace hunt {

// What the signals asked of a batch so far: a first SIGINT stops handing out episodes and lets
// the running ones finish (interrupted); a second one, or SIGTERM (a scheduler's or `kill`'s
// "stop now"), abandons the running ones at their next tick too (abandon). Lock-free atomics,
// so a signal handler may set them.
struct StopFlags {
  std::atomic<bool> interrupted{false};
  std::atomic<bool> abandon{false};
  // Set only while the holder's work reads these flags (a batch checking its grid points or
  // running its episodes). At any other moment (reading a results.csv back, an aggregate, a
  // figure's drawing) a SIGTERM ends the process at once, its temporaries removed, instead of
  // waiting for a check that may never come: a busy or spinning command honours SIGTERM.
  std::atomic<bool> polled{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
};

// While it lives, SIGINT and SIGTERM set `flags` as StopFlags says instead of their earlier
// disposition, which the destructor puts back (unless keep()). One scope at a time per process.
// While it lives, `flags.polled` is set: the work it spans reads the flags often. Nests.
class PolledScope {
 public:
  explicit PolledScope(StopFlags* flags) : flags_(flags) {
    if (flags_) was_ = flags_->polled.exchange(true);
  }
  ~PolledScope() {
    if (flags_) flags_->polled.store(was_);
  }
  PolledScope(const PolledScope&) = delete;
  PolledScope& operator=(const PolledScope&) = delete;

 private:
  StopFlags* flags_;
  bool was_ = false;
};

class StopSignalScope {
 public:
  explicit StopSignalScope(StopFlags& flags);
  ~StopSignalScope();
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;
  // Leave the flags' handlers in place after the scope: a program about to exit after an
  // interruption (a further Ctrl-C on the way out must not kill it half way through its last
  // writes).
  void keep() { keep_ = true; }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
  bool keep_ = false;
};

// SIGINT, SIGTERM and SIGHUP, wherever they still have their default action (a signal the
// parent told us to ignore, nohup, stays ignored): remove the live temporaries, then end the
// process by the signal (its exit status shows it). For a program's main; idempotent.
void install_cleanup_handlers();
// What those handlers do: remove the live temporaries, then end the process by `sig`.
// Async-signal-safe.
[[noreturn]] void end_by_signal(int sig);

}  // namespace hunt
