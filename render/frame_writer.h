// Numbered PNG frames (DIR/frame_000000.png, ...) written while a run goes: the calling thread
// draws and reads back (GL), worker threads encode and write (a bounded queue: when it is full
// the drawing thread waits, so memory stays bounded). This is the FrameSink of the
// architecture: `hunt run --frames` and `hunt render` feed it; nothing of GL is touched before
// the first write().
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "output/byte_budget.h"
#include "render/draw_list.h"
#include "render/image.h"
#include "render/png_writer.h"

namespace hunt::render {

struct FrameWriterOptions {
  std::string dir;  // created if missing
  std::string prefix = "frame_";
  int digits = 6;
  int queue = 4;    // frames read back and waiting for an encoder
  int workers = 1;  // encoding threads (≥ 1)
  PngOptions png;
  // Each PNG is charged to it before it is written (the command's output budget); a frame that
  // does not fit is not written, and the OutputBudgetError is thrown by the next write/finish.
  ByteBudget* budget = nullptr;
};

class FrameWriter {
 public:
  explicit FrameWriter(FrameWriterOptions opt);
  ~FrameWriter();  // finishes; errors are dropped (call finish() to see them)
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Renders `list` now and queues its PNG as frame `number` (the file PREFIX + `number` with
  // `digits` digits: the pipelines of runs number frames by their step). Throws the first
  // error a worker met (and RenderError from GL).
  void write(const DrawList& list, int number);
  // The same as frame number frames(): frames numbered one after another from 0.
  void write(const DrawList& list) { write(list, next_); }
  // Waits until every queued frame is on disk; rethrows the first error.
  void finish();

  int frames() const { return next_; }  // frames written so far
  uint64_t bytes() const;               // PNG bytes written so far
  std::string path_for(int index) const;
  const FrameWriterOptions& options() const { return opt_; }

 private:
  struct Job {
    int index;
    Image image;
  };
  void work();
  void rethrow();

  FrameWriterOptions opt_;
  int next_ = 0;
  std::vector<std::thread> threads_;
  mutable std::mutex mu_;
  std::condition_variable can_push_, can_pop_, idle_;
  std::deque<Job> jobs_;
  std::vector<Image> pool_;  // reusable images
  int busy_ = 0;
  bool stop_ = false;
  uint64_t bytes_ = 0;
  std::exception_ptr error_;
};

}  // namespace hunt::render
