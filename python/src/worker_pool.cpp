#include "python/src/worker_pool.h"

#include <algorithm>

#include <unistd.h>

namespace hunt::python {

struct WorkerPool::Shared {
  std::mutex mutex;
  std::condition_variable wake, finished;
  uint64_t generation = 0;  // one per run()
  bool stopping = false;
  int busy = 0;  // workers still in the current run
  int n = 0;
  const std::function<void(int)>* f = nullptr;
  std::exception_ptr error;  // the one of the smallest index, so the same whatever the timing
  int error_at = 0;
  std::vector<std::thread> workers;

  int parts = 1;
  // Part p of the range: a contiguous block, the same one each run, so an index's data stays
  // in the cache of the core that worked on it last time.
  void run_part(int p) {
    const int lo = static_cast<int>(static_cast<int64_t>(n) * p / parts);
    const int hi = static_cast<int>(static_cast<int64_t>(n) * (p + 1) / parts);
    for (int i = lo; i < hi; ++i) {
      try {
        (*f)(i);
      } catch (...) {
        failed(i, std::current_exception());
      }
    }
  }

  void failed(int i, std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error || i < error_at) {
      error = std::move(e);
      error_at = i;
    }
  }
};

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) { start(); }

void WorkerPool::start() {
  pid_ = getpid();
  shared_ = new Shared;
  shared_->parts = threads_;
  for (int t = 1; t < threads_; ++t)
    shared_->workers.emplace_back([this, s = shared_, t] { work(*s, t); });
}

WorkerPool::~WorkerPool() {
  // In a forked child the threads do not exist: their handles are left alone (and leak).
  if (getpid() != pid_) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->stopping = true;
  }
  shared_->wake.notify_all();
  for (auto& w : shared_->workers) w.join();
  delete shared_;
}

void WorkerPool::work(Shared& s, int part) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(s.mutex);
      s.wake.wait(lock, [&] { return s.stopping || s.generation != seen; });
      if (s.stopping) return;
      seen = s.generation;
    }
    s.run_part(part);
    std::lock_guard<std::mutex> lock(s.mutex);
    if (--s.busy == 0) s.finished.notify_one();
  }
}

void WorkerPool::run(int n, const std::function<void(int)>& f) {
  if (getpid() != pid_) start();  // forked: the old threads (and their state) stay behind
  Shared& s = *shared_;
  if (threads_ == 1 || n <= 1) {
    std::exception_ptr first;
    for (int i = 0; i < n; ++i) {
      try {
        f(i);
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.n = n;
    s.f = &f;
    s.error = nullptr;
    s.busy = static_cast<int>(s.workers.size());
    ++s.generation;
  }
  s.wake.notify_all();
  s.run_part(0);
  std::unique_lock<std::mutex> lock(s.mutex);
  s.finished.wait(lock, [&] { return s.busy == 0; });
  if (s.error) std::rethrow_exception(s.error);
}

}  // namespace hunt::python
