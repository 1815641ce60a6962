// rigid._core: the pybind11 extension under the `rigid` Python package. Rotation (its hot
// methods: construction, conversions, composition, apply) is a C++ class so that one call on
// one rotation costs about as much as SciPy's Cython; the rest of SciPy's API, RigidTransform
// and the functional modules are Python (rigid/*.py) over these functions.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <rigid/batch.hpp>
#include <rigid/rigid.hpp>
#include <stdexcept>
#include <string>

#include "arrays.hpp"

namespace rigid_python {
namespace {

template <class T>
using SO3 = rigid::SO3<T>;
template <class T>
using SE3 = rigid::SE3<T>;
template <class T>
using RowMat = Eigen::Matrix<T, 3, 3, Eigen::RowMajor>;

/// A batch of rotations: q is (N, 4) C-contiguous float64 or float32, unit quaternions in
/// rigid's layout (x, y, z, w); `single` marks the one rotation that SciPy indexes as a scalar.
struct Rotation {
  Rotation(py::array quat, bool one) : q(std::move(quat)), single(one), f32(is_f32(q)) {}
  py::array q;
  bool single = false;
  bool f32 = false;
  Index n() const { return static_cast<Index>(q.shape(0)); }
  template <class T>
  const T* data() const {
    return static_cast<const T*>(q.data());
  }
};

template <class T>
std::vector<py::ssize_t> shape_of(bool single, Index n, std::initializer_list<py::ssize_t> e) {
  std::vector<py::ssize_t> s;
  if (!single) s.push_back(static_cast<py::ssize_t>(n));
  s.insert(s.end(), e.begin(), e.end());
  return s;
}

// ---------------------------------------------------------------------------------------------
// SO3 over batches
// ---------------------------------------------------------------------------------------------

template <class T>
Rotation from_rotvec(py::handle rv, bool degrees) {
  const auto b = batch_of<T>(rv, {3}, "rigid.Rotation.from_rotvec", "rotvec", 1);
  check_finite(b, 3, "rigid.Rotation.from_rotvec", "rotvec");
  Arr<T> out({b.n, Index(4)});
  if (b.n == 1) {  // one rotation: the scalar SO3::exp, without the block kernel's staging
    const T f = degrees ? T(rigid::pi<double>() / 180.0) : T(1);
    const rigid::Vector3<T> w(f * b.data()[0], f * b.data()[1], f * b.data()[2]);
    Eigen::Map<Eigen::Matrix<T, 4, 1>>{out.mutable_data()} = SO3<T>::exp(w).coeffs();
  } else if (degrees) {
    Arr<T> r({b.n, Index(3)});
    cols<3>(r.mutable_data(), b.n) = cols<3>(b.data(), b.n) * T(rigid::pi<double>() / 180.0);
    rigid::batch::exp<SO3<T>>(cols<3>(r.data(), b.n), cols<4>(out.mutable_data(), b.n));
  } else {
    rigid::batch::exp<SO3<T>>(cols<3>(b.data(), b.n), cols<4>(out.mutable_data(), b.n));
  }
  return {std::move(out), b.single()};
}

template <class T>
py::object as_rotvec(const Rotation& r, bool degrees) {
  const Index n = r.n();
  Arr<T> out(shape_of<T>(r.single, n, {3}));
  auto o = cols<3>(out.mutable_data(), n);
  if (n == 1)
    o.col(0) = one(r.data<T>()).log();
  else
    rigid::batch::log<SO3<T>>(cols<4>(r.data<T>(), n), o);
  if (degrees) o *= T(180.0 / rigid::pi<double>());
  return std::move(out);
}

template <class T>
Rotation from_quat(py::handle quat, bool scalar_first) {
  const char* who = "rigid.Rotation.from_quat";
  const auto b = batch_of<T>(quat, {4}, who, "quat", 1);
  Arr<T> out({b.n, Index(4)});
  const T* p = b.data();
  T* o = out.mutable_data();
  for (Index i = 0; i < b.n; ++i, p += 4, o += 4) {
    const auto q = scalar_first ? rigid::Quaternion<T>::from_xyzw(p[1], p[2], p[3], p[0])
                                : rigid::Quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]);
    const auto s = SO3<T>::try_from_quaternion(q);
    if (!s) translated(who, [&] { return SO3<T>::from_quaternion(q); });  // throws rigid's message
    Eigen::Map<Eigen::Matrix<T, 4, 1>>{o} = s->coeffs();
  }
  return {std::move(out), b.single()};
}

template <class T>
py::object as_quat(const Rotation& r, bool canonical, bool scalar_first) {
  const Index n = r.n();
  Arr<T> out(shape_of<T>(r.single, n, {4}));
  const T* p = r.data<T>();
  T* o = out.mutable_data();
  for (Index i = 0; i < n; ++i, p += 4, o += 4) {
    // SciPy's canonical representative: w > 0, or for w = 0 the first non-zero of x, y, z > 0.
    T s = T(1);
    if (canonical) {
      const T lead = p[3] != T(0) ? p[3] : p[0] != T(0) ? p[0] : p[1] != T(0) ? p[1] : p[2];
      s = lead < T(0) ? T(-1) : T(1);
    }
    const int off = scalar_first ? 1 : 0;
    for (int k = 0; k < 3; ++k) o[k + off] = s * p[k];
    o[scalar_first ? 0 : 3] = s * p[3];
  }
  return std::move(out);
}

/// An (N, 3, 3) C-contiguous array holds R row by row, i.e. the column-major 9 scalars of
/// R^T: the kernel reads it in place and the quaternion of R is the conjugate of its result.
template <class T>
Rotation from_matrix(py::handle m) {
  const char* who = "rigid.Rotation.from_matrix";
  const auto b = batch_of<T>(m, {3, 3}, who, "matrix", 1);
  Arr<T> out({b.n, Index(4)});
  auto o = cols<4>(out.mutable_data(), b.n);
  try {
    rigid::batch::from_matrix<SO3<T>>(cols<9>(b.data(), b.n), o);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(who) + ": " + e.what() +
                          " (a column is one matrix, its entries listed row by row; "
                          "Rotation.project(matrix) gives the nearest rotation)");
  }
  rigid::batch::inverse<SO3<T>>(o, o);
  return {std::move(out), b.single()};
}

template <class T>
Rotation project(py::handle m) {
  const char* who = "rigid.Rotation.project";
  const auto b = batch_of<T>(m, {3, 3}, who, "matrix", 1);
  Arr<T> out({b.n, Index(4)});
  for (Index i = 0; i < b.n; ++i) {
    const auto s = translated(
        who, [&] { return SO3<T>::project(Eigen::Map<const RowMat<T>>(b.data() + 9 * i)); });
    Eigen::Map<Eigen::Matrix<T, 4, 1>>(out.mutable_data() + 4 * i) = s.coeffs();
  }
  return {std::move(out), b.single()};
}

/// Row-major R is column-major R^T: the matrices of the conjugate quaternions.
template <class T>
py::object as_matrix(const Rotation& r) {
  const Index n = r.n();
  Arr<T> out(shape_of<T>(r.single, n, {3, 3}));
  if (n == 1) {
    Eigen::Map<RowMat<T>>{out.mutable_data()} = one(r.data<T>()).matrix();
    return std::move(out);
  }
  Arr<T> conj({n, Index(4)});
  auto c = cols<4>(conj.mutable_data(), n);
  rigid::batch::inverse<SO3<T>>(cols<4>(r.data<T>(), n), c);
  rigid::batch::to_matrix<SO3<T>>(c, cols<9>(out.mutable_data(), n));
  return std::move(out);
}

template <class T>
Rotation inv(const Rotation& r) {
  const Index n = r.n();
  Arr<T> out({n, Index(4)});
  rigid::batch::inverse<SO3<T>>(cols<4>(r.data<T>(), n), cols<4>(out.mutable_data(), n));
  return {std::move(out), r.single};
}

/// out_i = a_i b_i for K-scalar elements, with one of a, b broadcast when it holds one
/// element (SciPy's rule); the group G's compose kernel.
template <class G, int K, class T = rigid::batch::scalar_t<G>>
Arr<T> compose_rows(const T* a, Index na, const T* b, Index nb, const char* who) {
  const Index n = std::max(na, nb);
  if (na != nb && na != 1 && nb != 1)
    throw py::value_error(std::string(who) +
                          ": expected the same number of elements or one of "
                          "them a single element, got " +
                          std::to_string(na) + " and " + std::to_string(nb));
  Arr<T> out({n, Index(K)});
  auto o = cols<K>(out.mutable_data(), n);
  if (n == 1) {
    G ga, gb;
    ga.coeffs() = Eigen::Map<const Eigen::Matrix<T, K, 1>>(a);
    gb.coeffs() = Eigen::Map<const Eigen::Matrix<T, K, 1>>(b);
    o.col(0) = (ga * gb).coeffs();
  } else if (na == nb) {
    rigid::batch::compose<G>(cols<K>(a, n), cols<K>(b, n), o);
  } else if (na == 1) {
    G g;
    g.coeffs() = Eigen::Map<const Eigen::Matrix<T, K, 1>>(a);
    rigid::batch::compose<G>(g, cols<K>(b, n), o);
  } else {
    o.colwise() = Eigen::Map<const Eigen::Matrix<T, K, 1>>(b);
    rigid::batch::compose<G>(cols<K>(a, n), o, o);
  }
  return out;
}

template <class T>
Rotation mul(const Rotation& a, const Rotation& b) {
  const Arr<T> qa = Arr<T>::ensure(a.q), qb = Arr<T>::ensure(b.q);
  return {compose_rows<SO3<T>, 4>(qa.data(), a.n(), qb.data(), b.n(), "rigid.Rotation.__mul__"),
          a.single && b.single};
}

/// Rotates vectors by rotations (4-scalar elements q) with SciPy's broadcasting; `inverse`
/// applies R^T. The result drops the leading dimension when both sides are single.
template <class T>
py::object rotate_rows(const T* q, Index nq, bool single_q, py::handle vectors, bool inverse) {
  const char* who = "rigid.Rotation.apply";
  const auto b = batch_of<T>(vectors, {3}, who, "vectors", 1);
  const Index nv = b.n;
  if (nq != nv && nq != 1 && nv != 1)
    throw py::value_error(std::string(who) +
                          ": expected as many vectors as rotations, or one of "
                          "them single, got " +
                          std::to_string(nq) + " rotations and " + std::to_string(nv) + " vectors");
  Arr<T> qinv;
  if (inverse) {
    qinv = Arr<T>({nq, Index(4)});
    rigid::batch::inverse<SO3<T>>(cols<4>(q, nq), cols<4>(qinv.mutable_data(), nq));
    q = qinv.data();
  }
  const Index n = std::max(nq, nv);
  Arr<T> out(shape_of<T>(single_q && b.single(), n, {3}));
  auto o = cols<3>(out.mutable_data(), n);
  if (n == 1) {
    o.col(0) = one(q) * rigid::Vector3<T>(b.data()[0], b.data()[1], b.data()[2]);
  } else if (nq == 1) {
    rigid::batch::rotate(one(q), cols<3>(b.data(), nv), o);
  } else if (nv == nq) {
    rigid::batch::rotate<SO3<T>>(cols<4>(q, n), cols<3>(b.data(), n), o);
  } else {
    o.colwise() = Eigen::Map<const Eigen::Matrix<T, 3, 1>>(b.data());
    rigid::batch::rotate<SO3<T>>(cols<4>(q, n), o, o);
  }
  return std::move(out);
}

template <class T>
py::object magnitude(const Rotation& r) {
  const Index n = r.n();
  Arr<T> w({n, Index(3)});
  rigid::batch::log<SO3<T>>(cols<4>(r.data<T>(), n), cols<3>(w.mutable_data(), n));
  if (r.single) return py::float_(double(cols<3>(w.data(), 1).col(0).norm()));
  Arr<T> out({n});
  Eigen::Map<Eigen::Matrix<T, 1, Eigen::Dynamic>>(out.mutable_data(), n) =
      cols<3>(w.data(), n).colwise().norm();
  return std::move(out);
}

/// Applies f(i, in, out) to each element of a batch with elements of KI scalars, writing
/// elements of shape `oshape` (any leading shape).
template <class T, class F>
py::object per_element(py::handle x, std::initializer_list<py::ssize_t> ishape,
                       std::initializer_list<py::ssize_t> oshape, const char* who, const char* what,
                       F&& f) {
  const auto b = batch_of<T>(x, ishape, who, what, -1);
  Index ki = 1, ko = 1;
  for (auto e : ishape) ki *= e;
  for (auto e : oshape) ko *= e;
  Arr<T> out(b.shape(oshape));
  T* o = out.mutable_data();
  translated(who, [&] {
    for (Index i = 0; i < b.n; ++i) f(b.data() + ki * i, o + ko * i);
    return 0;
  });
  return std::move(out);
}

/// A batch kernel from elements of KI scalars to elements of KO scalars (any leading shape).
template <int KI, int KO, class T, class K>
py::object kernel(py::handle x, const char* who, const char* what, K&& k) {
  const auto b = batch_of<T>(x, {KI}, who, what, -1);
  Arr<T> out(b.shape({KO}));
  k(cols<KI>(b.data(), b.n), cols<KO>(out.mutable_data(), b.n));
  return std::move(out);
}

template <class T>
using Mat6R = Eigen::Matrix<T, 6, 6, Eigen::RowMajor>;
template <class T>
using Mat4R = Eigen::Matrix<T, 4, 4, Eigen::RowMajor>;
template <class T>
using Vec7 = Eigen::Matrix<T, 7, 1>;

template <class T>
SE3<T> pose(const T* p) {
  return SE3<T>(Eigen::Map<const SE3<T>>(p));
}

void bind_so3(py::module_& m) {
  m.def(
      "exp",
      [](py::handle w) {
        return by_dtype(w, [&](auto t) {
          using T = decltype(t);
          return kernel<3, 4, T>(w, "rigid.so3.exp", "rotation vectors",
                                 [](auto i, auto o) { rigid::batch::exp<SO3<T>>(i, o); });
        });
      },
      py::arg("w"),
      "exp(w): (..., 3) rotation vectors (rad) -> (..., 4) unit quaternions (x, y, z, w),\n"
      "(sin(t/2) w/t, cos(t/2)) with t = |w| (Rodrigues).");
  m.def(
      "log",
      [](py::handle q) {
        return by_dtype(q, [&](auto t) {
          using T = decltype(t);
          return kernel<4, 3, T>(q, "rigid.so3.log", "unit quaternions",
                                 [](auto i, auto o) { rigid::batch::log<SO3<T>>(i, o); });
        });
      },
      py::arg("q"),
      "log(q): (..., 4) unit quaternions (x, y, z, w) -> (..., 3) rotation vectors with\n"
      "|w| in [0, pi]. Precondition: unit quaternions (not checked).");
  m.def(
      "right_jacobian",
      [](py::handle w) {
        return by_dtype(w, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(
              w, {3}, {3, 3}, "rigid.so3.right_jacobian", "rotation vectors", [](const T* i, T* o) {
                Eigen::Map<RowMat<T>>{o} =
                    SO3<T>::right_jacobian(Eigen::Map<const rigid::Vector3<T>>(i));
              });
        });
      },
      py::arg("w"),
      "right_jacobian(w): (..., 3) -> (..., 3, 3) J_r(w), exp(w + d) ~ exp(w) exp(J_r(w) d)\n"
      "(Sola et al.); J_r(w) = J_l(-w).");
  m.def(
      "right_jacobian_inverse",
      [](py::handle w) {
        return by_dtype(w, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(w, {3}, {3, 3}, "rigid.so3.right_jacobian_inverse",
                                "rotation vectors", [](const T* i, T* o) {
                                  Eigen::Map<RowMat<T>>{o} = SO3<T>::right_jacobian_inverse(
                                      Eigen::Map<const rigid::Vector3<T>>(i));
                                });
        });
      },
      py::arg("w"), "right_jacobian_inverse(w): (..., 3) -> (..., 3, 3) J_r(w)^-1.");
}

void bind_se3(py::module_& m) {
  m.def(
      "exp",
      [](py::handle xi) {
        return by_dtype(xi, [&](auto t) {
          using T = decltype(t);
          return kernel<6, 7, T>(xi, "rigid.se3.exp", "twists",
                                 [](auto i, auto o) { rigid::batch::exp<SE3<T>>(i, o); });
        });
      },
      py::arg("xi"),
      "exp(xi): (..., 6) twists (v, w), linear part first -> (..., 7) poses\n"
      "(qx, qy, qz, qw, tx, ty, tz) = (exp(w), J_l(w) v).");
  m.def(
      "log",
      [](py::handle p) {
        return by_dtype(p, [&](auto t) {
          using T = decltype(t);
          return kernel<7, 6, T>(p, "rigid.se3.log", "poses",
                                 [](auto i, auto o) { rigid::batch::log<SE3<T>>(i, o); });
        });
      },
      py::arg("pose"),
      "log(pose): (..., 7) poses (qx, qy, qz, qw, tx, ty, tz), unit quaternions -> (..., 6)\n"
      "twists (v, w), linear part first.");
  m.def(
      "adjoint",
      [](py::handle p) {
        return by_dtype(p, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(p, {7}, {6, 6}, "rigid.se3.adjoint", "poses", [](const T* i, T* o) {
            Eigen::Map<Mat6R<T>>{o} = pose(i).adjoint();
          });
        });
      },
      py::arg("pose"),
      "adjoint(pose): (..., 7) poses -> (..., 6, 6) Ad_T = [[R, hat(t) R], [0, R]] for twists\n"
      "(v, w): Ad_T xi = vee(T hat(xi) T^-1).");
  m.def(
      "_compose",
      [](py::handle a, py::handle b) {
        const bool f = is_f32(a) && is_f32(b);
        auto run = [&](auto t) -> py::object {
          using T = decltype(t);
          const auto ba = batch_of<T>(a, {7}, "rigid.RigidTransform.__mul__", "poses", 1);
          const auto bb = batch_of<T>(b, {7}, "rigid.RigidTransform.__mul__", "poses", 1);
          return compose_rows<SE3<T>, 7>(ba.data(), ba.n, bb.data(), bb.n,
                                         "rigid.RigidTransform.__mul__");
        };
        return f ? run(float{}) : run(double{});
      },
      "(a, b): (N, 7) poses, the products a_i b_i (one side may hold one pose)");
  m.def(
      "_inverse",
      [](py::handle p) {
        return by_dtype(p, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(
              p, {7}, {7}, "rigid.RigidTransform.inv", "poses",
              [](const T* i, T* o) { Eigen::Map<Vec7<T>>{o} = pose(i).inverse().coeffs(); });
        });
      },
      "(pose): (..., 7) -> (..., 7) inverse poses (R^T, -R^T t)");
  m.def(
      "_transform",
      [](py::handle p, py::handle v) {
        return by_dtype(p, [&](auto t) -> py::object {
          using T = decltype(t);
          const char* who = "rigid.RigidTransform.apply";
          const auto bp = batch_of<T>(p, {7}, who, "poses", 1);
          const auto bv = batch_of<T>(v, {3}, who, "vectors", 1);
          const Index np = bp.n, nv = bv.n, n = std::max(np, nv);
          if (np != nv && np != 1 && nv != 1)
            throw py::value_error(std::string(who) +
                                  ": expected as many vectors as transforms, "
                                  "or one of them single, got " +
                                  std::to_string(np) + " and " + std::to_string(nv));
          Arr<T> out({n, Index(3)});
          auto o = cols<3>(out.mutable_data(), n);
          if (np == 1) {
            rigid::batch::transform(pose(bp.data()), cols<3>(bv.data(), nv), o);
          } else if (np == nv) {
            rigid::batch::transform<SE3<T>>(cols<7>(bp.data(), n), cols<3>(bv.data(), n), o);
          } else {
            o.colwise() = Eigen::Map<const Eigen::Matrix<T, 3, 1>>(bv.data());
            rigid::batch::transform<SE3<T>>(cols<7>(bp.data(), n), o, o);
          }
          return std::move(out);
        });
      },
      "(poses, vectors): (N, 7), (N, 3) -> (N, 3) R_i p_i + t_i (SciPy's broadcasting)");
  m.def(
      "_from_matrix",
      [](py::handle mat) {
        return by_dtype(mat, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(mat, {4, 4}, {7}, "rigid.RigidTransform.from_matrix", "matrix",
                                [](const T* i, T* o) {
                                  Eigen::Map<Vec7<T>>{o} =
                                      SE3<T>::from_matrix(Eigen::Map<const Mat4R<T>>(i)).coeffs();
                                });
        });
      },
      "(matrix): (..., 4, 4) homogeneous transforms, validated -> (..., 7) poses");
  m.def(
      "_to_matrix",
      [](py::handle p) {
        return by_dtype(p, [&](auto t) {
          using T = decltype(t);
          return per_element<T>(
              p, {7}, {4, 4}, "rigid.RigidTransform.as_matrix", "poses",
              [](const T* i, T* o) { Eigen::Map<Mat4R<T>>{o} = pose(i).matrix(); });
        });
      },
      "(pose): (..., 7) -> (..., 4, 4) [[R, t], [0, 1]]");
}

/// Dispatches on the dtype of a rotation's storage.
template <class F>
auto on(const Rotation& r, F&& f) {
  if (r.f32) return f(float{});
  return f(double{});
}

}  // namespace
}  // namespace rigid_python

PYBIND11_MODULE(_core, m) {
  using namespace rigid_python;
  m.doc() = "rigid's batch kernels for Python (the compiled part of the rigid package)";

  py::class_<Rotation>(
      m, "Rotation",
      "A batch of rotations as (N, 4) unit quaternions (x, y, z, w), with SciPy's\n"
      "Rotation API (see docs/python.md); `single` for one element.",
      py::module_local())
      .def_static(
          "_from_raw",
          [](py::array q, bool single) {
            if (q.ndim() != 2 || q.shape(1) != 4 || !(q.flags() & py::array::c_style) ||
                !(py::isinstance<py::array_t<float>>(q) || py::isinstance<py::array_t<double>>(q)))
              throw py::value_error(
                  "rigid.Rotation._from_raw: expected a C-contiguous (N, 4) "
                  "float32 or float64 array of unit quaternions");
            if (single && q.shape(0) != 1)
              throw py::value_error("rigid.Rotation._from_raw: a single rotation has one row");
            return Rotation{std::move(q), single};
          },
          py::arg("quat"), py::arg("single"),
          "Wraps (N, 4) unit quaternions (x, y, z, w) without a copy or a check.")
      .def_static(
          "from_rotvec",
          [](py::handle rv, bool degrees) {
            return by_dtype(rv, [&](auto t) { return from_rotvec<decltype(t)>(rv, degrees); });
          },
          py::arg("rotvec"), py::arg("degrees") = false,
          "exp of (3,) or (N, 3) rotation vectors (axis times angle; radians unless degrees).\n"
          "ValueError for a non-finite entry.")
      .def(
          "as_rotvec",
          [](const Rotation& r, bool degrees) {
            return on(r, [&](auto t) { return as_rotvec<decltype(t)>(r, degrees); });
          },
          py::arg("degrees") = false, "log: the rotation vectors, |w| in [0, pi].")
      .def_static(
          "from_quat",
          [](py::handle q, bool scalar_first) {
            return by_dtype(q, [&](auto t) { return from_quat<decltype(t)>(q, scalar_first); });
          },
          py::arg("quat"), py::arg("scalar_first") = false,
          "From (4,) or (N, 4) quaternions (x, y, z, w), or (w, x, y, z) with scalar_first,\n"
          "of any non-zero finite norm: normalised, the sign kept. ValueError otherwise.")
      .def(
          "as_quat",
          [](const Rotation& r, bool canonical, bool scalar_first) {
            return on(r, [&](auto t) { return as_quat<decltype(t)>(r, canonical, scalar_first); });
          },
          py::arg("canonical") = false, py::arg("scalar_first") = false,
          "The unit quaternions (x, y, z, w); canonical: w > 0 (w = 0: first non-zero of\n"
          "x, y, z positive), as SciPy.")
      .def_static(
          "from_matrix",
          [](py::handle m) {
            return by_dtype(m, [&](auto t) { return from_matrix<decltype(t)>(m); });
          },
          py::arg("matrix"),
          "From (3, 3) or (N, 3, 3) rotation matrices, validated: ValueError for a non-finite\n"
          "entry, |R^T R - I| > sqrt(eps) or det -1 (SciPy orthogonalises silently; project()\n"
          "gives the nearest rotation).")
      .def_static(
          "project",
          [](py::handle m) { return by_dtype(m, [&](auto t) { return project<decltype(t)>(m); }); },
          py::arg("matrix"),
          "The rotations nearest to (3, 3) or (N, 3, 3) matrices in the Frobenius norm (SVD).\n"
          "ValueError for a non-finite or rank-deficient matrix.")
      .def(
          "as_matrix",
          [](const Rotation& r) {
            return on(r, [&](auto t) { return as_matrix<decltype(t)>(r); });
          },
          "(3, 3) or (N, 3, 3) rotation matrices (active: v' = R v).")
      .def(
          "inv",
          [](const Rotation& r) { return on(r, [&](auto t) { return inv<decltype(t)>(r); }); },
          "The inverse rotations (conjugate quaternions).")
      .def(
          "__mul__",
          [](const Rotation& a, const Rotation& b) {
            return a.f32 && b.f32 ? mul<float>(a, b) : mul<double>(a, b);
          },
          "Composition: a * b applies b first (one side may hold one rotation).")
      .def(
          "apply",
          [](const Rotation& r, py::handle v, bool inverse) {
            return on(r, [&](auto t) {
              using T = decltype(t);
              return rotate_rows<T>(r.data<T>(), r.n(), r.single, v, inverse);
            });
          },
          py::arg("vectors"), py::arg("inverse") = false,
          "R v for (3,) or (N, 3) vectors (one side may be single); R^T v with inverse.")
      .def(
          "magnitude",
          [](const Rotation& r) {
            return on(r, [&](auto t) { return magnitude<decltype(t)>(r); });
          },
          "The rotation angles in [0, pi] (a float for a single rotation).")
      .def_static(
          "identity",
          [](std::optional<Index> num) {
            Arr<double> q({num.value_or(1), Index(4)});
            cols<4>(q.mutable_data(), num.value_or(1)).colwise() = Eigen::Vector4d(0, 0, 0, 1);
            return Rotation{std::move(q), !num};
          },
          py::arg("num") = py::none(), "num identity rotations, or a single one for num=None.")
      .def("__len__",
           [](const Rotation& r) {
             if (r.single) throw py::type_error("Single rotation has no len");
             return r.n();
           })
      .def_property_readonly("single", [](const Rotation& r) { return r.single; })
      .def_property_readonly("_quat", [](const Rotation& r) { return r.q; });

  auto so3 = m.def_submodule("so3", "SO3 maps over batches of rotation vectors and quaternions");
  bind_so3(so3);
  auto se3 = m.def_submodule("se3", "SE3 maps over batches of twists and poses");
  bind_se3(se3);
  bind_euler(m);
  bind_algorithms(m);
}
