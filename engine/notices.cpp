#include "hunt/notices.h"

#include <iostream>
#include <mutex>
#include <set>
#include <utility>

namespace hunt {

namespace {

struct Notices {
  std::mutex mutex;
  std::set<std::string> given;
  NoticeHandler handler;
};

Notices& notices() {
  static Notices n;
  return n;
}

}  // namespace

void notice(const std::string& text) {
  Notices& n = notices();
  NoticeHandler handler;
  {
    const std::lock_guard<std::mutex> lock(n.mutex);
    if (!n.given.insert(text).second) return;
    handler = n.handler;
  }
  if (handler)
    handler(text);
  else
    std::cerr << "hunt: note: " << text << "\n";
}

NoticeHandler set_notice_handler(NoticeHandler handler) {
  Notices& n = notices();
  const std::lock_guard<std::mutex> lock(n.mutex);
  return std::exchange(n.handler, std::move(handler));
}

void forget_notices() {
  Notices& n = notices();
  const std::lock_guard<std::mutex> lock(n.mutex);
  n.given.clear();
}

}  // namespace hunt
