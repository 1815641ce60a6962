/// @file
/// rigid::Euler — Euler angles of the 12 intrinsic axis sequences, with honest gimbal lock.
///
/// Convention (binding, docs/conventions.md): an intrinsic sequence a-b-c (rotations about the
/// moving axes) with angles (al, be, ga) is the rotation R = R_a(al) R_b(be) R_c(ga); angles are
/// stored and passed in sequence order. Tait-Bryan sequences have three distinct axes, proper
/// Euler sequences repeat the first axis last. The principal solution has al, ga in (-pi, pi]
/// and be in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper), as SciPy's
/// `Rotation.as_euler` for upper-case sequences. At gimbal lock (be = +-pi/2, or be in {0, pi})
/// the principal solution sets ga = 0 and puts the free angle into al.
///
/// One mechanism serves all 12 sequences. With i, j the first two axes, k = 3 - i - j the
/// remaining one and e = +1 if (i, j, k) is a cyclic permutation of (x, y, z), else -1, the
/// rotation P = [e_i, e_j, e k] (columns) carries the reference sequences onto the sequence:
///
///     Tait-Bryan:  R_i(al) R_j(be) R_k(ga) = P R_x(al) R_y(be) R_z(e ga) P^T,
///     proper:      R_i(al) R_j(be) R_i(ga) = P R_x(al) R_y(be) R_x(ga) P^T.
///
/// Every formula is written once for x-y-z / x-y-x; the axis permutation and the signs are
/// compile-time constants that the compiler folds away, so that e.g. EulerZXY compiles to the
/// same code as a hand-written Z-X-Y closed form.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rigid/common.hpp"
#include "rigid/detail/errors.hpp"
#include "rigid/detail/formulas/euler.hpp"
#include "rigid/detail/io.hpp"
#include "rigid/detail/simd/trig.hpp"
#include "rigid/quaternion.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup euler
/// @{

/// Axis indices for the Euler template arguments: Euler<T, axis::z, axis::x, axis::y>.
namespace axis {
/// The x axis.
inline constexpr int x = 0;
/// The y axis.
inline constexpr int y = 1;
/// The z axis.
inline constexpr int z = 2;
}  // namespace axis

template <class T, int A0, int A1, int A2>
class Euler;

// Tait-Bryan sequences (three distinct axes): be in [-pi/2, pi/2], locked at be = +-pi/2.
/// The 12 sequences over the scalar T, named in sequence order. EulerZXY<T> is
/// Euler<T, 2, 0, 1>: R = Rz(al) Rx(be) Ry(ga). Tait-Bryan (three distinct axes: XYZ, XZY,
/// YXZ, YZX, ZXY, ZYX): be in [-pi/2, pi/2], locked at be = +-pi/2. Proper (first axis =
/// last: XYX, XZX, YXY, YZY, ZXZ, ZYZ): be in [0, pi], locked at be = 0 and pi.
///@{
template <class T>
using EulerXYZ = Euler<T, 0, 1, 2>;
template <class T>
using EulerXZY = Euler<T, 0, 2, 1>;
template <class T>
using EulerYXZ = Euler<T, 1, 0, 2>;
template <class T>
using EulerYZX = Euler<T, 1, 2, 0>;
template <class T>
using EulerZXY = Euler<T, 2, 0, 1>;
template <class T>
using EulerZYX = Euler<T, 2, 1, 0>;
// Proper Euler sequences (first axis = last axis): be in [0, pi], locked at be = 0 and pi.
template <class T>
using EulerXYX = Euler<T, 0, 1, 0>;
template <class T>
using EulerXZX = Euler<T, 0, 2, 0>;
template <class T>
using EulerYXY = Euler<T, 1, 0, 1>;
template <class T>
using EulerYZY = Euler<T, 1, 2, 1>;
template <class T>
using EulerZXZ = Euler<T, 2, 0, 2>;
template <class T>
using EulerZYZ = Euler<T, 2, 1, 2>;
///@}

/// The 12 sequences over double.
///@{
using EulerXYZd = EulerXYZ<double>;
using EulerXZYd = EulerXZY<double>;
using EulerYXZd = EulerYXZ<double>;
using EulerYZXd = EulerYZX<double>;
using EulerZXYd = EulerZXY<double>;
using EulerZYXd = EulerZYX<double>;
using EulerXYXd = EulerXYX<double>;
using EulerXZXd = EulerXZX<double>;
using EulerYXYd = EulerYXY<double>;
using EulerYZYd = EulerYZY<double>;
using EulerZXZd = EulerZXZ<double>;
using EulerZYZd = EulerZYZ<double>;
///@}

/// The 12 sequences over float.
///@{
using EulerXYZf = EulerXYZ<float>;
using EulerXZYf = EulerXZY<float>;
using EulerYXZf = EulerYXZ<float>;
using EulerYZXf = EulerYZX<float>;
using EulerZXYf = EulerZXY<float>;
using EulerZYXf = EulerZYX<float>;
using EulerXYXf = EulerXYX<float>;
using EulerXZXf = EulerXZX<float>;
using EulerYXYf = EulerYXY<float>;
using EulerYZYf = EulerYZY<float>;
using EulerZXZf = EulerZXZ<float>;
using EulerZYZf = EulerZYZ<float>;
///@}

namespace detail {

/// Per-sequence named accessors; the primary template has none.
template <class Derived, class T, int A0, int A1, int A2>
class EulerNamedAngles {};

/// Roll (about x), pitch (about y) and yaw (about z) for the two sequences that have them;
/// Roll, Pitch, Yaw are their positions in the stored sequence order.
template <class Derived, class T, int Roll, int Pitch, int Yaw>
class EulerRollPitchYaw {
 public:
  /// Roll: the angle about x, in radians.
  T roll() const noexcept { return d().angles()[Roll]; }
  /// Pitch: the angle about y, in radians.
  T pitch() const noexcept { return d().angles()[Pitch]; }
  /// Yaw: the angle about z, in radians.
  T yaw() const noexcept { return d().angles()[Yaw]; }

  /// The angles as (roll, pitch, yaw) = (phi, theta, psi), the order of code that keeps
  /// "rpy" vectors (not the stored sequence order).
  Vector3<T> roll_pitch_yaw() const noexcept { return Vector3<T>(roll(), pitch(), yaw()); }

  /// From (roll, pitch, yaw) = (phi, theta, psi) in radians: the same rotation as the
  /// sequence-order constructor with the angles permuted. Throws std::invalid_argument for a
  /// non-finite angle.
  static Derived from_roll_pitch_yaw(T roll, T pitch, T yaw) {
    T a[3];
    a[Roll] = roll;
    a[Pitch] = pitch;
    a[Yaw] = yaw;
    return Derived(a[0], a[1], a[2]);
  }

  /// The body rate matrix with its columns in (roll, pitch, yaw) order:
  /// w_b = E * (phi_dot, theta_dot, psi_dot). For Z-X-Y this is the lecture notes' matrix
  /// [[c th, 0, -c ph s th], [0, 1, s ph], [s th, 0, c ph c th]].
  Matrix3<T> body_rate_matrix_rpy() const noexcept {
    const Matrix3<T> e = d().body_rate_matrix();
    Matrix3<T> out;
    out.col(0) = e.col(Roll);
    out.col(1) = e.col(Pitch);
    out.col(2) = e.col(Yaw);
    return out;
  }

  /// Body angular velocity w_b = vee(R^T Rdot) from the rates (phi_dot, theta_dot, psi_dot).
  Vector3<T> body_angular_velocity_rpy(const Vector3<T>& rpy_rates) const noexcept {
    return d().body_angular_velocity(to_sequence_order(rpy_rates));
  }

  /// The rates (phi_dot, theta_dot, psi_dot) from the body angular velocity; throws
  /// std::domain_error at the singularity, as `angle_rates_from_body`.
  Vector3<T> rpy_rates_from_body(const Vector3<T>& w_b, T tol = Derived::lock_tolerance()) const {
    const Vector3<T> r = d().angle_rates_from_body(w_b, tol);
    return Vector3<T>(r[Roll], r[Pitch], r[Yaw]);
  }

 private:
  const Derived& d() const noexcept { return static_cast<const Derived&>(*this); }
  static Vector3<T> to_sequence_order(const Vector3<T>& rpy) noexcept {
    Vector3<T> s;
    s[Roll] = rpy[0];
    s[Pitch] = rpy[1];
    s[Yaw] = rpy[2];
    return s;
  }
};

/// Z-X-Y (the headline, Mellinger & Kumar): R = Rz(psi) Rx(phi) Ry(theta), stored as
/// (yaw psi, roll phi, pitch theta).
template <class Derived, class T>
class EulerNamedAngles<Derived, T, 2, 0, 1> : public EulerRollPitchYaw<Derived, T, 1, 2, 0> {};

/// Z-Y-X (aerospace yaw-pitch-roll; ROS's RPY): R = Rz(psi) Ry(theta) Rx(phi), stored as
/// (yaw psi, pitch theta, roll phi).
template <class Derived, class T>
class EulerNamedAngles<Derived, T, 2, 1, 0> : public EulerRollPitchYaw<Derived, T, 2, 1, 0> {};

}  // namespace detail

/// Euler angles of the intrinsic sequence A0-A1-A2 (0 = x, 1 = y, 2 = z):
/// R = R_A0(al) R_A1(be) R_A2(ga), rotations about the moving (body) axes, angles in radians
/// stored in sequence order (al, be, ga). The rotation maps body coordinates into the
/// reference frame (R_ab with a = reference, b = body). The 12 valid sequences have aliases
/// EulerXYZ ... EulerZYZ (and ...d, ...f). Any finite angles are accepted; the factories
/// `from_matrix`, `from_quaternion`, `from_so3` return the principal solution (see the header
/// comment), flagged by `is_gimbal_locked()` at the lock.
///
/// The two sequences with named angles, Z-X-Y (`R = Rz(yaw) Rx(roll) Ry(pitch)`, stored as
/// (yaw, roll, pitch)) and Z-Y-X (`R = Rz(yaw) Ry(pitch) Rx(roll)`, stored as (yaw, pitch,
/// roll)), also have, in radians and rad/s, with roll about x, pitch about y, yaw about z:
/// - `roll()`, `pitch()`, `yaw()`: the angles by name;
/// - `roll_pitch_yaw()`: the angles as (roll, pitch, yaw), not in the stored order;
/// - `static from_roll_pitch_yaw(roll, pitch, yaw)`: the same rotation as the sequence-order
///   constructor with the angles permuted (throws std::invalid_argument for a non-finite angle);
/// - `body_rate_matrix_rpy()`: `body_rate_matrix()` with its columns in (roll, pitch, yaw)
///   order, `w_b = E (roll_dot, pitch_dot, yaw_dot)`; for Z-X-Y,
///   `E = [[c th, 0, -c ph s th], [0, 1, s ph], [s th, 0, c ph c th]]` (ph = roll, th = pitch);
/// - `body_angular_velocity_rpy(rates)`: `w_b = vee(R^T Rdot)` from the (roll, pitch, yaw)
///   rates;
/// - `rpy_rates_from_body(w_b, tol = lock_tolerance())`: the (roll, pitch, yaw) rates from
///   `w_b`; throws std::domain_error at gimbal lock, as `angle_rates_from_body`.
template <class T, int A0, int A1, int A2>
class Euler : public detail::EulerNamedAngles<Euler<T, A0, A1, A2>, T, A0, A1, A2> {
  using Axes = detail::EulerAxes<A0, A1, A2>;
  static_assert(A0 >= 0 && A0 <= 2 && A1 >= 0 && A1 <= 2 && A2 >= 0 && A2 <= 2,
                "rigid::Euler: axis indices must be 0 (x), 1 (y) or 2 (z)");
  static_assert(A0 != A1 && A1 != A2,
                "rigid::Euler: consecutive axes must differ (e.g. ZZX is not an Euler sequence)");

  static constexpr int i_ = Axes::i;
  static constexpr int j_ = Axes::j;
  static constexpr int k_ = Axes::k;
  static constexpr int par_ = Axes::parity;
  static constexpr int third_sign_ = Axes::third_sign;

 public:
  /// The scalar type.
  using Scalar = T;
  /// A 3-vector over T (the angles, angular velocities).
  using Vector3 = rigid::Vector3<T>;
  /// A 3x3 matrix over T (rotation and rate matrices).
  using Matrix3 = rigid::Matrix3<T>;
  /// Degrees of freedom (the rotation's) and number of stored scalars (the three angles).
  ///@{
  static constexpr int DoF = 3;
  static constexpr int num_parameters = 3;
  ///@}

  /// The axis sequence (0 = x, 1 = y, 2 = z).
  ///@{
  static constexpr int axis0 = A0;
  static constexpr int axis1 = A1;
  static constexpr int axis2 = A2;
  ///@}
  /// True for proper Euler sequences (A0 = A2: be in [0, pi]), false for Tait-Bryan
  /// (be in [-pi/2, pi/2]).
  static constexpr bool is_proper = Axes::proper;

  /// The intrinsic sequence as upper-case letters, e.g. "ZXY" (SciPy's notation).
  static constexpr const char* name() noexcept { return Axes::name; }
  /// The equivalent extrinsic sequence (fixed axes, applied in this order) as lower-case
  /// letters, e.g. "yxz" for ZXY: the intrinsic a-b-c equals the extrinsic c-b-a.
  static constexpr const char* extrinsic_name() noexcept { return Axes::extrinsic_name; }

  /// All angles zero: the identity rotation.
  Euler() noexcept : angles_(T(0), T(0), T(0)) {}

  /// Angles (al, be, ga) in sequence order, radians, any finite values (not necessarily
  /// principal): R = R_A0(al) R_A1(be) R_A2(ga). Throws std::invalid_argument for a
  /// non-finite angle.
  Euler(T al, T be, T ga) : angles_(al, be, ga) { check_finite("Euler"); }

  /// Angles (al, be, ga) in sequence order, as the three-angle constructor.
  explicit Euler(const Vector3& angles) : angles_(angles) { check_finite("Euler"); }

  /// From the angles of the equivalent extrinsic sequence `extrinsic_name()` (rotations
  /// about the fixed reference axes A2, then A1, then A0), in that order: e0 about A2
  /// (applied first), e1 about A1, e2 about A0 (applied last). R = R_A0(e2) R_A1(e1) R_A2(e0),
  /// i.e. the intrinsic angles are (e2, e1, e0). Example: EulerZYX::from_extrinsic(ax, ay, az)
  /// is the extrinsic x-y-z rotation (SciPy's from_euler("xyz", ...), lower case).
  /// Throws std::invalid_argument for a non-finite angle.
  static Euler from_extrinsic(T e0, T e1, T e2) { return Euler(e2, e1, e0); }

  /// The angles of the equivalent extrinsic sequence `extrinsic_name()`, in its order:
  /// (ga, be, al), the stored angles reversed (see `from_extrinsic`). At gimbal lock
  /// (`is_gimbal_locked()`) the extrinsic principal solution follows SciPy's as_euler for
  /// lower-case sequences: the last angle of the extrinsic sequence is 0 and the free angle is
  /// the first, i.e. (ga', be, 0) with ga' the intrinsic third angle that gives the same
  /// rotation with al = 0 (Tait-Bryan ga + e s al, s = sign be; proper ga + s al, s = sign
  /// cos be; wrapped into (-pi, pi]). Example: EulerZYX (35, 90, 45) degrees, the extrinsic
  /// x-y-z (45, 90, 35), gives (10, 90, 0).
  Vector3 to_extrinsic() const noexcept {
    if (!is_gimbal_locked()) return Vector3(angles_[2], angles_[1], angles_[0]);
    using std::cos;
    const T s = (is_proper ? cos(angles_[1]) : angles_[1]) >= T(0) ? T(1) : T(-1);
    const T k = is_proper ? s : T(par_ * s);
    return Vector3(detail::wrap_angle(T(angles_[2] + k * angles_[0])), angles_[1], T(0));
  }

  /// The principal angles of a rotation matrix R (R_ab: body to reference). Validates as
  /// SO3::from_matrix (detail::check_rotation_matrix): throws std::invalid_argument unless
  /// every entry is finite and R is within tol of a rotation (default sqrt(epsilon): 1.5e-8
  /// double, 3.5e-4 float), which rules out det R = -1. See `from_matrix_unchecked` for the
  /// method.
  template <class OtherDerived>
  static Euler from_matrix(const Eigen::MatrixBase<OtherDerived>& r,
                           T tol = default_tolerance<T>()) {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "from_matrix takes a 3x3 matrix");
    const auto& m = r.eval();
    detail::check_rotation_matrix(m, tol, Axes::from_matrix_name);
    return from_matrix_unchecked(m);
  }
  /// As from_matrix without exceptions: the principal angles, or an empty optional when R
  /// fails the test of from_matrix (non-finite, not orthonormal within tol, a reflection).
  template <class OtherDerived>
  static std::optional<Euler> try_from_matrix(const Eigen::MatrixBase<OtherDerived>& r,
                                              T tol = default_tolerance<T>()) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "try_from_matrix takes a 3x3 matrix");
    const auto& m = r.eval();
    if (!detail::is_rotation_matrix(m, tol)) return std::nullopt;
    return from_matrix_unchecked(m);
  }

  /// The principal angles of a matrix assumed to be a rotation (not checked; noexcept).
  /// With M = P^T R P (R in the reference sequence's axes, see the header comment) and
  /// g = e ga the reference third angle: Tait-Bryan (x-y-z) be = atan2(M02, hypot(M00, M01)),
  /// g = atan2(-M01, M00), and the combination that stays determined at the lock,
  /// g + s al = atan2(M10 + s M21, M11 - s M20) with s = sign M02, from entries of size
  /// 1 + |sin be| >= 1; proper (x-y-x) be = atan2(hypot(M01, M02), M00), ga = atan2(M01, M02),
  /// al + s ga = atan2(M21 - s M12, M11 + s M22), s = sign M00. No asin/acos: the angles
  /// reproduce R to a few ulp up to the lock, even for matrices whose small entries carry
  /// absolute rounding. At the lock (the returned be within lock_tolerance() of it) ga = 0.
  /// Precondition: R is a rotation to within rounding (use from_matrix to check).
  template <class OtherDerived>
  static Euler from_matrix_unchecked(const Eigen::MatrixBase<OtherDerived>& r) noexcept {
    static_assert(OtherDerived::RowsAtCompileTime == 3 && OtherDerived::ColsAtCompileTime == 3,
                  "from_matrix_unchecked takes a 3x3 matrix");
    using std::sqrt;
    const T m00 = ref_entry<0, 0>(r), m01 = ref_entry<0, 1>(r), m02 = ref_entry<0, 2>(r);
    // |sin be| (Proper) or |cos be| (Tait-Bryan).
    const T n = is_proper ? sqrt(m01 * m01 + m02 * m02) : sqrt(m00 * m00 + m01 * m01);
    T sg, y[3], x[3], a[3];
    detail::euler_matrix_angle_args<is_proper>(
        m00, m01, m02, ref_entry<1, 0>(r), ref_entry<1, 1>(r), ref_entry<1, 2>(r),
        ref_entry<2, 0>(r), ref_entry<2, 1>(r), ref_entry<2, 2>(r), n, sg, y, x);
    detail::atan2_3(y, x, a);
    const bool locked = n <= T(4) * lock_tolerance() && lock_measure(a[0]) <= lock_tolerance();
    T al, be, ga;
    detail::euler_angles_from_matrix_atan2<is_proper, par_>(a, sg, locked, al, be, ga);
    return Euler(al, be, ga, Unchecked{});
  }

  /// The principal angles of the rotation of a quaternion of any non-zero finite norm
  /// (q and -q give the same angles). Quaternion straight to angles (Bernardes & Viollet
  /// 2022, the method of SciPy's as_euler): the quaternion is permuted into the reference
  /// sequence (and, for Tait-Bryan, multiplied by the quarter turn q_y(pi/2), which turns
  /// x-y-z into x-y-x with be + pi/2 and third angle -e ga); then be = 2 atan2(hypot(qy, qz),
  /// hypot(qw, qx)), and with h = atan2(qx, qw), d = atan2(qz, qy) the first angle is h + d and
  /// the third h - d, each evaluated as one atan2 in the form that does not cancel (see
  /// `detail::euler_quaternion_angle_args`): small angles keep their relative precision (a middle
  /// angle of 1e-300 comes back to a few ulp of itself). The sums and differences of components
  /// that form the permuted quaternion are exact where they cancel (Sterbenz), so the angles
  /// reproduce the rotation to a few ulp up to the lock; the lock itself (be within
  /// lock_tolerance()) gives ga = 0. Throws std::invalid_argument for a zero or non-finite q.
  static Euler from_quaternion(const Quaternion<T>& q) {
    if (auto e = try_from_quaternion(q)) return *e;
    RIGID_THROW(std::invalid_argument,
                detail::invalid_quaternion_message(
                    std::string("rigid::Euler") + name() + "::from_quaternion", q));
  }
  /// As from_quaternion without exceptions: the principal angles, or an empty optional for a
  /// zero or non-finite quaternion (where from_quaternion throws).
  static std::optional<Euler> try_from_quaternion(const Quaternion<T>& q) noexcept {
    using std::isfinite;
    const T n2 = q.squared_norm();
    const T lo = std::numeric_limits<T>::min() / epsilon<T>();
    const T hi = std::numeric_limits<T>::max() * epsilon<T>();
    if (n2 > lo && n2 < hi) return from_unit_quaternion(q);
    // Zero, non-finite, or so large or small that squares would over- or underflow.
    if (!isfinite(q.w()) || !isfinite(q.x()) || !isfinite(q.y()) || !isfinite(q.z()) ||
        !(q.norm() > T(0)))
      return std::nullopt;
    const T n = q.norm();
    if (isfinite(n)) return from_unit_quaternion(q / n);
    // Finite components whose norm overflows (up to 2 max): a quarter of q is exact for such
    // large components and has a finite norm.
    const Quaternion<T> h = q / T(4);
    return from_unit_quaternion(h / h.norm());
  }
  /// From Eigen's quaternion; as from_quaternion(rigid::Quaternion).
  static Euler from_quaternion(const Eigen::Quaternion<T>& q) {
    return from_quaternion(Quaternion<T>::from_eigen(q));
  }

  /// The principal angles of an SO3 (via its stored unit quaternion, see from_quaternion).
  template <class OtherDerived>
  static Euler from_so3(const SO3Base<OtherDerived>& r) noexcept {
    return from_unit_quaternion(r.quaternion());
  }

  /// from_so3 with its Jacobian J = d angles(R exp(d)) / d d at d = 0 (right perturbation, d
  /// the SO3 tangent): E_b^-1 at the returned angles (`body_rate_matrix_inverse`). It does
  /// not exist at gimbal lock: throws std::domain_error naming the sequence when the returned
  /// angles have lock_distance() <= tol (default lock_tolerance(), 4 epsilon), as
  /// angle_rates_from_body does; beyond, J is finite and grows as 1/lock_distance(). An empty
  /// J skips the Jacobian and the check.
  template <class OtherDerived>
  static Euler from_so3(const SO3Base<OtherDerived>& r, OptionalJacobian<T, 3, 3> J,
                        T tol = lock_tolerance()) {
    const Euler e = from_unit_quaternion(r.quaternion());
    if (J) {
      e.check_rate_singularity("from_so3", tol);
      *J = e.body_rate_matrix_inverse_unchecked();
    }
    return e;
  }

  /// The angles (al, be, ga) in sequence order.
  const Vector3& angles() const noexcept { return angles_; }
  /// Angle number i in sequence order (0 <= i < 3, precondition).
  T operator[](int i) const noexcept { return angles_[i]; }

  /// The rotation matrix R = R_A0(al) R_A1(be) R_A2(ga), by its closed form (three sin/cos
  /// pairs computed together, see detail/simd/trig.hpp, and 14 products; no matrix product).
  /// Entries within 4 eps of the exact product.
  Matrix3 matrix() const noexcept {
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    T m[3][3];
    detail::euler_canonical_matrix<is_proper>(sa, ca, sb, cb, sc, cc, m);
    Matrix3 r;
    scatter<0, 0>(r, m);
    scatter<0, 1>(r, m);
    scatter<0, 2>(r, m);
    scatter<1, 0>(r, m);
    scatter<1, 1>(r, m);
    scatter<1, 2>(r, m);
    scatter<2, 0>(r, m);
    scatter<2, 1>(r, m);
    scatter<2, 2>(r, m);
    return r;
  }

  /// The unit quaternion q_A0(al) q_A1(be) q_A2(ga), q_a(t) = (cos t/2, sin t/2 e_a), by its
  /// closed form (the three half-angle quaternions multiplied with the zeros folded). Not
  /// canonicalised: w may be negative (q and -q are the same rotation), so that q depends
  /// smoothly on the angles.
  Quaternion<T> to_quaternion() const noexcept {
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(0.5), sa, ca, sb, cb, sc, cc);
    T v[3];
    T w;
    detail::euler_canonical_quaternion<is_proper>(sa, ca, sb, cb, sc, cc, v, w);
    T out[3];
    out[i_] = v[0];
    out[j_] = v[1];
    out[k_] = detail::signed_by<par_>(v[2]);
    return Quaternion<T>::from_wxyz(w, out[0], out[1], out[2]);
  }

  /// The rotation as an SO3 (from `to_quaternion()`, unit to rounding).
  /// J = d(to_so3(a + da) (-) to_so3(a)) / d da = E_b, the body rate matrix (R^T dR =
  /// hat(E_b da)); it exists everywhere, also at gimbal lock (where it has rank 2).
  SO3<T> to_so3(OptionalJacobian<T, 3, 3> J = {}) const noexcept {
    if (J) *J = body_rate_matrix();
    return SO3<T>::from_quaternion_unchecked(to_quaternion());
  }

  /// The other solution for the same rotation: Tait-Bryan (al + pi, pi - be, ga + pi),
  /// proper (al + pi, -be, ga + pi), each wrapped into (-pi, pi]. Away from the lock every
  /// rotation has exactly these two solutions (in (-pi, pi]^3); at the lock it is one more
  /// member of the infinite family. The alternative of a principal solution has be outside
  /// the principal range.
  Euler alternative() const noexcept {
    const T p = pi<T>();
    const T be = is_proper ? T(-angles_[1]) : T(p - angles_[1]);
    return Euler(detail::wrap_angle(T(angles_[0] + p)), detail::wrap_angle(be),
                 detail::wrap_angle(T(angles_[2] + p)), Unchecked{});
  }

  /// Default tolerance of `is_gimbal_locked` and of the rate inversions: 4 epsilon of T
  /// (double 8.9e-16, float 4.8e-7), i.e. the middle angle within 4 ulp of pi/2 of the lock:
  /// the rounding noise of a rotation built exactly at the lock (a few 1e-16 in double) stays
  /// inside it. The extraction (from_matrix, from_quaternion) applies the same test to the
  /// angle it returns, so a rotation 1e-10 (double) or 1e-5 (float) from the lock is a regular
  /// case with ga != 0, and a returned solution has ga = 0 exactly when is_gimbal_locked().
  static T lock_tolerance() noexcept { return T(4) * epsilon<T>(); }

  /// |det E_b| = |det E_s|: |cos be| (Tait-Bryan) or |sin be| (proper), the sine of the
  /// angular distance of be from the nearest lock value; 0 exactly at the lock.
  T lock_distance() const noexcept { return lock_measure(angles_[1]); }

  /// True when the middle angle is at the lock within tol: lock_distance() <= tol. The
  /// principal solution of a locked rotation has ga = 0 (the free angle is al).
  bool is_gimbal_locked(T tol = lock_tolerance()) const noexcept { return lock_distance() <= tol; }

  /// E_b with w_b = E_b * (al_dot, be_dot, ga_dot), w_b = vee(R^T Rdot) the body angular
  /// velocity (in the body frame, rad/s). Its columns are the three rotation axes in body
  /// coordinates: (R_A2(ga)^T R_A1(be)^T e_A0, R_A2(ga)^T e_A1, e_A2). det E_b = +-cos be
  /// (Tait-Bryan) or +-sin be (proper).
  Matrix3 body_rate_matrix() const noexcept {
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    T e[3][3];
    if constexpr (is_proper) {
      e[0][0] = cb, e[0][1] = T(0), e[0][2] = T(1);
      e[1][0] = sb * sc, e[1][1] = cc, e[1][2] = T(0);
      e[2][0] = sb * cc, e[2][1] = -sc, e[2][2] = T(0);
    } else {
      e[0][0] = cb * cc, e[0][1] = sc, e[0][2] = T(0);
      e[1][0] = -cb * sc, e[1][1] = cc, e[1][2] = T(0);
      e[2][0] = sb, e[2][1] = T(0), e[2][2] = T(1);
    }
    return rate_matrix_from_reference(e);
  }

  /// E_s with w_s = E_s * (al_dot, be_dot, ga_dot), w_s = vee(Rdot R^T) the spatial angular
  /// velocity (in the reference frame). Columns: (e_A0, R_A0(al) e_A1,
  /// R_A0(al) R_A1(be) e_A2); E_s = R E_b.
  Matrix3 spatial_rate_matrix() const noexcept {
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    T e[3][3];
    if constexpr (is_proper) {
      e[0][0] = T(1), e[0][1] = T(0), e[0][2] = cb;
      e[1][0] = T(0), e[1][1] = ca, e[1][2] = sa * sb;
      e[2][0] = T(0), e[2][1] = sa, e[2][2] = -ca * sb;
    } else {
      e[0][0] = T(1), e[0][1] = T(0), e[0][2] = sb;
      e[1][0] = T(0), e[1][1] = ca, e[1][2] = -sa * cb;
      e[2][0] = T(0), e[2][1] = sa, e[2][2] = ca * cb;
    }
    return rate_matrix_from_reference(e);
  }

  /// E_b^-1: rates = E_b^-1 w_b (the matrix of angle_rates_from_body), which is also the
  /// Jacobian of the angles w.r.t. the SO3 tangent (see from_so3 with J). Throws
  /// std::domain_error when E_b is singular within tol, as angle_rates_from_body.
  Matrix3 body_rate_matrix_inverse(T tol = lock_tolerance()) const {
    check_rate_singularity("body_rate_matrix_inverse", tol);
    return body_rate_matrix_inverse_unchecked();
  }

  /// Body angular velocity w_b = E_b * rates, rates = (al_dot, be_dot, ga_dot) in rad/s.
  Vector3 body_angular_velocity(const Vector3& rates) const noexcept {
    return body_rate_matrix() * rates;
  }

  /// Spatial angular velocity w_s = E_s * rates, rates = (al_dot, be_dot, ga_dot) in rad/s.
  Vector3 spatial_angular_velocity(const Vector3& rates) const noexcept {
    return spatial_rate_matrix() * rates;
  }

  /// The angle rates (al_dot, be_dot, ga_dot) = E_b^-1 w_b, by the closed-form inverse.
  /// Throws std::domain_error when E_b is singular within tol: lock_distance() <= tol
  /// (default lock_tolerance(), 4 epsilon). Near the lock the rates grow as 1/lock_distance().
  Vector3 angle_rates_from_body(const Vector3& w_b, T tol = lock_tolerance()) const {
    check_rate_singularity("angle_rates_from_body", tol);
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    const Vector3 w = to_reference(w_b);
    T r0, r1, r2;
    if constexpr (is_proper) {
      r0 = (sc * w[1] + cc * w[2]) / sb;
      r1 = cc * w[1] - sc * w[2];
      r2 = w[0] - cb * r0;
    } else {
      r0 = (cc * w[0] - sc * w[1]) / cb;
      r1 = sc * w[0] + cc * w[1];
      r2 = w[2] - sb * r0;
    }
    return Vector3(r0, r1, detail::signed_by<third_sign_>(r2));
  }

  /// The angle rates (al_dot, be_dot, ga_dot) = E_s^-1 w_s, by the closed-form inverse.
  /// Throws std::domain_error when E_s is singular within tol, as angle_rates_from_body.
  Vector3 angle_rates_from_spatial(const Vector3& w_s, T tol = lock_tolerance()) const {
    check_rate_singularity("angle_rates_from_spatial", tol);
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    const Vector3 w = to_reference(w_s);
    T r0, r1, r2;
    if constexpr (is_proper) {
      r2 = (sa * w[1] - ca * w[2]) / sb;
      r1 = ca * w[1] + sa * w[2];
      r0 = w[0] - cb * r2;
    } else {
      r2 = (ca * w[2] - sa * w[1]) / cb;
      r1 = ca * w[1] + sa * w[2];
      r0 = w[0] - sb * r2;
    }
    return Vector3(r0, r1, detail::signed_by<third_sign_>(r2));
  }

  /// Body angular acceleration w_b_dot = E_b a_ddot + E_b_dot a_dot from the angle rates
  /// a_dot and second derivatives a_ddot (sequence order, rad/s and rad/s^2). With u_n the
  /// columns of E_b, E_b_dot a_dot = sum_{m<n} a_dot_m a_dot_n (u_m x u_n).
  Vector3 body_angular_acceleration(const Vector3& rates, const Vector3& accels) const noexcept {
    const Matrix3 e = body_rate_matrix();
    return e * accels + coriolis(e, rates);
  }

  /// Spatial angular acceleration w_s_dot = E_s a_ddot + E_s_dot a_dot (= R w_b_dot); with
  /// v_n the columns of E_s, E_s_dot a_dot = sum_{m<n} a_dot_m a_dot_n (v_m x v_n).
  Vector3 spatial_angular_acceleration(const Vector3& rates, const Vector3& accels) const noexcept {
    const Matrix3 e = spatial_rate_matrix();
    return e * accels + coriolis(e, rates);
  }

  /// The angle accelerations a_ddot = E_b^-1 (w_b_dot - E_b_dot a_dot) that produce the body
  /// angular acceleration w_b_dot at angle rates a_dot (the inverse of
  /// body_angular_acceleration). Throws std::domain_error as angle_rates_from_body.
  Vector3 angle_accelerations_from_body(const Vector3& rates, const Vector3& w_b_dot,
                                        T tol = lock_tolerance()) const {
    check_rate_singularity("angle_accelerations_from_body", tol);
    return angle_rates_from_body(Vector3(w_b_dot - coriolis(body_rate_matrix(), rates)), tol);
  }

  /// The angle accelerations a_ddot = E_s^-1 (w_s_dot - E_s_dot a_dot); throws
  /// std::domain_error as angle_rates_from_spatial.
  Vector3 angle_accelerations_from_spatial(const Vector3& rates, const Vector3& w_s_dot,
                                           T tol = lock_tolerance()) const {
    check_rate_singularity("angle_accelerations_from_spatial", tol);
    return angle_rates_from_spatial(Vector3(w_s_dot - coriolis(spatial_rate_matrix(), rates)), tol);
  }

  /// The same angles in scalar U. Throws std::invalid_argument if an angle overflows U.
  template <class U>
  Euler<U, A0, A1, A2> cast() const {
    return Euler<U, A0, A1, A2>(U(angles_[0]), U(angles_[1]), U(angles_[2]));
  }

  /// Prints "EulerZXY(al: .., be: .., ga: ..)" (the angles in sequence order, radians) with
  /// the stream's precision; at std::numeric_limits<T>::max_digits10 digits rigid::from_string
  /// reads back the same bits (rigid/io.hpp).
  friend std::ostream& operator<<(std::ostream& os, const Euler& e) {
    return detail::write_text(os, e);
  }

 private:
  template <class, int, int, int>
  friend class Euler;
  struct Unchecked {};
  Euler(T al, T be, T ga, Unchecked) noexcept : angles_(al, be, ga) {}

  /// |cos be| or |sin be|.
  static T lock_measure(const T& be) noexcept {
    using std::abs;
    using std::cos;
    using std::sin;
    if constexpr (is_proper) {
      return abs(sin(be));
    } else {
      return abs(cos(be));
    }
  }

  /// sin and cos of f al, f be, f ga, the third in the reference sequence (times e for
  /// Tait-Bryan).
  void sin_cos(T f, T& sa, T& ca, T& sb, T& cb, T& sc, T& cc) const noexcept {
    const T x[3] = {T(f * angles_[0]), T(f * angles_[1]), T(f * angles_[2])};
    T s[3], c[3];
    detail::sincos3(x, s, c);
    sa = s[0], ca = c[0], sb = s[1], cb = c[1], cc = c[2];
    sc = detail::signed_by<third_sign_>(s[2]);
  }

  /// M(a, b) = s[a] s[b] R(p[a], p[b]): entry (a, b) of P^T R P, R in the reference
  /// sequence's axes.
  template <int A, int B, class OtherDerived>
  static T ref_entry(const Eigen::MatrixBase<OtherDerived>& r) noexcept {
    return detail::signed_by<Axes::s[A] * Axes::s[B]>(T(r(Axes::p[A], Axes::p[B])));
  }

  /// R(p[a], p[b]) = s[a] s[b] M(a, b): from the reference sequence's axes to the sequence's.
  template <int A, int B>
  static void scatter(Matrix3& r, const T (&m)[3][3]) noexcept {
    r(Axes::p[A], Axes::p[B]) = detail::signed_by<Axes::s[A] * Axes::s[B]>(m[A][B]);
  }

  /// A rate matrix from its reference-sequence form: rows by P, third column by e.
  static Matrix3 rate_matrix_from_reference(const T (&e)[3][3]) noexcept {
    Matrix3 out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        const int sign = Axes::s[r] * (c == 2 ? third_sign_ : 1);
        out(Axes::p[r], c) = sign > 0 ? e[r][c] : T(-e[r][c]);
      }
    }
    return out;
  }

  /// The vector P^T w: w in the reference sequence's axes.
  static Vector3 to_reference(const Vector3& w) noexcept {
    return Vector3(w[i_], w[j_], detail::signed_by<par_>(w[k_]));
  }

  /// sum_{m<n} r_m r_n (e_m x e_n) over the columns e_n of a rate matrix.
  static Vector3 coriolis(const Matrix3& e, const Vector3& r) noexcept {
    const Vector3 u0 = e.col(0), u1 = e.col(1), u2 = e.col(2);
    return (r[0] * r[1]) * u0.cross(u1) + (r[0] * r[2]) * u0.cross(u2) +
           (r[1] * r[2]) * u1.cross(u2);
  }

  /// The quaternion method for a quaternion whose norm squared is safely representable.
  static Euler from_unit_quaternion(const Quaternion<T>& q) noexcept {
    using std::atan2;
    using std::sqrt;
    const auto& c = q.xyzw();
    const T w = q.w(), vi = c[i_], vj = c[j_], vk = c[k_];
    T qw, qx, qy, qz;
    detail::euler_reference_quaternion<is_proper, par_>(w, vi, vj, vk, qw, qx, qy, qz);
    T n_wx = sqrt(qw * qw + qx * qx);
    T n_yz = sqrt(qy * qy + qz * qz);
    // lock_distance ~ 2 n_yz / n_wx near be' = 0 and 2 n_wx / n_yz near be' = pi: only
    // within 4 tolerances of the lock is the exact test (on the returned be) needed. There
    // the squares of the small pair may underflow (a proper be of 1e-300): its norm by
    // scaling instead.
    const T near = T(2) * lock_tolerance();
    const bool near_lock = n_yz <= near * n_wx || n_wx <= near * n_yz;
    if (near_lock) {
      n_wx = detail::stable_norm3(qw, qx, T(0));
      n_yz = detail::stable_norm3(qy, qz, T(0));
    }
    T y[3], x[3], a[3];
    detail::euler_quaternion_angle_args<is_proper, par_>(w, vi, vj, vk, qw, qx, qy, qz, n_wx, n_yz,
                                                         y, x);
    detail::atan2_3(y, x, a);
    T al, be, ga;
    detail::euler_angles_from_atan2<is_proper, par_>(a, al, be, ga);
    // At the lock the free angle is 2 atan2(qx, qw) or 2 atan2(qz, qy), whichever pair is
    // not ~0.
    if (near_lock && lock_measure(be) <= lock_tolerance()) {
      al = T(2) * (n_yz <= n_wx ? atan2(qx, qw) : atan2(qz, qy));
      ga = T(0);
    }
    return Euler(detail::wrap_angle_once(al), be, detail::wrap_angle_once(ga), Unchecked{});
  }

  void check_finite(const char* what) const {
    using std::isfinite;
    if (!(isfinite(angles_[0]) && isfinite(angles_[1]) && isfinite(angles_[2])))
      throw_non_finite(what, angles_);
  }

  [[noreturn]] static void throw_non_finite(const char* what, const Vector3& a) {
    std::ostringstream os;
    os << "rigid::Euler" << name() << "::" << what << ": the angles (" << a[0] << ", " << a[1]
       << ", " << a[2] << ") are not all finite; expected finite radians";
    RIGID_THROW(std::invalid_argument, os.str());
  }

  /// E_b^-1 by its closed form (the matrix of angle_rates_from_body); finite when
  /// lock_distance() > 0. With M the reference-sequence matrix of the header comment, entry
  /// (r, p[c]) is third(r) s[c] M(r, c).
  Matrix3 body_rate_matrix_inverse_unchecked() const noexcept {
    T sa, ca, sb, cb, sc, cc;
    sin_cos(T(1), sa, ca, sb, cb, sc, cc);
    T m[3][3];
    if constexpr (is_proper) {
      const T ib = T(1) / sb;
      m[0][0] = T(0), m[0][1] = sc * ib, m[0][2] = cc * ib;
      m[1][0] = T(0), m[1][1] = cc, m[1][2] = -sc;
      m[2][0] = T(1), m[2][1] = -cb * (sc * ib), m[2][2] = -cb * (cc * ib);
    } else {
      const T ib = T(1) / cb;
      m[0][0] = cc * ib, m[0][1] = -sc * ib, m[0][2] = T(0);
      m[1][0] = sc, m[1][1] = cc, m[1][2] = T(0);
      m[2][0] = -sb * (cc * ib), m[2][1] = sb * (sc * ib), m[2][2] = T(1);
    }
    Matrix3 out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        const int sign = Axes::s[c] * (r == 2 ? third_sign_ : 1);
        out(r, Axes::p[c]) = sign > 0 ? m[r][c] : T(-m[r][c]);
      }
    }
    return out;
  }

  void check_rate_singularity(const char* what, T tol) const {
    if (!(lock_distance() <= tol)) return;
    std::ostringstream os;
    os.precision(std::numeric_limits<double>::max_digits10);
    os << "rigid::Euler" << name() << "::" << what
       << ": the rate matrix is singular (gimbal lock): the middle angle " << middle_name() << " = "
       << angles_[1] << " rad has " << (is_proper ? "|sin| = " : "|cos| = ") << lock_distance()
       << " <= tolerance " << tol << "; the angle rates are not determined there";
    RIGID_THROW(std::domain_error, os.str());
  }

  static std::string middle_name() {
    std::string s;
    if constexpr (A0 == 2 && A1 == 0 && A2 == 1) s = "roll ";
    if constexpr (A0 == 2 && A1 == 1 && A2 == 0) s = "pitch ";
    return s + "(about " + char('x' + A1) + ")";
  }

  Vector3 angles_;  // (al, be, ga) in sequence order, radians
};

/// @}

}  // namespace rigid

namespace rigid::detail {
/// The text form "EulerZXY(al: .., be: .., ga: ..)" (see detail/io.hpp): any finite angles, as
/// the Euler constructor takes.
template <class T, int A0, int A1, int A2>
struct text_form<Euler<T, A0, A1, A2>> {
  using Scalar = T;
  static constexpr char text_name[] = {
      'E', 'u', 'l', 'e', 'r', char('X' + A0), char('X' + A1), char('X' + A2), '\0'};
  static constexpr const char* name = text_name;
  static constexpr std::array<const char*, 3> labels{"al", "be", "ga"};
  static std::array<T, 3> values(const Euler<T, A0, A1, A2>& e) {
    return {e.angles()[0], e.angles()[1], e.angles()[2]};
  }
  static std::optional<Euler<T, A0, A1, A2>> make(const std::array<T, 3>& v, std::string& why) {
    if (!all_finite(v)) {
      why = std::string("rigid::") + text_name +
            ": a non-finite angle; expected finite angles in radians";
      return std::nullopt;
    }
    return Euler<T, A0, A1, A2>(v[0], v[1], v[2]);
  }
};
}  // namespace rigid::detail
