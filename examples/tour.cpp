// rigid-tour: the lecture notes' worked examples, step by step, computed with rigid.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "rigid/rigid.hpp"

namespace {

using rigid::SO3d;
using Vec3 = Eigen::Vector3d;

void heading(const std::string& title) { std::printf("\n== %s ==\n", title.c_str()); }

/// Prints a matrix with its label on the first row and the columns aligned.
template <class M>
void show(const std::string& label, const M& m) {
  for (int i = 0; i < m.rows(); ++i) {
    std::printf("  %-34s [", i == 0 ? label.c_str() : "");
    // Values that print as zero print without a sign ("-0.000000" is rounding noise).
    for (int j = 0; j < m.cols(); ++j)
      std::printf(" %10.6f", std::abs(m(i, j)) < 5e-7 ? 0.0 : double(m(i, j)));
    std::printf(" ]\n");
  }
}

void show_vec(const std::string& label, const Vec3& v) { show(label, v.transpose()); }

void show_scalar(const std::string& label, double x) {
  std::printf("  %-34s  %10.6f\n", label.c_str(), x);
}

}  // namespace

int main() {
  const double pi = rigid::pi<double>();

  heading("Rotation matrices: Rot(x, pi/4)");
  const SO3d r = SO3d::rot_x(pi / 4);
  show("Rot(x, pi/4) =", r.matrix());
  show_scalar("det R =", r.matrix().determinant());
  show("R^T R =", r.matrix().transpose() * r.matrix());

  heading("A displacement: q = R p + d");
  const Vec3 p(1, 2, 1), d(1, -3, 1);
  const Vec3 q = r * p + d;
  show_vec("p =", p);
  show_vec("d =", d);
  show_vec("q = R p + d =", q);
  show_vec("back: R^T (q - d) =", r.inverse() * (q - d));

  heading("Axis and angle: R = exp(theta hat(u))");
  const Vec3 u = Vec3(1, 1, 1).normalized();
  const SO3d ru = SO3d::from_axis_angle(u, 2 * pi / 3);
  show("Rot(u = (1,1,1)/sqrt3, 2pi/3) =", ru.matrix());
  const auto aa = ru.axis_angle();
  show_vec("extracted axis u =", aa.axis);
  show_scalar("extracted angle (deg) =", aa.angle * 180 / pi);
  show_scalar("cos(angle) = (tr R - 1)/2 =", (ru.matrix().trace() - 1) / 2);
  show("(R - R^T)/(2 sin angle) =",
       (ru.matrix() - ru.matrix().transpose()) / (2 * std::sin(aa.angle)));
  show("hat(u) =", rigid::hat(aa.axis));
  std::printf("  At angle 0 every axis works; rigid reports the x axis:\n");
  show_vec("identity: axis =", SO3d::identity().axis_angle().axis);
  std::printf(
      "  At angle pi both u and -u work; rigid makes the first non-zero component positive:\n");
  const SO3d half = SO3d::from_axis_angle(Vec3(0, -1, 1), pi);
  show_vec("Rot((0,-1,1)/sqrt2, pi): axis =", half.axis_angle().axis);
  show_scalar("angle (deg) =", half.angle() * 180 / pi);

  heading("Exponential and logarithm");
  const Vec3 w(0.3, -0.4, 1.2);
  show_vec("w =", w);
  show("exp(w) =", SO3d::exp(w).matrix());
  show_vec("log(exp(w)) =", SO3d::exp(w).log());
  show_scalar("distance(Rot(x,pi/4), R_u) =", rigid::distance(r, ru));

  heading("Quaternions (Hamilton, active: v' = q v q*)");
  const rigid::Quaterniond qa = SO3d::rot_z(pi / 2).quaternion();
  const rigid::Quaterniond qb = SO3d::rot_x(pi / 2).quaternion();
  std::cout << "  q_a = Rot(z, pi/2):          " << qa << "\n";
  std::cout << "  q_b = Rot(x, pi/2):          " << qb << "\n";
  std::cout << "  q_a q_b:                     " << qa * qb << "\n";
  show_vec("q_a rotates x to", qa.rotate(Vec3::UnitX()));
  show_vec("q_a q_b rotates y to", (qa * qb).rotate(Vec3::UnitY()));
  show("matrix of q_a q_b =", (SO3d::rot_z(pi / 2) * SO3d::rot_x(pi / 2)).matrix());
  return 0;
}
