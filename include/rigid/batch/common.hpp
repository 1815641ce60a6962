/// @file
/// rigid::batch — the array types and traits shared by the kernels of every group (see
/// rigid/batch.hpp for the layout of the arrays and how the kernels work).
#pragma once

#include <Eigen/Core>
#include <string>

#include "rigid/common.hpp"
#include "rigid/detail/simd/dispatch.hpp"
#include "rigid/detail/traits.hpp"

namespace rigid::batch {

/// @addtogroup batch
/// @{

/// A read-only K x N array (one element per column, contiguous columns, any outer stride).
template <class T, int K>
using In =
    Eigen::Ref<const Eigen::Matrix<typename detail::non_deduced<T>::type, K, Eigen::Dynamic>>;
/// A writable K x N array (one element per column, contiguous columns, any outer stride).
template <class T, int K>
using Out = Eigen::Ref<Eigen::Matrix<typename detail::non_deduced<T>::type, K, Eigen::Dynamic>>;

/// What the kernels read of a group or angle type G: its scalar, the number of stored
/// scalars per element (`params`, G::num_parameters) and of tangent coordinates (`dof`,
/// G::DoF), the vocabulary of SO3, SE3 and Euler themselves.
template <class G>
struct traits {
  /// The scalar type (float or double).
  using Scalar = typename G::Scalar;
  /// Stored scalars per element: the rows K of G's array (4 for SO3, 7 for SE3, 3 for Euler).
  static constexpr int params = G::num_parameters;
  /// Tangent coordinates per element: the rows of its tangent array (3 for SO3, 6 for SE3).
  static constexpr int dof = G::DoF;
};

/// The scalar type of G (traits<G>::Scalar).
template <class G>
using scalar_t = typename traits<G>::Scalar;

/// The register code of the batch kernels, lowest first: `baseline`, the build target's own
/// (SSE2 on x86-64); `avx`, the 256-bit AVX register kernels of the few-multiply-add kernels
/// (SO3 compose, rotate, inverse, normalize, quaternion -> matrix; SE3 transform). A build for
/// an AVX target (-mavx, -march=...) has them compiled in; a portable x86-64 build with GCC or
/// Clang (no -march, the default; the CMake option RIGID_BATCH_DISPATCH, on by default)
/// compiles them as well and runs them where the CPU has AVX. Every level gives the same results,
/// bit for bit, wherever the build does not contract multiply-adds.
enum class Isa { baseline = detail::kIsaBaseline, avx = detail::kIsaAvx };

/// The highest Isa that this build can run on this CPU.
inline Isa supported_isa() noexcept { return static_cast<Isa>(detail::isa_supported()); }

/// The Isa that the batch kernels run at now: supported_isa(), unless lowered by set_isa or,
/// in a build that dispatches, by the environment variable RIGID_BATCH_ISA (`baseline` or
/// `avx`), read at the first batch call. Throws std::invalid_argument, naming the value, if
/// that variable (and no set_isa call since) asks for an unknown level or one this CPU cannot
/// run; the kernels then run at baseline.
inline Isa active_isa() {
  if (!detail::isa_set_by_call().load(std::memory_order_relaxed)) {
    std::string error;
    detail::isa_from_environment(&error);
    if (!error.empty()) RIGID_THROW(std::invalid_argument, "rigid::batch::active_isa: " + error);
  }
  return static_cast<Isa>(detail::isa_active());
}

/// Makes the batch kernels run at `isa` from now on, in every thread (for tests and
/// comparisons; the default is the best), overriding RIGID_BATCH_ISA. Throws
/// std::invalid_argument if this CPU cannot run it, or if the build has one level only (no
/// dispatch) and `isa` is not that one.
inline void set_isa(Isa isa) {
  const int level = static_cast<int>(isa);
  detail::check_isa(level, "rigid::batch::set_isa");
  detail::isa_choice().store(level, std::memory_order_relaxed);
  detail::isa_set_by_call().store(true, std::memory_order_relaxed);
}

/// @}

}  // namespace rigid::batch
