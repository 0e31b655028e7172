#include "convert.hpp"

#include <cstring>

namespace quadsmc::python {

namespace {
// One number of a buffer of the given struct format character, or false for another format.
bool buffer_number(const char* format, const char* item, double& out) {
  const char code = format == nullptr ? 'B' : format[format[0] == '<' || format[0] == '=' || format[0] == '@' ? 1 : 0];
  switch (code) {
    case 'd': {
      double v;
      std::memcpy(&v, item, sizeof v);
      out = v;
      return true;
    }
    case 'f': {
      float v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'l': {
      long v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'q': {
      long long v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'i': {
      int v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'L': {
      unsigned long v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'Q': {
      unsigned long long v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    case 'I': {
      unsigned v;
      std::memcpy(&v, item, sizeof v);
      out = double(v);
      return true;
    }
    default: return false;
  }
}

std::string shape_text(const Py_buffer& view) {
  std::string s = "(";
  for (int i = 0; i < view.ndim; ++i) s += (i ? ", " : "") + std::to_string(view.shape[i]);
  return s + (view.ndim == 1 ? ",)" : ")");
}
}  // namespace

void read_numbers(nb::handle obj, const char* name, double* out, Py_ssize_t n) {
  PyObject* o = obj.ptr();
  // the message's text is built only when it is raised: this runs on every update
  const auto expected = [&] { return std::string(name) + ": expected " + std::to_string(n) + " numbers"; };
  if (PyObject_CheckBuffer(o)) {
    Py_buffer view;
    if (PyObject_GetBuffer(o, &view, PyBUF_RECORDS_RO) == 0) {
      const bool fits = view.ndim == 1 && view.shape[0] == n;
      bool read = fits;
      for (Py_ssize_t i = 0; read && i < n; ++i) {
        read = buffer_number(view.format, static_cast<const char*>(view.buf) + i * view.strides[0], out[i]);
      }
      if (read) {
        PyBuffer_Release(&view);
        return;
      }
      const std::string shape = view.ndim == 0 ? "()" : shape_text(view);
      const std::string format = view.format == nullptr ? "B" : view.format;
      PyBuffer_Release(&view);
      if (!fits)
        throw nb::value_error((expected() + " (shape (" + std::to_string(n) + ",)), got shape " + shape).c_str());
      throw nb::type_error(
          (expected() + ", got an array of format '" + format + "' (real numbers: float64, float32 or int)").c_str());
    }
    PyErr_Clear();
  }
  if (PyUnicode_Check(o) || PyBytes_Check(o) || !PySequence_Check(o)) {
    throw nb::type_error((expected() + ", got " + std::string(Py_TYPE(o)->tp_name)).c_str());
  }
  const Py_ssize_t size = PySequence_Size(o);
  if (size != n) {
    PyErr_Clear();
    throw nb::value_error((expected() + ", got " + std::to_string(size)).c_str());
  }
  if (PyList_CheckExact(o) || PyTuple_CheckExact(o)) {  // the common case, without new references
    PyObject** items = PySequence_Fast_ITEMS(o);
    for (Py_ssize_t i = 0; i < n; ++i) {
      if (PyFloat_CheckExact(items[i])) {
        out[i] = PyFloat_AS_DOUBLE(items[i]);
        continue;
      }
      const double v = PyFloat_AsDouble(items[i]);
      if (v == -1.0 && PyErr_Occurred() != nullptr) {
        PyErr_Clear();
        throw nb::type_error(
            (expected() + ": item " + std::to_string(i) + " is a " + Py_TYPE(items[i])->tp_name).c_str());
      }
      out[i] = v;
    }
    return;
  }
  for (Py_ssize_t i = 0; i < n; ++i) {
    PyObject* item = PySequence_GetItem(o, i);
    if (item == nullptr) throw nb::python_error();
    const double v = PyFloat_AsDouble(item);
    const bool failed = v == -1.0 && PyErr_Occurred() != nullptr;
    const std::string type = Py_TYPE(item)->tp_name;
    Py_DECREF(item);
    if (failed) {
      PyErr_Clear();
      throw nb::type_error((expected() + ": item " + std::to_string(i) + " is a " + type).c_str());
    }
    out[i] = v;
  }
}

void raise_value_error(const std::string& where, const char* message) {
  throw nb::value_error((where + message).c_str());
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 2) != 0) throw nb::python_error();
}

}  // namespace quadsmc::python
