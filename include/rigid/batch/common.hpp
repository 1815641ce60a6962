/// @file
/// rigid::batch — the array types and traits shared by the kernels of every group (see
/// rigid/batch.hpp for the layout of the arrays and how the kernels work).
#pragma once

#include <Eigen/Core>

#include "rigid/common.hpp"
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

/// @}

}  // namespace rigid::batch
