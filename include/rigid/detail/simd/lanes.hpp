// rigid — internal: the lane types that every lane-generic formula is written over.
//
// A formula of detail/formulas/ is a template over its lane type V: a scalar (float, double,
// or an autodiff scalar for the scalar API), or a SIMD register of lanes (VecD, VecF: GCC's
// and Clang's vector extensions, 2 lanes of SSE2 or 4 of AVX; and the AVX register
// types of detail/arch/). Arithmetic and comparisons read as on scalars; `m ? a : b` selects
// lane by lane in both compilers. What differs between lane types is here: constants
// (splat_as, LaneConstant), widening to double and back (widen, narrow), abs and copysign
// by sign-bit masks, and loads and stores (ld, st).
//
// The vector types exist because GCC 12 does not if-convert a select whose arms hold
// floating-point operations (-ftrapping-math), and its jump threading and PRE put such
// operations back into the arms however the select is written: written on vectors, the
// selects stay selects, and the loops stay vector code without AVX-512 and at -O2.
#pragma once

#if !RIGID_DETAIL_INSIDE
#error "rigid/detail/ is internal: include a public header such as <rigid/rigid.hpp>"
#endif

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

/// 1 where GCC's and Clang's vector extensions give the lane types VecD and VecF, else 0.
#if defined(__GNUC__)
#define RIGID_DETAIL_VECTOR_EXT 1
#else
#define RIGID_DETAIL_VECTOR_EXT 0
#endif

/// 1 where the target has AVX (the 256-bit lane types and register kernels), else 0.
#if defined(__AVX__)
#define RIGID_DETAIL_AVX 1
#else
#define RIGID_DETAIL_AVX 0
#endif

/// 1 in portable x86-64 builds (a target without AVX, the default of compilers and
/// distributions) with GCC or Clang, unless RIGID_NO_DISPATCH is defined (the CMake option
/// RIGID_BATCH_DISPATCH=OFF): the AVX register kernels of detail/arch/avx.hpp are then
/// compiled as functions of their own for AVX (target attributes) and run where the CPU has
/// AVX, chosen at run time per call (detail/simd/dispatch.hpp; rigid::batch::set_isa). The
/// formulas they call are compiled for the build's target and inlined into them; those pass
/// and return nothing by value (detail/formulas/quaternion.hpp), which is what lets code of the
/// two targets call one another.
#if !defined(__AVX__) && defined(__x86_64__) && defined(__GNUC__) && !defined(RIGID_NO_DISPATCH)
#define RIGID_DETAIL_DISPATCH 1
#else
#define RIGID_DETAIL_DISPATCH 0
#endif

/// 1 where the AVX register kernels are compiled: AVX targets, and portable builds that
/// dispatch to them.
#if RIGID_DETAIL_AVX || RIGID_DETAIL_DISPATCH
#define RIGID_DETAIL_AVX_REGS 1
#else
#define RIGID_DETAIL_AVX_REGS 0
#endif

/// The tiers of the batch kernels whose columns are a few multiply-adds (quaternion products,
/// rotations and transforms of points), chosen here by the target ISA, the one place:
/// - RIGID_DETAIL_COLUMN_REGS (AVX without AVX-512): contiguous columns go through the 256-bit
///   register kernels of detail/arch/avx.hpp, which beat the loop vectoriser's own 256-bit
///   code for the same loop (its transposes take lane-crossing shuffles).
/// - RIGID_DETAIL_COLUMN_LOOP (AVX, with or without AVX-512): the columns the register kernels
///   leave (all of them under AVX-512) take the plain-loop tier (detail/batch/driver.hpp:
///   columns1, columns2, the formula on scalars in a loop over the columns). Under AVX-512
///   the vectoriser fills 512-bit registers with twice the columns of the register kernels,
///   and the plain loop is the faster one; without AVX (SSE2: 2 doubles a register) it does
///   not pay for its transposes, and these kernels are staged through the structure-of-arrays
///   blocks of detail/batch/driver.hpp instead.
/// Under RIGID_DETAIL_DISPATCH the register tier is compiled too and taken where the CPU has
/// AVX (the tiers of an AVX target without AVX-512); what it leaves is staged.
/// The figures behind each choice are in docs/benchmarks.md.
#if (RIGID_DETAIL_AVX && !defined(__AVX512F__)) || RIGID_DETAIL_DISPATCH
#define RIGID_DETAIL_COLUMN_REGS 1
#else
#define RIGID_DETAIL_COLUMN_REGS 0
#endif
/// See RIGID_DETAIL_COLUMN_REGS.
#define RIGID_DETAIL_COLUMN_LOOP RIGID_DETAIL_AVX

/// Forces a lambda inline (after its parameter list): the lane lambdas of the batch kernels
/// are large, and GCC 12 otherwise calls them out of line once per register of lanes.
#if defined(__GNUC__)
#define RIGID_DETAIL_LANES_INLINE __attribute__((always_inline))
#else
#define RIGID_DETAIL_LANES_INLINE
#endif

namespace rigid::detail {

/// Whether SE2's batch compose and transform take the plain column loop for the scalar T:
/// where RIGID_DETAIL_COLUMN_LOOP, and for doubles without AVX too, where 2 lanes a register
/// do not repay staging SE2's short columns; floats (4 lanes) stay staged there. A tier choice
/// as the two macros above (figures in docs/benchmarks.md).
template <class T>
inline constexpr bool se2_plain_loop = RIGID_DETAIL_COLUMN_LOOP || std::is_same_v<T, double>;

/// The constant v in the lane type T: T(v) for a scalar; the SIMD lane types below
/// specialise it, so that the pure-arithmetic series of detail/math.hpp serve scalars and
/// lanes alike.
template <class T>
struct LaneConstant {
  static T of(long double v) noexcept { return constant<T>(v); }
};

/// out = c in out's lane type: T(c) for a scalar (float, double, long double, an autodiff
/// scalar), c in every lane of a SIMD lane type (VecD, VecF, the AVX registers). Through a
/// reference, so that the formulas the dispatched AVX kernels run on 256-bit registers return
/// nothing by value (see detail/formulas/quaternion.hpp).
template <class T>
EIGEN_ALWAYS_INLINE void splat_to(T& out, double c) noexcept {
  if constexpr (std::is_class_v<T> || std::is_floating_point_v<T>) {
    out = static_cast<T>(c);
  } else {
    using S = std::remove_reference_t<decltype(out[0])>;
    for (int i = 0; i < int(sizeof(T) / sizeof(S)); ++i) out[i] = static_cast<S>(c);
  }
}

/// c in x's lane type, as a value (splat_to).
template <class T>
EIGEN_ALWAYS_INLINE T splat_as(const T&, double c) noexcept {
  T out{};
  splat_to(out, c);
  return out;
}

/// The lanes in double: float widened (the polynomials are evaluated in double), double and
/// VecD as they are.
EIGEN_ALWAYS_INLINE double widen(float x) noexcept { return x; }
EIGEN_ALWAYS_INLINE double widen(double x) noexcept { return x; }
EIGEN_ALWAYS_INLINE float lane_abs(float x) noexcept { return std::abs(x); }
EIGEN_ALWAYS_INLINE double lane_abs(double x) noexcept { return std::abs(x); }
EIGEN_ALWAYS_INLINE long double lane_abs(long double x) noexcept { return std::abs(x); }
EIGEN_ALWAYS_INLINE double lane_copysign(double m, double s) noexcept {
  return std::copysign(m, s);
}
/// |x| of a class scalar (an autodiff scalar) by a select on its value.
template <class T, std::enable_if_t<std::is_class_v<T>, int> = 0>
EIGEN_ALWAYS_INLINE T lane_abs(const T& x) noexcept {
  return x < -x ? T(-x) : x;
}

/// m ? a : b, lane by lane for the lane types (a mask m) and for scalars (a bool m). On float
/// and double it selects the bits by an integer mask, so that the compiler cannot turn the
/// select back into a branch (GCC branches on an unpredictable scalar select whose operands
/// are arithmetic results); other scalars (autodiff ones) select as `?:`.
template <class M, class T>
EIGEN_ALWAYS_INLINE T lane_select(const M& m, const T& a, const T& b) noexcept {
  return m ? a : b;
}
/// m ? a : b for a float type F by the bits, Int an unsigned integer of F's size.
template <class Int, class F>
EIGEN_ALWAYS_INLINE F bit_select(bool m, F a, F b) noexcept {
  static_assert(sizeof(Int) == sizeof(F), "an integer of the float's size");
  Int ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  const Int k = Int(0) - Int(m);  // all ones or zero
  const Int r = (ia & k) | (ib & ~k);
  F out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}
EIGEN_ALWAYS_INLINE double lane_select(bool m, double a, double b) noexcept {
  return bit_select<std::uint64_t>(m, a, b);
}
EIGEN_ALWAYS_INLINE float lane_select(bool m, float a, float b) noexcept {
  return bit_select<std::uint32_t>(m, a, b);
}

#if RIGID_DETAIL_VECTOR_EXT
/// Lanes of VecD: 4 under AVX, else 2 (SSE2, NEON; plain scalar code elsewhere).
#if RIGID_DETAIL_AVX
inline constexpr int kVecLanes = 4;
#else
inline constexpr int kVecLanes = 2;
#endif
typedef double VecD __attribute__((vector_size(8 * kVecLanes)));
typedef long long VecL __attribute__((vector_size(8 * kVecLanes)));
/// kVecLanes floats, which widen to one VecD (the polynomials run in double, as for float
/// scalars) and narrow back.
typedef float VecF __attribute__((vector_size(4 * kVecLanes)));
typedef int VecI __attribute__((vector_size(4 * kVecLanes)));

EIGEN_ALWAYS_INLINE VecD splat(double c) noexcept {
  VecD v{};  // (not VecD{} + c, which turns -0.0 into +0.0)
  splat_to(v, c);
  return v;
}
EIGEN_ALWAYS_INLINE VecD vload(const double* p) noexcept {
  VecD v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
EIGEN_ALWAYS_INLINE void vstore(double* p, VecD v) noexcept { __builtin_memcpy(p, &v, sizeof v); }
EIGEN_ALWAYS_INLINE VecF vload(const float* p) noexcept {
  VecF v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
EIGEN_ALWAYS_INLINE void vstore(float* p, VecF v) noexcept { __builtin_memcpy(p, &v, sizeof v); }

EIGEN_ALWAYS_INLINE VecD widen(VecD x) noexcept { return x; }
EIGEN_ALWAYS_INLINE VecD widen(VecF x) noexcept { return __builtin_convertvector(x, VecD); }
EIGEN_ALWAYS_INLINE VecD lane_abs(VecD x) noexcept {
  return reinterpret_cast<VecD>(reinterpret_cast<VecL>(x) & ~reinterpret_cast<VecL>(splat(-0.0)));
}
EIGEN_ALWAYS_INLINE VecF lane_abs(VecF x) noexcept {
  return reinterpret_cast<VecF>(reinterpret_cast<VecI>(x) &
                                ~reinterpret_cast<VecI>(splat_as(VecF{}, -0.0)));
}
EIGEN_ALWAYS_INLINE VecD lane_copysign(VecD m, VecD s) noexcept {
  const VecL sign = reinterpret_cast<VecL>(splat(-0.0));
  return reinterpret_cast<VecD>((reinterpret_cast<VecL>(lane_abs(m))) |
                                (reinterpret_cast<VecL>(s) & sign));
}

/// The series constants in the lane types: rounded once to the lane's scalar, as T(v).
template <>
struct LaneConstant<VecD> {
  static VecD of(long double v) noexcept { return splat(static_cast<double>(v)); }
};
template <>
struct LaneConstant<VecF> {
  static VecF of(long double v) noexcept {
    const float f = static_cast<float>(v);
    VecF r{};
    for (int i = 0; i < kVecLanes; ++i) r[i] = f;
    return r;
  }
};
#endif

/// The scalar of a lane type: float, double, or the scalar of VecD and VecF.
template <class V>
struct lane_scalar {
  using type = V;
};
#if RIGID_DETAIL_VECTOR_EXT
template <>
struct lane_scalar<VecD> {
  using type = double;
};
template <>
struct lane_scalar<VecF> {
  using type = float;
};
#endif
template <class V>
using lane_scalar_t = typename lane_scalar<V>::type;

/// The inverse of widen for the lane type V: a double (or VecD) result of the double
/// polynomials rounded to V's lanes (float, VecF), or kept (double, VecD).
template <class V, class W>
EIGEN_ALWAYS_INLINE V narrow(W x) noexcept {
  if constexpr (std::is_same_v<V, W>) {
    return x;
#if RIGID_DETAIL_VECTOR_EXT
  } else if constexpr (std::is_same_v<V, VecF>) {
    return __builtin_convertvector(x, VecF);
#endif
  } else {
    return static_cast<V>(x);
  }
}

/// Lanes j.. of the array p as the lane type V (one scalar when V is the scalar T).
template <class V, class T>
EIGEN_ALWAYS_INLINE V ld(const T* p, int j) noexcept {
  if constexpr (std::is_same_v<V, T>) {
    return p[j];
  } else {
    return vload(p + j);
  }
}
/// Writes the lanes v to p[j..].
template <class V, class T>
EIGEN_ALWAYS_INLINE void st(T* p, int j, V v) noexcept {
  if constexpr (std::is_same_v<V, T>) {
    p[j] = v;
  } else {
    vstore(p + j, v);
  }
}

}  // namespace rigid::detail
