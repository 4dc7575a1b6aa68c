// A Python object held by a C++ strategy that a batch's worker threads make, call, copy and
// destroy without the GIL: copying and dropping the reference take the GIL themselves.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

namespace hunt::python {

class PyRef {
 public:
  PyRef() = default;
  explicit PyRef(pybind11::object o) : obj_(std::make_unique<pybind11::object>(std::move(o))) {}
  PyRef(const PyRef& other) {
    pybind11::gil_scoped_acquire gil;
    if (other.obj_) obj_ = std::make_unique<pybind11::object>(*other.obj_);
  }
  PyRef(PyRef&&) noexcept = default;
  PyRef& operator=(const PyRef&) = delete;
  PyRef& operator=(PyRef&& other) {
    if (this != &other) {
      release();
      obj_ = std::move(other.obj_);
    }
    return *this;
  }
  ~PyRef() { release(); }
  // Call with the GIL held.
  const pybind11::object& get() const { return *obj_; }

 private:
  void release() {
    if (!obj_) return;
    pybind11::gil_scoped_acquire gil;
    obj_.reset();
  }

  std::unique_ptr<pybind11::object> obj_;
};

}  // namespace hunt::python
