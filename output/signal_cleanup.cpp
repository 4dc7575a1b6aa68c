#include "output/signal_cleanup.h"
#include "output/interrupts.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <pthread.h>
#include <utility>

namespace hunt {

namespace {

// One live temporary path. `seq` is odd while the slot is being written: the handler, which
// may interrupt a registration on any thread, copies the path and uses it only if `seq` was
// the same even value before and after the copy.
struct Slot {
  std::atomic<unsigned> seq{0};
  std::atomic<int> kind{0};  // 0: free, 1: file, 2: directory
  char path[PATH_MAX];
};

constexpr int kSlots = 256;
Slot g_slots[kSlots];
std::mutex g_mutex;  // registration only; never taken by the handler
const int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Empties one level and removes the directory. Other threads (frame encoders) may still add a
// file meanwhile: a few passes, then whatever is left goes with the next run's stale sweep.
void remove_dir_in_handler(const char* path) {
  for (int pass = 0; pass < 4; ++pass) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[4096];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        // glibc's dirent64 has the layout of the kernel's getdents64 records.
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        if (std::strcmp(d->d_name, ".") == 0 || std::strcmp(d->d_name, "..") == 0) continue;
        ::unlinkat(fd, d->d_name, 0);
      }
    }
    ::close(fd);
    if (::rmdir(path) == 0) return;
  }
}

void on_signal(int sig) { end_by_signal(sig); }

}  // namespace

void end_by_signal(int sig) {
  char path[PATH_MAX];
  for (Slot& s : g_slots) {
    const unsigned before = s.seq.load(std::memory_order_acquire);
    if (before & 1u) continue;
    const int kind = s.kind.load(std::memory_order_acquire);
    if (kind == 0) continue;
    std::memcpy(path, s.path, sizeof path);
    path[PATH_MAX - 1] = '\0';
    if (s.seq.load(std::memory_order_acquire) != before) continue;
    if (kind == 1)
      ::unlink(path);
    else
      remove_dir_in_handler(path);
  }
  // End the way the signal would have ended the process (the exit status shows the signal).
  std::signal(sig, SIG_DFL);
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &s, nullptr);  // inside a handler the signal is blocked
  std::raise(sig);
  ::_exit(128 + sig);  // not reached
}

namespace {

// Installed wherever the signal still has its default action: a signal the parent told us to
// ignore (nohup) stays ignored, and a handler already there is kept.
void install_locked() {
  for (int sig : kSignals) {
    struct sigaction old {};
    ::sigaction(sig, nullptr, &old);
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int other : kSignals) sigaddset(&sa.sa_mask, other);  // one cleanup at a time
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace

TempRegistration::TempRegistration(const std::string& path, Kind kind) {
  if (path.empty() || path.size() >= PATH_MAX) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kSlots; ++i) {
    Slot& s = g_slots[i];
    if (s.kind.load(std::memory_order_relaxed) != 0) continue;
    s.seq.fetch_add(1, std::memory_order_acq_rel);  // odd: being written
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.kind.store(kind == Kind::File ? 1 : 2, std::memory_order_release);
    s.seq.fetch_add(1, std::memory_order_acq_rel);  // even: complete
    slot_ = i;
    return;
  }
}

void TempRegistration::release() {
  if (slot_ < 0) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  Slot& s = g_slots[slot_];
  s.seq.fetch_add(1, std::memory_order_acq_rel);
  s.kind.store(0, std::memory_order_release);
  s.seq.fetch_add(1, std::memory_order_acq_rel);
  slot_ = -1;
}

TempRegistration::~TempRegistration() { release(); }

void install_cleanup_handlers() {
  std::lock_guard<std::mutex> lock(g_mutex);
  install_locked();
}

TempRegistration::TempRegistration(TempRegistration&& other) noexcept
    : slot_(std::exchange(other.slot_, -1)) {}

TempRegistration& TempRegistration::operator=(TempRegistration&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = std::exchange(other.slot_, -1);
  }
  return *this;
}

}  // namespace hunt
