/// @file
/// rigid — common type aliases, constants and tolerances shared by every header.
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

/// @addtogroup common
/// @{

/// 1 when the translation unit is compiled with exceptions (the default), 0 under
/// -fno-exceptions (GCC and Clang define __cpp_exceptions / __EXCEPTIONS, MSVC _CPPUNWIND).
#ifndef RIGID_HAS_EXCEPTIONS
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#define RIGID_HAS_EXCEPTIONS 1
#else
#define RIGID_HAS_EXCEPTIONS 0
#endif
#endif

/// Every error of rigid goes through here: RIGID_THROW(std::invalid_argument, message) throws
/// the exception with the message. Without exceptions (-fno-exceptions) a failed validation
/// is a contract violation: the message is written to stderr and the program aborts. Code
/// built that way validates with the non-throwing `try_` factories, which return an empty
/// std::optional instead.
// Variadic so that a message expression with unparenthesised commas (a template argument
// list) passes through as one argument.
#define RIGID_THROW(Exception, ...) ::rigid::detail::raise<Exception>(__VA_ARGS__)

/// The headers under rigid/detail/ are internal and refuse a direct include (an error) unless
/// a public rigid header, which all include this one first, has defined this.
#define RIGID_DETAIL_INSIDE 1

namespace rigid {

namespace detail {
/// See RIGID_THROW. Never inlined: the error path stays out of the factories that validate.
template <class Exception>
[[noreturn]] EIGEN_DONT_INLINE void raise(const std::string& message) {
#if RIGID_HAS_EXCEPTIONS
  throw Exception(message);
#else
  std::fprintf(stderr, "rigid: contract violation (built without exceptions): %s\n",
               message.c_str());
  std::abort();
#endif
}
}  // namespace detail

/// Column vectors and matrices over the scalar T (Eigen fixed-size types).
///@{
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vector4 = Eigen::Matrix<T, 4, 1>;
template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Matrix4 = Eigen::Matrix<T, 4, 4>;
template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;
///@}

namespace detail {
/// The 6-vector (a, b) of two 3-vector expressions, e.g. a twist (v, w). Each half is assigned
/// through a fixed-size block: Eigen's comma initializer goes through dynamic-size blocks, whose
/// unreachable 4-wide packet path on a 3-vector GCC 12 reports under AVX (-Warray-bounds).
template <class A, class B>
Vector6<typename A::Scalar> stack(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  Vector6<typename A::Scalar> out;
  out.template head<3>() = a;
  out.template tail<3>() = b;
  return out;
}
}  // namespace detail

namespace detail {
/// The builtin floating type with T's precision (std::numeric_limits<T>::digits): T itself for
/// float, double and long double; the underlying type of an autodiff scalar (ceres::Jet<double,
/// N>, Eigen::AutoDiffScalar<VectorXd>: double), whose constructors take only that type.
template <class T>
using literal_t = std::conditional_t<
    (std::numeric_limits<T>::digits <= std::numeric_limits<float>::digits), float,
    std::conditional_t<(std::numeric_limits<T>::digits <= std::numeric_limits<double>::digits),
                       double, long double>>;

/// The long double constant v in the scalar T: rounded once to T's own precision, explicitly
/// (no narrowing inside an autodiff type's constructor under -Wconversion), then converted.
template <class T>
inline T constant(long double v) noexcept {
  return T(static_cast<literal_t<T>>(v));
}
}  // namespace detail

/// pi rounded to the scalar type (long double literal keeps it exact for float and double).
template <class T>
inline T pi() {
  return detail::constant<T>(3.141592653589793238462643383279502884L);
}

/// Machine epsilon of T.
template <class T>
inline T epsilon() {
  return std::numeric_limits<T>::epsilon();
}

/// Default tolerance of the validating factories (`SO3::from_matrix`, ...): sqrt(epsilon)
/// of T (double: 1.5e-8, float: 3.5e-4). Matrices computed in T stay far inside it; matrices
/// printed with too few digits, or mixed up with a reflection or a scaled matrix, fall outside.
template <class T>
inline T default_tolerance() {
  using std::sqrt;
  return sqrt(epsilon<T>());
}

/// Default tolerance of `is_approx`: 1e3 epsilon of T, a few hundred roundings of headroom.
template <class T>
inline T default_approx_tolerance() {
  return T(1000) * epsilon<T>();
}

/// An optional output argument for a Jacobian: empty (the default), or a writable view of
/// a Rows x Cols column-major block with unit inner stride. Every operation that offers
/// Jacobians takes them as trailing `OptionalJacobian` arguments defaulting to empty, so
/// `X.log()` and `X.log(J)` are one function; when the call is inlined the emptiness test
/// folds away and the call without Jacobians costs nothing extra.
///
/// It binds an `Eigen::Matrix<T, Rows, Cols>&`, a pointer to one (nullptr = empty), or a
/// writable block of a larger column-major matrix, e.g. `H.template block<3, 3>(0, 6)` of a
/// stacked problem Jacobian, so results land in place without a copy.
template <class T, int Rows, int Cols>
class OptionalJacobian {
 public:
  /// The Jacobian's type: a Rows x Cols Eigen matrix over T.
  using Matrix = Eigen::Matrix<T, Rows, Cols>;
  /// What `*J` is: a Rows x Cols map over the bound storage (a 1-row Matrix is row-major
  /// in Eigen, so its column step is the inner stride).
  using Stride = std::conditional_t<Rows == 1, Eigen::InnerStride<>, Eigen::OuterStride<>>;
  /// The type of `*J`: a Rows x Cols map of the bound storage with the bound column stride.
  using View = Eigen::Map<Matrix, Eigen::Unaligned, Stride>;

  /// Empty: no Jacobian is asked for.
  OptionalJacobian() noexcept = default;
  /// Empty (`nullptr`), so that callers pass `nullptr` to skip one Jacobian of several.
  OptionalJacobian(std::nullptr_t) noexcept {}  // NOLINT: implicit by design
  /// Writes into the matrix m.
  OptionalJacobian(Matrix& m) noexcept : data_(m.data()) {}  // NOLINT: implicit by design
  /// Writes into *m; empty when m is null.
  OptionalJacobian(Matrix* m) noexcept : data_(m ? m->data() : nullptr) {}  // NOLINT
  /// A writable block (an lvalue, or the temporary `H.block<R, C>(i, j)` returns).
  ///@{
  template <class OtherDerived>
  OptionalJacobian(Eigen::MatrixBase<OtherDerived>& m) noexcept  // NOLINT: implicit by design
      : data_(m.derived().data()), stride_(column_stride<OtherDerived>(m)) {}
  template <class OtherDerived>
  OptionalJacobian(Eigen::MatrixBase<OtherDerived>&& m) noexcept  // NOLINT: implicit by design
      : data_(m.derived().data()), stride_(column_stride<OtherDerived>(m)) {}
  ///@}

  /// True when a Jacobian was asked for.
  explicit operator bool() const noexcept { return data_ != nullptr; }
  /// The output; only valid when `*this` is true. Assign to it: `if (J) *J = ...;`.
  View operator*() const noexcept { return View(data_, Rows, Cols, Stride(stride_)); }

 private:
  // The distance between columns of the bound block; entries down a column must be adjacent
  // (a 1-row Jacobian may sit in a row of a column-major matrix: then only columns move).
  template <class OtherDerived>
  static Eigen::Index column_stride(const Eigen::MatrixBase<OtherDerived>& m) noexcept {
    static_assert(bool(OtherDerived::Flags & Eigen::LvalueBit) &&
                      bool(OtherDerived::Flags & Eigen::DirectAccessBit),
                  "OptionalJacobian: bind a writable matrix or block with direct access");
    static_assert((OtherDerived::RowsAtCompileTime == Eigen::Dynamic ||
                   OtherDerived::RowsAtCompileTime == Rows) &&
                      (OtherDerived::ColsAtCompileTime == Eigen::Dynamic ||
                       OtherDerived::ColsAtCompileTime == Cols),
                  "OptionalJacobian: the block has the wrong size");
    static_assert(Rows == 1 || Cols == 1 || !bool(OtherDerived::Flags & Eigen::RowMajorBit),
                  "OptionalJacobian: the block must be column-major");
    assert(m.rows() == Rows && m.cols() == Cols && "OptionalJacobian: wrong block size");
    assert((Rows == 1 || m.rowStride() == 1) && "OptionalJacobian: column entries not adjacent");
    return Cols == 1 ? Eigen::Index(Rows == 1 ? 1 : Rows) : m.colStride();
  }

  T* data_ = nullptr;
  Eigen::Index stride_ = Rows == 1 ? 1 : Rows;
};

}  // namespace rigid

/// @}
