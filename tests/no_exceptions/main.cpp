// rigid built with -fno-exceptions: the try_ factories validate without exceptions (good
// input gives the element, bad input an empty optional), and a throwing factory given bad
// input is a contract violation: it writes its message to stderr and aborts.
//
// Usage: rigid_no_exceptions               checks the try_ factories and a batch kernel on
//                                          good input (exit status 0 = pass)
//        rigid_no_exceptions abort         calls SO3::from_matrix on a reflection; passes when
//                                          the process aborts (the SIGABRT handler exits with 0)
//        rigid_no_exceptions batch_abort   calls batch::from_matrix on 3 matrices, the second a
//                                          reflection; passes when the process aborts
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "rigid/rigid.hpp"

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "this test must be compiled with -fno-exceptions"
#endif
static_assert(RIGID_HAS_EXCEPTIONS == 0, "RIGID_HAS_EXCEPTIONS must follow -fno-exceptions");

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what);
    ++failures;
  }
}

extern "C" void on_abort(int) {
  static const char msg[] = "aborted, as documented for a contract violation\n";
  // Only async-signal-safe calls here.
  (void)!write(STDOUT_FILENO, msg, sizeof msg - 1);
  _exit(0);
}

template <class T>
void check_scalar() {
  using SO3 = rigid::SO3<T>;
  using SE3 = rigid::SE3<T>;
  using Q = rigid::Quaternion<T>;
  using M3 = rigid::Matrix3<T>;
  using M4 = rigid::Matrix4<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T tol = T(16) * rigid::epsilon<T>();  // a few roundings of the factories

  // A rotation about z by 0.5 (exactly representable angle; the matrix rounds once per entry).
  const SO3 r = SO3::rot_z(T(0.5));
  const M3 m = r.matrix();
  const auto ok = SO3::try_from_matrix(m);
  check(ok.has_value() && ok->is_approx(r, tol), "SO3::try_from_matrix accepts a rotation");
  M3 reflection = m;
  reflection.col(2) = -reflection.col(2);
  check(!SO3::try_from_matrix(reflection), "SO3::try_from_matrix rejects a reflection");
  check(!SO3::try_from_matrix(M3(T(2) * m)), "SO3::try_from_matrix rejects a scaled matrix");
  M3 bad = m;
  bad(1, 2) = nan;
  check(!SO3::try_from_matrix(bad), "SO3::try_from_matrix rejects NaN");

  // q = 2 (cos 0.25, 0, 0, sin 0.25): the same rotation, normalised by the factory.
  const auto q = SO3::try_from_quaternion(
      Q::from_wxyz(T(2) * std::cos(T(0.25)), T(0), T(0), T(2) * std::sin(T(0.25))));
  check(q.has_value() && q->is_approx(r, tol), "SO3::try_from_quaternion normalises");
  check(!SO3::try_from_quaternion(Q::from_wxyz(0, 0, 0, 0)), "SO3::try_from_quaternion zero");
  check(!SO3::try_from_quaternion(Q::from_wxyz(nan, 0, 0, 0)), "SO3::try_from_quaternion NaN");

  M4 h = M4::Identity();
  h.template topLeftCorner<3, 3>() = m;
  h.template topRightCorner<3, 1>() = rigid::Vector3<T>(1, 2, 3);
  const auto g = SE3::try_from_matrix(h);
  check(g.has_value() && g->rotation().is_approx(r, tol) &&
            g->translation() == rigid::Vector3<T>(1, 2, 3),
        "SE3::try_from_matrix accepts a transform");
  M4 bottom = h;
  bottom(3, 0) = T(0.5);
  check(!SE3::try_from_matrix(bottom), "SE3::try_from_matrix rejects a bad bottom row");
  M4 rot_bad = h;
  rot_bad.template topLeftCorner<3, 3>() = reflection;
  check(!SE3::try_from_matrix(rot_bad), "SE3::try_from_matrix rejects a reflection block");
  M4 inf = h;
  inf(0, 3) = std::numeric_limits<T>::infinity();
  check(!SE3::try_from_matrix(inf), "SE3::try_from_matrix rejects inf");

  // Z-X-Y angles of Rot_z(0.5): (0.5, 0, 0) (the closed form: al = atan2(-m01, m11)).
  using E = rigid::EulerZXY<T>;
  const auto e = E::try_from_matrix(m);
  check(e.has_value() && std::abs(e->angles()[0] - T(0.5)) <= tol &&
            std::abs(e->angles()[1]) <= tol && std::abs(e->angles()[2]) <= tol,
        "EulerZXY::try_from_matrix");
  check(!E::try_from_matrix(reflection), "EulerZXY::try_from_matrix rejects a reflection");
  const auto eq = E::try_from_quaternion(r.quaternion());
  check(eq.has_value() && std::abs(eq->angles()[0] - T(0.5)) <= tol,
        "EulerZXY::try_from_quaternion");
  check(!E::try_from_quaternion(Q::from_wxyz(0, 0, 0, 0)), "EulerZXY::try_from_quaternion zero");
  check(!rigid::EulerZYZ<T>::try_from_quaternion(Q::from_wxyz(0, nan, 0, 0)),
        "EulerZYZ::try_from_quaternion NaN");
}

/// batch::from_matrix on three matrices (about z by 0.5, 1.0 and 1.5; the column order of
/// batch.hpp): with reflect, the second one's third column negated (det R = -1).
Eigen::Matrix<double, 9, 3> batch_matrices(bool reflect) {
  Eigen::Matrix<double, 9, 3> m;
  for (int c = 0; c < 3; ++c) {
    rigid::Matrix3<double> r = rigid::SO3d::rot_z(0.5 * (c + 1)).matrix();
    if (reflect && c == 1) r.col(2) = -r.col(2);
    m.col(c) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data());
  }
  return m;
}

void check_batch() {
  const Eigen::Matrix<double, 9, 3> m = batch_matrices(false);
  Eigen::Matrix<double, 4, 3> q;
  rigid::batch::from_matrix<rigid::SO3d>(m, q);
  for (int c = 0; c < 3; ++c) {
    // rot_z(t) is the quaternion (0, 0, sin(t/2), cos(t/2)).
    const double h = 0.25 * (c + 1);
    check(std::abs(q(2, c) - std::sin(h)) <= 1e-15 && std::abs(q(3, c) - std::cos(h)) <= 1e-15 &&
              q(0, c) == 0 && q(1, c) == 0,
          "batch::from_matrix<SO3d> converts rotations");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "abort") == 0) {
    std::signal(SIGABRT, on_abort);
    rigid::Matrix3<double> reflection = rigid::Matrix3<double>::Identity();
    reflection(2, 2) = -1;
    const rigid::SO3d r = rigid::SO3d::from_matrix(reflection);
    std::printf("FAILED: from_matrix returned %g instead of aborting\n", r.coeffs()[3]);
    return 1;
  }
  if (argc > 1 && std::strcmp(argv[1], "batch_abort") == 0) {
    std::signal(SIGABRT, on_abort);
    const Eigen::Matrix<double, 9, 3> m = batch_matrices(true);
    Eigen::Matrix<double, 4, 3> q;
    rigid::batch::from_matrix<rigid::SO3d>(m, q);
    std::printf("FAILED: batch::from_matrix returned %g instead of aborting\n", q(3, 1));
    return 1;
  }
  check_scalar<float>();
  check_batch();
  check_scalar<double>();
  if (failures == 0) std::printf("rigid without exceptions: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
