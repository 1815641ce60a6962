/// @file
/// rigid::ScrewChain — forward kinematics of serial chains as a product of exponentials.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid/common.hpp"
#include "rigid/se3.hpp"

namespace rigid {

/// @addtogroup kinematics
/// @{

template <class T>
class ScrewChain;

/// ScrewChain over double and over float.
///@{
using ScrewChaind = ScrewChain<double>;
using ScrewChainf = ScrewChain<float>;
///@}

namespace detail {
/// axis / |axis|; throws std::invalid_argument naming `fn` for a zero or non-finite axis.
template <class OtherDerived>
Vector3<typename OtherDerived::Scalar> unit_axis(const Eigen::MatrixBase<OtherDerived>& axis,
                                                 const char* fn) {
  using T = typename OtherDerived::Scalar;
  using std::isfinite;
  static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 1,
                "the axis is a 3-vector");
  const T n = stable_norm3(T(axis(0)), T(axis(1)), T(axis(2)));
  if (!isfinite(n) || !(n > T(0)))
    RIGID_THROW(std::invalid_argument,
                std::string("rigid::") + fn +
                    ": the axis is zero or not finite; expected a non-zero finite "
                    "3-vector");
  return axis / n;
}
}  // namespace detail

/// The unit screw axis of a revolute joint turning about the line through `point` with
/// direction `axis` (right-hand rule; normalised here): S = (-u x q, u) = (q x u, u) with
/// u = axis/|axis|, q = point, both in the space frame at the home configuration. exp(S theta)
/// rotates by theta radians about that line. Throws std::invalid_argument for a zero or
/// non-finite axis or a non-finite point.
template <class DerivedA, class PointDerived>
Vector6<typename DerivedA::Scalar> revolute_screw(const Eigen::MatrixBase<DerivedA>& axis,
                                                  const Eigen::MatrixBase<PointDerived>& point) {
  using T = typename DerivedA::Scalar;
  static_assert(PointDerived::RowsAtCompileTime == 3 && PointDerived::ColsAtCompileTime == 1,
                "the point is a 3-vector");
  const Vector3<T> u = detail::unit_axis(axis, "revolute_screw");
  const Vector3<T> q = point;
  if (!q.allFinite())
    RIGID_THROW(
        std::invalid_argument,
        "rigid::revolute_screw: the point has a non-finite entry; expected a finite point on the "
        "joint axis");
  return detail::stack(q.cross(u), u);
}

/// The unit screw axis of a prismatic joint sliding along `axis` (normalised here):
/// S = (u, 0), u = axis/|axis|; exp(S d) translates by d u. Throws std::invalid_argument for a
/// zero or non-finite axis.
template <class DerivedA>
Vector6<typename DerivedA::Scalar> prismatic_screw(const Eigen::MatrixBase<DerivedA>& axis) {
  using T = typename DerivedA::Scalar;
  return detail::stack(detail::unit_axis(axis, "prismatic_screw"), Vector3<T>::Zero());
}

/// The unit screw axis of a helical joint: rotation about the line through `point` along
/// `axis` with `pitch` (translation per radian along the axis): S = (q x u + pitch u, u).
/// pitch = 0 is revolute_screw. Throws as revolute_screw, and for a non-finite pitch.
template <class DerivedA, class PointDerived>
Vector6<typename DerivedA::Scalar> helical_screw(const Eigen::MatrixBase<DerivedA>& axis,
                                                 const Eigen::MatrixBase<PointDerived>& point,
                                                 typename DerivedA::Scalar pitch) {
  using std::isfinite;
  if (!isfinite(pitch))
    RIGID_THROW(
        std::invalid_argument,
        "rigid::helical_screw: the pitch is not finite; expected a finite pitch (length per "
        "radian)");
  Vector6<typename DerivedA::Scalar> s = revolute_screw(axis, point);
  s.template head<3>() += pitch * s.template tail<3>();
  return s;
}

/// A serial chain in product-of-exponentials form (Brockett; Lynch & Park, "Modern Robotics"
/// ch. 4-5): screw axes S_1..S_n in the space frame at the home configuration and the home
/// pose M of the end effector. Joint values q give
///
///     T(q) = exp(S_1 q_1) ... exp(S_n q_n) M,
///
/// the space Jacobian J_s (column i = Ad_{exp(S_1 q_1) ... exp(S_{i-1} q_{i-1})} S_i, so that
/// the spatial twist vee(Tdot T^-1) = J_s qdot) and the body Jacobian J_b = Ad_{T^-1} J_s
/// (vee(T^-1 Tdot) = J_b qdot). Twists are ordered (v, w).
template <class T>
class ScrewChain {
 public:
  /// The scalar type.
  using Scalar = T;
  /// A 6-vector over T: a screw axis or twist (v, w), linear part first.
  using Vector6 = rigid::Vector6<T>;
  /// Screw axes as columns (6 x n).
  using Screws = Eigen::Matrix<T, 6, Eigen::Dynamic>;
  /// A chain Jacobian (6 x n).
  using Jacobian = Eigen::Matrix<T, 6, Eigen::Dynamic>;
  /// Joint values q (n; radians for revolute joints, metres for prismatic ones).
  using Joints = Eigen::Matrix<T, Eigen::Dynamic, 1>;

  /// A chain without joints whose end effector stays at the identity.
  ScrewChain() = default;

  /// From the space-frame screw axes (the columns of `space_screws`) and the home pose.
  /// Screws are normally unit (|w| = 1, or w = 0 and |v| = 1: see revolute_screw and
  /// prismatic_screw) so that joint values are radians and lengths, but any twist is accepted
  /// (e.g. a gear ratio); the Jacobians hold for any. Throws std::invalid_argument for a
  /// non-finite screw or a matrix without 6 rows.
  template <class OtherDerived>
  ScrewChain(const Eigen::MatrixBase<OtherDerived>& space_screws, const SE3<T>& home)
      : screws_(checked_rows(space_screws)), home_(home) {
    validate();
  }
  /// As above, from a list of screw axes.
  ScrewChain(const std::vector<Vector6>& space_screws, const SE3<T>& home)
      : screws_(6, static_cast<Eigen::Index>(space_screws.size())), home_(home) {
    for (std::size_t i = 0; i < space_screws.size(); ++i)
      screws_.col(static_cast<Eigen::Index>(i)) = space_screws[i];
    validate();
  }

  /// Number of joints n.
  Eigen::Index num_joints() const noexcept { return screws_.cols(); }
  /// The screw axes in the space frame (6 x n).
  const Screws& space_screws() const noexcept { return screws_; }
  /// The screw axes in the end-effector frame at home, B_i = Ad_{M^-1} S_i (6 x n), so that
  /// T(q) = M exp(B_1 q_1) ... exp(B_n q_n).
  Screws body_screws() const {
    const SE3<T> m_inv = home_.inverse();
    Screws b(6, num_joints());
    for (Eigen::Index i = 0; i < num_joints(); ++i) b.col(i) = m_inv.apply_adjoint(screws_.col(i));
    return b;
  }
  /// The home pose M = T(0).
  const SE3<T>& home() const noexcept { return home_; }

  /// Forward kinematics T(q) = exp(S_1 q_1) ... exp(S_n q_n) M. Throws std::invalid_argument
  /// unless q is a vector of n joint values.
  template <class OtherDerived>
  SE3<T> forward(const Eigen::MatrixBase<OtherDerived>& q) const {
    check_joints(q, "forward");
    SE3<T> t;
    for (Eigen::Index i = 0; i < num_joints(); ++i)
      t *= SE3<T>::exp(Vector6(screws_.col(i) * T(q(i))));
    return t * home_;
  }

  /// Space Jacobian J_s(q) (6 x n): column i is Ad_{exp(S_1 q_1) ... exp(S_{i-1} q_{i-1})} S_i,
  /// the i-th joint's screw carried to the current configuration; vee(Tdot T^-1) = J_s qdot.
  /// Throws std::invalid_argument unless q has n entries.
  template <class OtherDerived>
  Jacobian space_jacobian(const Eigen::MatrixBase<OtherDerived>& q) const {
    check_joints(q, "space_jacobian");
    SE3<T> t;
    return space_jacobian_and_product(q, t);
  }

  /// Body Jacobian J_b(q) = Ad_{T(q)^-1} J_s(q) (6 x n): vee(T^-1 Tdot) = J_b qdot, the twist
  /// in the end-effector frame. Throws std::invalid_argument unless q has n entries.
  template <class OtherDerived>
  Jacobian body_jacobian(const Eigen::MatrixBase<OtherDerived>& q) const {
    check_joints(q, "body_jacobian");
    SE3<T> t;
    Jacobian j = space_jacobian_and_product(q, t);
    const SE3<T> t_inv = (t * home_).inverse();
    for (Eigen::Index i = 0; i < num_joints(); ++i) j.col(i) = t_inv.apply_adjoint(j.col(i));
    return j;
  }

 private:
  // J_s(q), and t = exp(S_1 q_1) ... exp(S_n q_n), which body_jacobian needs as well:
  // column i is the i-th screw carried by the product of the joints before it.
  template <class OtherDerived>
  Jacobian space_jacobian_and_product(const Eigen::MatrixBase<OtherDerived>& q, SE3<T>& t) const {
    Jacobian j(6, num_joints());
    t = SE3<T>();
    for (Eigen::Index i = 0; i < num_joints(); ++i) {
      const Vector6 s = screws_.col(i);
      j.col(i) = t.apply_adjoint(s);
      t *= SE3<T>::exp(Vector6(s * T(q(i))));
    }
    return j;
  }

  template <class OtherDerived>
  static const Eigen::MatrixBase<OtherDerived>& checked_rows(
      const Eigen::MatrixBase<OtherDerived>& s) {
    static_assert(
        OtherDerived::RowsAtCompileTime == 6 || OtherDerived::RowsAtCompileTime == Eigen::Dynamic,
        "the screws are the columns of a 6 x n matrix");
    if (s.rows() != 6) {
      std::ostringstream os;
      os << "rigid::ScrewChain: the screw matrix is " << s.rows() << "x" << s.cols()
         << "; expected 6 rows (one screw axis (v, w) per column)";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    return s;
  }

  void validate() const {
    for (Eigen::Index i = 0; i < num_joints(); ++i)
      if (!screws_.col(i).allFinite()) {
        std::ostringstream os;
        os << "rigid::ScrewChain: screw " << i
           << " has a non-finite entry (NaN or inf); expected a finite twist (v, w)";
        RIGID_THROW(std::invalid_argument, os.str());
      }
  }

  template <class OtherDerived>
  void check_joints(const Eigen::MatrixBase<OtherDerived>& q, const char* fn) const {
    if (q.cols() != 1 || q.rows() != num_joints()) {
      std::ostringstream os;
      os << "rigid::ScrewChain::" << fn << ": got " << q.rows() << "x" << q.cols()
         << " joint values; expected a vector of " << num_joints() << " (one per joint)";
      RIGID_THROW(std::invalid_argument, os.str());
    }
  }

  Screws screws_;
  SE3<T> home_;
};

/// @}

}  // namespace rigid
