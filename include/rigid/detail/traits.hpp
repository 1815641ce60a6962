// rigid — internal: which kind of element a template argument is (SO3, SE3, SO2, SE2, Euler
// angles), for the batch kernels' overloads.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <type_traits>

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

/// T itself, in a context where it is not deduced (the batch arrays take their scalar from
/// the group named by the template argument).
template <class T>
struct non_deduced {
  using type = T;
};

}  // namespace rigid::detail
