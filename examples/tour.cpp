// rigid-tour: the lecture notes' worked examples, step by step, computed with rigid.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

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
      std::printf(" %11.6f", std::abs(m(i, j)) < 5e-7 ? 0.0 : double(m(i, j)));
    std::printf(" ]\n");
  }
}

void show_vec(const std::string& label, const Vec3& v) { show(label, v.transpose()); }

void show_scalar(const std::string& label, double x) {
  std::printf("  %-34s  %11.6f\n", label.c_str(), x);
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
  const rigid::SE3d t_ab(r, d);
  show("T = [[R, d], [0, 1]] =", t_ab.matrix());
  show("T^-1 = [[R^T, -R^T d], [0, 1]] =", t_ab.inverse().matrix());
  show_vec("T^-1 q =", t_ab.inverse() * q);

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
  // Built from its quaternion (0, u): exactly pi (cos(pi/2) in double is 6e-17, not 0).
  const SO3d half = SO3d::from_quaternion(rigid::Quaterniond::from_wxyz(0, 0, -1, 1));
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

  heading("Euler angles Z-X-Y: R = Rz(psi) Rx(phi) Ry(theta)");
  const double deg = pi / 180;
  const SO3d re = SO3d::rot_z(60 * deg) * SO3d::rot_x(30 * deg) * SO3d::rot_y(45 * deg);
  show("R = Rz(60) Rx(30) Ry(45) =", re.matrix());
  const auto zxy = rigid::EulerZXYd::from_matrix(re.matrix());
  show_vec("(psi, phi, theta) (deg) =", zxy.angles() / deg);
  show_vec("other solution (deg) =", zxy.alternative().angles() / deg);
  show_scalar("|R(other) - R| =", (zxy.alternative().matrix() - re.matrix()).norm());
  std::printf("  Gimbal lock at phi = 90 deg: only psi + theta is determined; theta := 0\n");
  const SO3d rl = SO3d::rot_z(20 * deg) * SO3d::rot_x(90 * deg) * SO3d::rot_y(30 * deg);
  const auto zxy_lock = rigid::EulerZXYd::from_so3(rl);
  show_vec("Rz(20) Rx(90) Ry(30) (deg) =", zxy_lock.angles() / deg);
  std::printf("  %-34s  %s\n", "gimbal locked:", zxy_lock.is_gimbal_locked() ? "yes" : "no");

  heading("Euler angles Z-Y-Z: R = Rz(alpha) Ry(beta) Rz(gamma)");
  std::printf("  R = Rz(60) Rx(30) Ry(45) as above:\n");
  const auto zyz = rigid::EulerZYZd::from_matrix(re.matrix());
  show_vec("(alpha, beta, gamma) (deg) =", zyz.angles() / deg);
  show_vec("other solution (deg) =", zyz.alternative().angles() / deg);
  show_scalar("|R(other) - R| =", (zyz.alternative().matrix() - re.matrix()).norm());
  const auto zyz_lock = rigid::EulerZYZd::from_so3(SO3d::rot_z(20 * deg) * SO3d::rot_z(30 * deg));
  show_vec("Rz(20) Ry(0) Rz(30) (deg) =", zyz_lock.angles() / deg);
  std::printf("  %-34s  %s\n", "gimbal locked:", zyz_lock.is_gimbal_locked() ? "yes" : "no");

  heading("Angular velocity: w_s = vee(Rdot R^T), w_b = vee(R^T Rdot)");
  // Derivatives of the elementary rotations, written out: d/dt Rz(th) = thdot hat(z) Rz(th).
  const auto d_rot_z = [](double t) {
    Eigen::Matrix3d m;
    m << -std::sin(t), -std::cos(t), 0, std::cos(t), -std::sin(t), 0, 0, 0, 0;
    return m;
  };
  const auto d_rot_x = [](double t) {
    Eigen::Matrix3d m;
    m << 0, 0, 0, 0, -std::sin(t), -std::cos(t), 0, std::cos(t), -std::sin(t);
    return m;
  };
  const double th = pi / 3, th_dot = 2, ph = pi / 4, ph_dot = 3;
  std::printf("  R = Rz(theta), theta = 60 deg, theta_dot = 2 rad/s:\n");
  const Eigen::Matrix3d rz_dot = th_dot * d_rot_z(th);
  show("Rdot R^T =", rz_dot * SO3d::rot_z(th).matrix().transpose());
  show_vec("w_s =", rigid::spatial_angular_velocity(SO3d::rot_z(th), rz_dot));
  show_vec("w_b =", rigid::body_angular_velocity(SO3d::rot_z(th), rz_dot));
  std::printf("  R = Rz(theta) Rx(phi), phi = 45 deg, phi_dot = 3 rad/s:\n");
  const SO3d rzx = SO3d::rot_z(th) * SO3d::rot_x(ph);
  const Eigen::Matrix3d rzx_dot = th_dot * d_rot_z(th) * SO3d::rot_x(ph).matrix() +
                                  ph_dot * SO3d::rot_z(th).matrix() * d_rot_x(ph);
  show_vec("w_s = (phd c th, phd s th, thd) =", rigid::spatial_angular_velocity(rzx, rzx_dot));
  show_vec("w_b = (phd, thd s ph, thd c ph) =", rigid::body_angular_velocity(rzx, rzx_dot));
  show_vec("R w_b =", rzx * rigid::body_angular_velocity(rzx, rzx_dot));

  heading("Z-X-Y body rates: [p q r] = E(phi, theta) [phi_dot theta_dot psi_dot]");
  const auto e_reg = rigid::EulerZXYd::from_roll_pitch_yaw(30 * deg, 45 * deg, 60 * deg);
  show("E at phi = 30, theta = 45 =", e_reg.body_rate_matrix_rpy());
  show_scalar("det E = cos phi =", e_reg.body_rate_matrix_rpy().determinant());
  const auto e_sing = rigid::EulerZXYd::from_roll_pitch_yaw(pi / 2, 45 * deg, 60 * deg);
  show("E at phi = 90, theta = 45 =", e_sing.body_rate_matrix_rpy());
  show_scalar("det E at phi = 90 =", e_sing.body_rate_matrix_rpy().determinant());
  std::printf("  Columns 2 and 3 coincide: pitch and yaw rates cannot be told apart.\n");

  heading("B-spline on SO3: a cubic through yaw keyframes");
  // Keyframes Rz(yaw_m) every 0.5 s. Rotations about one axis commute, so the SO3 spline is
  // Rz of the scalar cubic B-spline of the yaws, and w_b = (0, 0, yaw rate).
  const std::vector<double> yaws = {0, 0.2, 0.6, 1.2, 2.0, 3.0};
  std::vector<SO3d> keys;
  for (double y : yaws) keys.push_back(SO3d::rot_z(y));
  const rigid::SO3Spline<double> spline(keys, 0.5, 0.0);
  const auto sample = spline.evaluate(0.6);
  std::printf("  yaws (0, 0.2, 0.6, 1.2, 2, 3) rad, knots every 0.5 s, t in [0, 1.5]; t = 0.6:\n");
  show_scalar("yaw (rad) =", sample.value.log()[2]);
  show_vec("w_b (rad/s) =", sample.velocity);
  show_vec("dw_b/dt (rad/s^2) =", sample.acceleration);

  heading("Forward kinematics: the revolute-prismatic chain");
  const double l1 = 0.5, l2 = 0.3, l3 = 0.2, l4 = 0.1, q1 = pi / 6, q2 = 0.25;
  std::printf("  l1 = %g, l2 = %g, l3 = %g, l4 = %g; q1 = 30 deg, q2 = %g\n", l1, l2, l3, l4, q2);
  const rigid::ScrewChain<double> chain(
      std::vector<Eigen::Matrix<double, 6, 1>>{rigid::revolute_screw(Vec3::UnitZ(), Vec3::Zero()),
                                               rigid::prismatic_screw(Vec3::UnitZ())},
      rigid::SE3d(SO3d(), Vec3(0, l2 + l3, l1 - l4)));
  show("M = T_03(0) =", chain.home().matrix());
  show("T_03 = exp(S1 q1) exp(S2 q2) M =", chain.forward(Eigen::Vector2d(q1, q2)).matrix());

  heading("More groups: Sim3 and SE23");
  const rigid::Sim3d sim(SO3d::rot_z(pi / 2), Vec3(1, 0, 0), 2.0);
  show_vec("Sim3: S p = 2 Rot(z, pi/2) p + (1,0,0) =", sim * p);
  const rigid::SE23d nav(SO3d::rot_z(pi / 2), Vec3(1, 0, 0), Vec3(0, 0, 1));
  show_vec("SE23: (X X) velocity = R v + v =", (nav * nav).velocity());
  heading("The plane: SO2 and SE2");
  // Angles add and wrap into (-pi, pi]; a twist (v, w) moves along a circular arc.
  show_scalar("SO2: log(exp(2.5) exp(1.5)) =",
              (rigid::SO2d::exp(2.5) * rigid::SO2d::exp(1.5)).log());
  show("SE2: (x, y, theta) of exp(1, 0, pi/2) =",
       rigid::SE2d::exp(Vec3(1, 0, pi / 2)).x_y_theta().transpose());
  return 0;
}
