// A fixed set of threads that runs one function over an index range together with the calling
// thread (hunt.VectorEnv's threads), each thread the same contiguous block every time. Which
// thread runs which index does not matter to the callers: each index is independent, so
// results never depend on the thread count. A pool
// inherited through fork() has no threads in the child; it notices and starts new ones.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <sys/types.h>

namespace hunt::python {

class WorkerPool {
 public:
  // `threads` in all, the caller included (>= 1).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  // f(i) for every i in [0, n), spread over the threads; returns when all are done and
  // rethrows the exception of the smallest i that threw (every other i still runs).
  void run(int n, const std::function<void(int)>& f);

 private:
  struct Shared;
  void start();
  void work(Shared& s, int part);

  int threads_;
  pid_t pid_ = 0;
  Shared* shared_ = nullptr;
};

}  // namespace hunt::python
