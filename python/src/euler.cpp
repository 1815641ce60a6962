// The Euler-angle kernels for the 12 intrinsic sequences (an extrinsic sequence is the reversed
// intrinsic one with the angles reversed: Euler::from_extrinsic / to_extrinsic), in float and
// double: a translation unit of its own, since the 12 x 2 instantiations dominate the build.
#include <rigid/batch.hpp>
#include <rigid/euler.hpp>
#include <string>

#include "arrays.hpp"

namespace rigid_python {
namespace {

/// Calls f(E{}) for the Euler type of the upper-case intrinsic sequence `seq` (e.g. "ZXY").
template <class T, class F>
void with_sequence(const std::string& seq, F&& f) {
  if (seq == "XYZ") return f(rigid::EulerXYZ<T>{});
  if (seq == "XZY") return f(rigid::EulerXZY<T>{});
  if (seq == "YXZ") return f(rigid::EulerYXZ<T>{});
  if (seq == "YZX") return f(rigid::EulerYZX<T>{});
  if (seq == "ZXY") return f(rigid::EulerZXY<T>{});
  if (seq == "ZYX") return f(rigid::EulerZYX<T>{});
  if (seq == "XYX") return f(rigid::EulerXYX<T>{});
  if (seq == "XZX") return f(rigid::EulerXZX<T>{});
  if (seq == "YXY") return f(rigid::EulerYXY<T>{});
  if (seq == "YZY") return f(rigid::EulerYZY<T>{});
  if (seq == "ZXZ") return f(rigid::EulerZXZ<T>{});
  if (seq == "ZYZ") return f(rigid::EulerZYZ<T>{});
  throw py::value_error(
      "rigid: expected an Euler sequence of three axes from x, y, z with no "
      "axis twice in a row, got '" +
      seq + "'");
}

/// (..., 3) angles in sequence order -> (..., 4) unit quaternions (x, y, z, w); ValueError for
/// a non-finite angle, as the validating Euler constructor.
template <class T>
py::object to_quat(const std::string& seq, py::handle angles) {
  const auto b = batch_of<T>(angles, {3}, "rigid.Rotation.from_euler", "angles", -1);
  check_finite(b, 3, "rigid.Rotation.from_euler", "angles");
  auto out = empty<T>(b.shape({4}));
  with_sequence<T>(seq, [&](auto e) {
    using E = decltype(e);
    rigid::batch::to_quaternion<E>(cols<3>(b.data(), b.n), cols<4>(out.mutable_data(), b.n));
  });
  return std::move(out);
}

/// (N, 4) unit quaternions -> (N, 3) principal angles of the intrinsic `seq` (ga = 0 at the
/// lock), or with `extrinsic` those of its extrinsic equivalent (the reversed sequence) in that
/// sequence's order, Euler::to_extrinsic (its last angle 0 at the lock, as SciPy).
template <class T>
py::object from_quat(const std::string& seq, py::handle q, bool extrinsic) {
  const auto b = batch_of<T>(q, {4}, "rigid.Rotation.as_euler", "quaternions", -1);
  auto out = empty<T>(b.shape({3}));
  with_sequence<T>(seq, [&](auto e) {
    using E = decltype(e);
    auto o = cols<3>(out.mutable_data(), b.n);
    rigid::batch::from_quaternion<E>(cols<4>(b.data(), b.n), o);
    if (extrinsic)
      for (Index i = 0; i < b.n; ++i) o.col(i) = E(o.col(i)).to_extrinsic();
  });
  return std::move(out);
}

/// (..., 3) angles -> (...) bool: Euler::is_gimbal_locked (the middle angle within 4 ulp of
/// the lock).
template <class T>
py::object locked(const std::string& seq, py::handle angles) {
  const auto b = batch_of<T>(angles, {3}, "rigid.Rotation.gimbal_locked", "angles", -1);
  py::array_t<bool> out(b.lead);
  bool* o = out.mutable_data();
  with_sequence<T>(seq, [&](auto e) {
    using E = decltype(e);
    const T* p = b.data();
    for (Index i = 0; i < b.n; ++i)
      o[i] = E(p[3 * i], p[3 * i + 1], p[3 * i + 2]).is_gimbal_locked();
  });
  return std::move(out);
}

/// (..., 3) angles -> (..., 3, 3) row-major E_b with w_b = E_b (al_dot, be_dot, ga_dot).
template <class T>
py::object body_rate(const std::string& seq, py::handle angles) {
  const auto b = batch_of<T>(angles, {3}, "rigid.euler.body_rate_matrix", "angles", -1);
  auto out = empty<T>(b.shape({3, 3}));
  T* o = out.mutable_data();
  with_sequence<T>(seq, [&](auto e) {
    using E = decltype(e);
    const T* p = b.data();
    for (Index i = 0; i < b.n; ++i) {
      Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(o + 9 * i) =
          E(p[3 * i], p[3 * i + 1], p[3 * i + 2]).body_rate_matrix();
    }
  });
  return std::move(out);
}

}  // namespace

void bind_euler(py::module_& core) {
  core.def(
      "_euler_to_quat",
      [](const std::string& seq, py::handle a) {
        return by_dtype(a, [&](auto t) { return to_quat<decltype(t)>(seq, a); });
      },
      "(seq, angles): intrinsic upper-case seq, (..., 3) angles -> (..., 4) quaternions");
  core.def(
      "_euler_from_quat",
      [](const std::string& seq, py::handle q, bool extrinsic) {
        return by_dtype(q, [&](auto t) { return from_quat<decltype(t)>(seq, q, extrinsic); });
      },
      py::arg("seq"), py::arg("quat"), py::arg("extrinsic") = false,
      "(seq, quat, extrinsic=False): (..., 4) unit quaternions -> (..., 3) principal angles of\n"
      "the intrinsic seq, or with extrinsic those of the reversed lower-case sequence");
  core.def(
      "_euler_locked",
      [](const std::string& seq, py::handle a) {
        return by_dtype(a, [&](auto t) { return locked<decltype(t)>(seq, a); });
      },
      "(seq, angles): (..., 3) angles -> (...) bool, the gimbal-lock mask");
  core.def(
      "_euler_body_rate_matrix",
      [](const std::string& seq, py::handle a) {
        return by_dtype(a, [&](auto t) { return body_rate<decltype(t)>(seq, a); });
      },
      "(seq, angles): (..., 3) angles -> (..., 3, 3) body-rate matrices E_b");
}

}  // namespace rigid_python
