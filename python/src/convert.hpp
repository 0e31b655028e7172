// Python values to and from quadsmc's fixed-size vectors: any sequence or buffer of numbers of
// the right length is taken (float64 and float32 arrays read in place, lists item by item);
// anything else raises TypeError or ValueError naming the argument and the shape expected.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>

#include <quadsmc/quadsmc.hpp>

namespace quadsmc::python {

namespace nb = nanobind;

/// Reads `n` numbers from `obj` into `out`; `name` is the argument's name in messages.
void read_numbers(nb::handle obj, const char* name, double* out, Py_ssize_t n);

template <int N>
Eigen::Matrix<double, N, 1> read_vector(nb::handle obj, const char* name) {
  Eigen::Matrix<double, N, 1> v;
  read_numbers(obj, name, v.data(), N);
  return v;
}

/// A fixed-size vector member of a bound struct as a read-write property: a numpy array (a copy)
/// read, any sequence of its length written.
template <int N, class Class, class Member>
void vector_field(nb::class_<Class>& c, const char* name, Member member, const char* doc) {
  c.def_prop_rw(
      name, [member](const Class& self) -> Eigen::Matrix<double, N, 1> { return self.*member; },
      [member, name](Class& self, nb::handle value) { self.*member = read_vector<N>(value, name); }, doc);
}

/// A library message (validate()'s) as the ValueError Python code expects.
[[noreturn]] void raise_value_error(const std::string& where, const char* message);

/// Issues a UserWarning with the library's message (validate()'s warning()).
void warn(const std::string& message);

void bind_vehicle(nb::module_& m);
void bind_config(nb::module_& m);
void bind_controller(nb::module_& m);
void bind_plant(nb::module_& m);
void bind_sim(nb::module_& m);

}  // namespace quadsmc::python
