// rigid — internal: which kind of element a template argument is (SO3, SE3, SO2, SE2, Euler
// angles), for the batch kernels' overloads.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <type_traits>

#include "rigid/common.hpp"

namespace rigid {
template <class T>
class SO3;
template <class T>
class SE3;
template <class T>
class SO2;
template <class T>
class SE2;
template <class T, int A0, int A1, int A2>
class Euler;
}  // namespace rigid

namespace rigid::detail {

template <class G>
struct is_so3_type : std::false_type {};
template <class T>
struct is_so3_type<SO3<T>> : std::true_type {};
template <class G>
struct is_se3_type : std::false_type {};
template <class T>
struct is_se3_type<SE3<T>> : std::true_type {};
template <class G>
struct is_so2_type : std::false_type {};
template <class T>
struct is_so2_type<SO2<T>> : std::true_type {};
template <class G>
struct is_se2_type : std::false_type {};
template <class T>
struct is_se2_type<SE2<T>> : std::true_type {};
template <class G>
struct is_euler_type : std::false_type {};
template <class T, int A0, int A1, int A2>
struct is_euler_type<Euler<T, A0, A1, A2>> : std::true_type {};

/// True for SO3<T>, SE3<T> and the Euler<T, A0, A1, A2> types respectively.
template <class G>
inline constexpr bool is_so3 = is_so3_type<G>::value;
template <class G>
inline constexpr bool is_se3 = is_se3_type<G>::value;
template <class G>
inline constexpr bool is_euler = is_euler_type<G>::value;
/// True for SO2<T> and SE2<T> respectively.
template <class G>
inline constexpr bool is_so2 = is_so2_type<G>::value;
template <class G>
inline constexpr bool is_se2 = is_se2_type<G>::value;

template <class X, class = void>
struct has_value_member : std::false_type {};
template <class X>
struct has_value_member<X, std::void_t<decltype(std::declval<const X&>().value())>>
    : std::true_type {};
template <class X, class = void>
struct has_a_member : std::false_type {};
template <class X>
struct has_a_member<X, std::void_t<decltype(std::declval<const X&>().a)>> : std::true_type {};

/// The value of the scalar x without its derivatives, in the builtin floating type of T's
/// precision (literal_t<T>): x itself for float, double and long double; the value part of an
/// autodiff number (ceres::Jet's `a`, Eigen::AutoDiffScalar's `value()`, recursively for
/// nested ones); an explicit conversion otherwise. Validation that only looks at values
/// (positive definiteness, ...) runs on it, so that it needs no algorithms (eigensolvers)
/// instantiated for the autodiff type.
template <class T>
literal_t<T> scalar_value(const T& x) {
  if constexpr (std::is_floating_point_v<T>)
    return x;
  else if constexpr (has_value_member<T>::value)
    return static_cast<literal_t<T>>(scalar_value(x.value()));
  else if constexpr (has_a_member<T>::value)
    return static_cast<literal_t<T>>(scalar_value(x.a));
  else
    return static_cast<literal_t<T>>(x);
}

/// The parts of a first-order autodiff scalar T: its value and its vector of derivatives
/// (one per seeded direction), read without naming the autodiff library: ceres::Jet's `a` and
/// `v`, Eigen::AutoDiffScalar's `value()` and `derivatives()`; `T(value, derivatives)` builds
/// one back in both. No members for other types.
template <class T, class = void>
struct autodiff_parts {};
template <class T>
struct autodiff_parts<T, std::enable_if_t<has_value_member<T>::value>> {
  using Value = std::decay_t<decltype(std::declval<const T&>().value())>;
  using Derivatives = std::decay_t<decltype(std::declval<const T&>().derivatives())>;
  static const Value& value(const T& x) { return x.value(); }
  static const Derivatives& derivatives(const T& x) { return x.derivatives(); }
};
template <class T>
struct autodiff_parts<T, std::enable_if_t<has_a_member<T>::value && !has_value_member<T>::value>> {
  using Value = std::decay_t<decltype(std::declval<const T&>().a)>;
  using Derivatives = std::decay_t<decltype(std::declval<const T&>().v)>;
  static const Value& value(const T& x) { return x.a; }
  static const Derivatives& derivatives(const T& x) { return x.v; }
};

/// True for the first-order autodiff scalars autodiff_parts reads (ceres::Jet,
/// Eigen::AutoDiffScalar), false for float, double, long double, multiprecision types and the
/// SIMD lane types. Formulas whose closed forms have derivatives that cancel near a removable
/// singularity take their series wider for these.
template <class T>
inline constexpr bool is_autodiff = has_a_member<T>::value || has_value_member<T>::value;

/// T itself, in a context where it is not deduced (the batch arrays take their scalar from
/// the group named by the template argument).
template <class T>
struct non_deduced {
  using type = T;
};

}  // namespace rigid::detail
