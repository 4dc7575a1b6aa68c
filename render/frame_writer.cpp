#include "render/frame_writer.h"

#include <cstdio>
#include <filesystem>

#include "render/gl_backend.h"

namespace hunt::render {

FrameWriter::FrameWriter(FrameWriterOptions opt) : opt_(std::move(opt)) {
  if (opt_.workers < 1) opt_.workers = 1;
  if (opt_.queue < 1) opt_.queue = 1;
  std::error_code ec;
  std::filesystem::create_directories(opt_.dir, ec);
  if (!std::filesystem::is_directory(opt_.dir))
    throw std::runtime_error("cannot create the frames directory " + opt_.dir +
                             (ec ? ": " + ec.message() : ""));
}

FrameWriter::~FrameWriter() {
  try {
    finish();
  } catch (...) {
  }
}

std::string FrameWriter::path_for(int index) const {
  char num[32];
  std::snprintf(num, sizeof num, "%0*d", opt_.digits, index);
  return (std::filesystem::path(opt_.dir) / (opt_.prefix + num + ".png")).string();
}

uint64_t FrameWriter::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}

void FrameWriter::rethrow() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void FrameWriter::write(const DrawList& list, int number) {
  Image img;
  {
    std::unique_lock<std::mutex> lock(mu_);
    rethrow();
    if (!pool_.empty()) {
      img = std::move(pool_.back());
      pool_.pop_back();
    }
  }
  GlRenderer::instance().render(list, img);
  std::unique_lock<std::mutex> lock(mu_);
  if (threads_.empty())
    for (int i = 0; i < opt_.workers; ++i) threads_.emplace_back([this] { work(); });
  can_push_.wait(lock, [&] { return static_cast<int>(jobs_.size()) < opt_.queue || error_; });
  rethrow();
  jobs_.push_back(Job{number, std::move(img)});
  ++next_;
  can_pop_.notify_one();
}

void FrameWriter::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      can_pop_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping
      job = std::move(jobs_.front());
      jobs_.pop_front();
      ++busy_;
      can_push_.notify_one();
    }
    uint64_t n = 0;
    std::exception_ptr err;
    try {
      const std::vector<uint8_t> png = encode_png(job.image, opt_.png);
      const std::string path = path_for(job.index);
      if (opt_.budget)
        opt_.budget->take(png.size(), std::filesystem::path(path).filename().string());
      write_file_replace(path, png.data(), png.size());
      n = png.size();
    } catch (...) {
      err = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu_);
    bytes_ += n;
    if (err && !error_) error_ = err;
    pool_.push_back(std::move(job.image));
    --busy_;
    idle_.notify_all();
    can_push_.notify_one();
  }
}

void FrameWriter::finish() {
  {
    std::unique_lock<std::mutex> lock(mu_);
    idle_.wait(lock, [&] { return jobs_.empty() && busy_ == 0; });
    stop_ = true;
    can_pop_.notify_all();
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
  std::lock_guard<std::mutex> lock(mu_);
  stop_ = false;
  rethrow();
}

}  // namespace hunt::render
