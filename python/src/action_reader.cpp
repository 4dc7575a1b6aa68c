#include "python/src/action_reader.h"

#include <pybind11/numpy.h>

#include <cstdint>
#include <cstring>

namespace py = pybind11;

namespace hunt::python {

namespace {

// One element of a real-typed numpy buffer as a double.
template <class T>
double load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

bool read_element(char kind, py::ssize_t size, const char* p, double& out) {
  if (kind == 'f') {
    if (size == 8) return out = load<double>(p), true;
    if (size == 4) return out = load<float>(p), true;
    return false;  // float16, long double: not a dtype of an action space
  }
  if (kind == 'i') {
    switch (size) {
      case 1:
        return out = load<int8_t>(p), true;
      case 2:
        return out = load<int16_t>(p), true;
      case 4:
        return out = load<int32_t>(p), true;
      case 8:
        return out = load<int64_t>(p), true;
    }
  }
  if (kind == 'u') {
    switch (size) {
      case 1:
        return out = load<uint8_t>(p), true;
      case 2:
        return out = load<uint16_t>(p), true;
      case 4:
        return out = load<uint32_t>(p), true;
      case 8:
        return out = load<uint64_t>(p), true;
    }
  }
  return false;
}

// A Python number that is real and not a bool (nor a string, which PyNumber_Check refuses).
bool read_number(py::handle x, double& out, std::string& why) {
  PyObject* o = x.ptr();
  if (PyBool_Check(o) || !PyNumber_Check(o) || PyComplex_Check(o)) {
    why = std::string("expected real numbers, got ") + Py_TYPE(o)->tp_name;
    return false;
  }
  if (py::isinstance<py::array>(x)) {
    why = "expected two numbers, got a nested array";
    return false;
  }
  out = PyFloat_AsDouble(o);
  if (out == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    why = std::string("expected real numbers, got ") + Py_TYPE(o)->tp_name;
    return false;
  }
  return true;
}

}  // namespace

bool read_action(py::handle value, double out[2], std::string& why) {
  if (py::isinstance<py::array>(value)) {
    const auto a = py::reinterpret_borrow<py::array>(value);
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
      why = "expected a real dtype, got " + std::string(py::str(a.dtype()));
      return false;
    }
    if (a.ndim() != 1 || a.shape(0) != 2) {
      std::string shape;
      for (py::ssize_t d = 0; d < a.ndim(); ++d)
        shape += (d ? ", " : "") + std::to_string(a.shape(d));
      why = "expected shape (2,), got (" + shape + (a.ndim() == 1 ? ",)" : ")");
      return false;
    }
    const char* base = static_cast<const char*>(a.data());
    for (int k = 0; k < 2; ++k)
      if (!read_element(kind, a.itemsize(), base + k * a.strides(0), out[k])) {
        why = "expected a real dtype, got " + std::string(py::str(a.dtype()));
        return false;
      }
    return true;
  }
  if (PyTuple_Check(value.ptr()) || PyList_Check(value.ptr())) {
    const auto seq = py::reinterpret_borrow<py::sequence>(value);
    if (seq.size() != 2) {
      why = "expected two numbers, got " + std::to_string(seq.size());
      return false;
    }
    return read_number(seq[0], out[0], why) && read_number(seq[1], out[1], why);
  }
  why = std::string("expected an array of shape (2,) or two numbers, got ") +
        Py_TYPE(value.ptr())->tp_name;
  return false;
}

}  // namespace hunt::python
