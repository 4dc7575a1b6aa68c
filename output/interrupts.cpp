#include "output/interrupts.h"

#include <stdexcept>

namespace hunt {

namespace {

std::atomic<StopFlags*> g_flags{nullptr};

extern "C" void set_stop_flags(int sig) {
  StopFlags* f = g_flags.load();
  if (!f) return;
  if (sig == SIGTERM && !f->polled.load()) end_by_signal(sig);
  if (sig == SIGTERM || f->interrupted.load()) f->abandon.store(true);
  f->interrupted.store(true);
}

}  // namespace

StopSignalScope::StopSignalScope(StopFlags& flags) {
  StopFlags* none = nullptr;
  if (!g_flags.compare_exchange_strong(none, &flags))
    throw std::logic_error("StopSignalScope: another scope is active");
  struct sigaction sa {};
  sa.sa_handler = set_stop_flags;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &old_int_);
  ::sigaction(SIGTERM, &sa, &old_term_);
}

StopSignalScope::~StopSignalScope() {
  if (keep_) return;  // the handlers keep reading the flags, which outlive the process' work
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  g_flags.store(nullptr);
}

}  // namespace hunt
