// NumPy arrays as rigid's batches: an (N, K) C-contiguous array of T is the K x N column-major
// matrix that the rigid::batch kernels take (one element a column), so such an input is read in
// place; any other array or sequence is converted once (pybind11's forcecast).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <rigid/so3.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rigid_python {

namespace py = pybind11;
using Index = Eigen::Index;

/// A C-contiguous array of T: pybind11 converts (one copy) anything else.
template <class T>
using Arr = py::array_t<T, py::array::c_style | py::array::forcecast>;

/// True when obj is a NumPy array of float32 (the float kernels); everything else is computed
/// in double.
/// (Read from the array's descriptor: py::isinstance<py::array_t<float>> builds a dtype object
/// per call, a visible part of a call on one rotation.)
inline bool is_f32(py::handle obj) {
  namespace d = py::detail;
  if (!d::npy_api::get().PyArray_Check_(obj.ptr())) return false;
  return d::array_descriptor_proxy(d::array_proxy(obj.ptr())->descr)->type_num ==
         d::npy_api::NPY_FLOAT_;
}

/// "(5, 2)": an array shape as Python prints it.
inline std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    if (d > 0) s += ", ";
    s += std::to_string(a.shape(d));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// A batch of elements of shape `elem` held in `a`: `lead` is the leading shape (empty for a
/// single element) and n the number of elements (the product of `lead`).
template <class T>
struct Batch {
  Arr<T> a;
  std::vector<py::ssize_t> lead;
  Index n = 0;
  const T* data() const { return a.data(); }
  bool single() const { return lead.empty(); }
  /// The shape lead + e, for an output with elements of shape e.
  std::vector<py::ssize_t> shape(std::initializer_list<py::ssize_t> e) const {
    std::vector<py::ssize_t> s = lead;
    s.insert(s.end(), e.begin(), e.end());
    return s;
  }
};

/// obj as a batch of elements of shape `elem` with at most max_lead leading dimensions (-1:
/// any). Throws ValueError naming `who`, `what` and the expected and actual shapes.
template <class T>
Batch<T> batch_of(py::handle obj, std::initializer_list<py::ssize_t> elem, const char* who,
                  const char* what, int max_lead) {
  Batch<T> b;
  b.a = Arr<T>::ensure(obj);
  if (!b.a) {
    PyErr_Clear();
    throw py::value_error(std::string(who) + ": expected " + what +
                          " as an array of numbers, got an object of type " +
                          std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  }
  const auto k = static_cast<py::ssize_t>(elem.size());
  const py::ssize_t nd = b.a.ndim();
  bool ok = nd >= k && (max_lead < 0 || nd - k <= max_lead);
  if (ok) {
    py::ssize_t d = nd - k;
    for (const py::ssize_t e : elem) ok = ok && b.a.shape(d++) == e;
  }
  if (!ok) {
    std::string e;
    for (const py::ssize_t x : elem) e += (e.empty() ? "" : ", ") + std::to_string(x);
    const std::string one = "(" + e + (k == 1 ? ",)" : ")");
    const std::string many = max_lead == 1 ? "(N, " + e + ")" : "(..., " + e + ")";
    throw py::value_error(std::string(who) + ": expected " + what + " of shape " + one + " or " +
                          many + ", got shape " + shape_str(b.a));
  }
  b.n = 1;
  for (py::ssize_t d = 0; d < nd - k; ++d) {
    b.lead.push_back(b.a.shape(d));
    b.n *= b.a.shape(d);
  }
  return b;
}

/// Throws ValueError naming the first element with a NaN or infinite entry.
template <class T>
void check_finite(const Batch<T>& b, Index k, const char* who, const char* what) {
  const T* p = b.data();
  for (Index i = 0; i < b.n * k; ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(std::string(who) + ": " + what + " element " + std::to_string(i / k) +
                            " has a non-finite entry (NaN or inf); expected finite values");
}

/// A new C-contiguous array of T of the given shape.
template <class T>
Arr<T> empty(const std::vector<py::ssize_t>& shape) {
  return Arr<T>(shape);
}

/// The K x N column-major views of n elements at p (read-only and writable).
template <int K, class T>
Eigen::Map<const Eigen::Matrix<T, K, Eigen::Dynamic>> cols(const T* p, Index n) {
  return {p, K, n};
}
template <int K, class T>
Eigen::Map<Eigen::Matrix<T, K, Eigen::Dynamic>> cols(T* p, Index n) {
  return {p, K, n};
}

/// Calls f(T{}) with T = float for a float32 array and double otherwise.
template <class F>
auto by_dtype(py::handle obj, F&& f) {
  if (is_f32(obj)) return f(float{});
  return f(double{});
}

/// The rotation of one stored quaternion (x, y, z, w), already unit.
template <class T>
rigid::SO3<T> one(const T* p) {
  return rigid::SO3<T>::from_quaternion_unchecked(
      rigid::Quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]));
}

/// Rethrows rigid's std::invalid_argument / std::domain_error as ValueError under `who`.
template <class F>
auto translated(const char* who, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(who) + ": " + e.what());
  } catch (const std::domain_error& e) {
    throw py::value_error(std::string(who) + ": " + e.what());
  }
}

/// The Python-side entry points of the Euler translation unit (euler.cpp).
void bind_euler(py::module_& core);
/// Those of the algorithms translation unit (algorithms.cpp): mean, align_vectors, MRPs,
/// powers, Slerp.
void bind_algorithms(py::module_& core);

}  // namespace rigid_python
