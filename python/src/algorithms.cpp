// rigid._core's algorithms on whole batches of rotations: the chordal mean, Wahba's problem
// (align_vectors), modified Rodrigues parameters, real powers and keyframe slerp. They take
// and return quaternion arrays (x, y, z, w); rigid/_rotation.py and rigid/_slerp.py wrap them
// as Rotation objects. A translation unit of its own, built in parallel with module.cpp.
#include <optional>
#include <rigid/align.hpp>
#include <rigid/average.hpp>
#include <rigid/slerp.hpp>
#include <rigid/so3.hpp>
#include <string>
#include <vector>

#include "arrays.hpp"

namespace rigid_python {
namespace {

template <class T>
using SO3 = rigid::SO3<T>;
template <class T>
using Vec4Map = Eigen::Map<Eigen::Matrix<T, 4, 1>>;

/// Optional per-element values (weights, times) as a vector: None is empty; anything else
/// must be 1-D. ValueError naming `who` and `what` otherwise (rigid checks the count).
template <class T>
std::vector<T> vector_of(py::handle x, const char* who, const char* what) {
  if (x.is_none()) return {};
  const Arr<T> a = Arr<T>::ensure(x);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(who) + ": expected " + what + " as an array of numbers");
  }
  if (a.ndim() != 1)
    throw py::value_error(std::string(who) + ": expected " + what + " of shape (N,), got shape " +
                          shape_str(a));
  return std::vector<T>(a.data(), a.data() + a.size());
}

/// One quaternion as a (1, 4) array, the storage of a single Rotation.
template <class T>
Arr<T> single_quat(const SO3<T>& r) {
  Arr<T> out({Index(1), Index(4)});
  Vec4Map<T>{out.mutable_data()} = r.coeffs();
  return out;
}

/// The chordal L2 mean of (N, 4) unit quaternions with optional (N,) weights: rigid::mean.
template <class T>
py::object mean(py::handle q, py::handle w) {
  const char* who = "rigid.Rotation.mean";
  const auto b = batch_of<T>(q, {4}, who, "quaternions", 1);
  const auto wv = vector_of<T>(w, who, "weights");
  return single_quat(translated(who, [&] { return rigid::mean(cols<4>(b.data(), b.n), wv); }));
}

/// Wahba's problem a_i ~ R b_i: rigid::align_vectors -> (quaternion (1, 4), rssd, the 3x3
/// sensitivity matrix).
template <class T>
py::tuple align_vectors(py::handle a, py::handle b, py::handle w) {
  const char* who = "rigid.Rotation.align_vectors";
  const auto ba = batch_of<T>(a, {3}, who, "a", 1);
  const auto bb = batch_of<T>(b, {3}, who, "b", 1);
  check_finite(ba, 3, who, "a");
  check_finite(bb, 3, who, "b");
  const auto wv = vector_of<T>(w, who, "weights");
  const auto r = translated(who, [&] {
    return rigid::align_vectors(cols<3>(ba.data(), ba.n), cols<3>(bb.data(), bb.n), wv);
  });
  Arr<T> s({Index(3), Index(3)});
  Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>{s.mutable_data()} = r.sensitivity;
  return py::make_tuple(single_quat(r.rotation), double(r.rssd), s);
}

/// (3,) or (N, 3) modified Rodrigues parameters -> ((N, 4) quaternions, single): SO3::from_mrp.
template <class T>
py::tuple from_mrp(py::handle p) {
  const char* who = "rigid.Rotation.from_mrp";
  const auto b = batch_of<T>(p, {3}, who, "mrp", 1);
  check_finite(b, 3, who, "mrp");
  Arr<T> out({b.n, Index(4)});
  translated(who, [&] {
    for (Index i = 0; i < b.n; ++i)
      Vec4Map<T>{out.mutable_data() + 4 * i} =
          SO3<T>::from_mrp(Eigen::Map<const rigid::Vector3<T>>(b.data() + 3 * i)).coeffs();
    return 0;
  });
  return py::make_tuple(std::move(out), b.single());
}

/// (N, 4) unit quaternions -> (N, 3) modified Rodrigues parameters with |p| <= 1: SO3::mrp.
template <class T>
py::object as_mrp(py::handle q) {
  const auto b = batch_of<T>(q, {4}, "rigid.Rotation.as_mrp", "quaternions", 1);
  Arr<T> out({b.n, Index(3)});
  auto o = cols<3>(out.mutable_data(), b.n);
  for (Index i = 0; i < b.n; ++i) o.col(i) = one(b.data() + 4 * i).mrp();
  return std::move(out);
}

/// (N, 4) unit quaternions -> (N, 4) quaternions of R^t = exp(t log R): SO3::pow.
template <class T>
py::object power(py::handle q, double t) {
  const auto b = batch_of<T>(q, {4}, "rigid.Rotation.__pow__", "quaternions", 1);
  Arr<T> out({b.n, Index(4)});
  for (Index i = 0; i < b.n; ++i)
    Vec4Map<T>{out.mutable_data() + 4 * i} = one(b.data() + 4 * i).pow(T(t)).coeffs();
  return std::move(out);
}

/// rigid::Slerp in the precision of its keyframe quaternions.
struct Slerp {
  std::optional<rigid::Slerp<double>> d;
  std::optional<rigid::Slerp<float>> f;
};

template <class T>
rigid::Slerp<T> make_slerp(py::handle times, py::handle q) {
  const char* who = "rigid.Slerp";
  const auto b = batch_of<T>(q, {4}, who, "rotations", 1);
  std::vector<SO3<T>> rots;
  rots.reserve(static_cast<std::size_t>(b.n));
  for (Index i = 0; i < b.n; ++i) rots.push_back(one(b.data() + 4 * i));
  auto t = vector_of<T>(times, who, "times");
  return translated(who, [&] { return rigid::Slerp<T>(std::move(t), std::move(rots)); });
}

/// (M,) times -> (M, 4) quaternions of the interpolated rotations.
template <class T>
py::object slerp_at(const rigid::Slerp<T>& s, py::handle times) {
  const char* who = "rigid.Slerp.__call__";
  const auto t = vector_of<T>(times, who, "times");
  const auto m = static_cast<Index>(t.size());
  Arr<T> out({m, Index(4)});
  translated(who, [&] {
    for (Index i = 0; i < m; ++i)
      Vec4Map<T>{out.mutable_data() + 4 * i} = s(t[static_cast<std::size_t>(i)]).coeffs();
    return 0;
  });
  return std::move(out);
}

}  // namespace

void bind_algorithms(py::module_& core) {
  core.def(
      "_mean",
      [](py::handle q, py::handle w) {
        return by_dtype(q, [&](auto t) { return mean<decltype(t)>(q, w); });
      },
      py::arg("quat"), py::arg("weights") = py::none(),
      "(quat, weights): (N, 4) quaternions, None or (N,) weights -> (1, 4) chordal mean");
  core.def(
      "_align_vectors",
      [](py::handle a, py::handle b, py::handle w) {
        return is_f32(a) && is_f32(b) ? align_vectors<float>(a, b, w)
                                      : align_vectors<double>(a, b, w);
      },
      py::arg("a"), py::arg("b"), py::arg("weights") = py::none(),
      "(a, b, weights): (N, 3) vectors with a_i ~ R b_i -> ((1, 4) R, rssd, (3, 3) sensitivity)");
  core.def(
      "_from_mrp",
      [](py::handle p) { return by_dtype(p, [&](auto t) { return from_mrp<decltype(t)>(p); }); },
      py::arg("mrp"), "(mrp): (3,) or (N, 3) -> ((N, 4) quaternions, single)");
  core.def(
      "_as_mrp",
      [](py::handle q) { return by_dtype(q, [&](auto t) { return as_mrp<decltype(t)>(q); }); },
      py::arg("quat"), "(quat): (N, 4) unit quaternions -> (N, 3) MRPs with |p| <= 1");
  core.def(
      "_pow",
      [](py::handle q, double t) {
        return by_dtype(q, [&](auto s) { return power<decltype(s)>(q, t); });
      },
      py::arg("quat"), py::arg("t"), "(quat, t): (N, 4) unit quaternions -> (N, 4) of R^t");
  py::class_<Slerp>(core, "_Slerp", "rigid::Slerp over (N,) times and (N, 4) quaternions",
                    py::module_local())
      .def(py::init([](py::handle times, py::handle q) {
             Slerp s;
             if (is_f32(q))
               s.f = make_slerp<float>(times, q);
             else
               s.d = make_slerp<double>(times, q);
             return s;
           }),
           py::arg("times"), py::arg("quat"))
      .def(
          "__call__",
          [](const Slerp& s, py::handle times) {
            return s.f ? slerp_at(*s.f, times) : slerp_at(*s.d, times);
          },
          py::arg("times"), "(M,) times -> (M, 4) quaternions");
}

}  // namespace rigid_python
