// quadrotor-sim: the lecture notes' quadrotor (Newton-Euler, Z-X-Y angles) flown by the notes'
// small-angle hover linearisation, integrated with rigid::RigidBody (RKMK4 on SO3); --planar
// flies the notes' planar model, a rigid body of the y-z plane on rigid::SE2 (RKMK4 on SE2),
// with the same controller.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rigid/rigid.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Body = rigid::RigidBody<double>;

struct Params {
  double mass = 0.5;                    // kg
  double ixx = 2.32e-3, iyy = 2.32e-3;  // kg m^2
  double izz = 4.0e-3;                  // kg m^2
  double arm = 0.175;                   // L, centre to rotor axis (m)
  double k_f = 5.57e-6;                 // F_i = k_F w_i^2 (N s^2)
  double k_m = 1.37e-7;                 // M_i = k_M w_i^2 (N m s^2)
  double g = 9.81;                      // m/s^2
  double w_max = 900;                   // rotor speed limit (rad/s)
  double kp_xy = 6, kd_xy = 4.5;        // position gains, x and y (1/s^2, 1/s)
  double kp_z = 10, kd_z = 6;           // position gains, z
  double kp_att = 250, kd_att = 30;     // roll and pitch gains
  double kp_yaw = 50, kd_yaw = 14;      // yaw gains
  double max_tilt = 30;                 // commanded roll/pitch limit (deg)
};

/// The desired trajectory at t: position, velocity, acceleration (world), yaw, and the
/// feed-forward body angular velocity and acceleration of the reference attitude.
struct Target {
  Vec3 r = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  double yaw = 0;
  Vec3 w_b = Vec3::Zero(), dw_b = Vec3::Zero();
};

/// The `--trajectory spline` reference: a cubic rigid::SE3Spline over `points` poses on a
/// figure eight of half-width `size` (m), heading swinging by +-0.6 rad, knots every `knot`
/// seconds, starting at t = 0. Its control poses turn about world z only, so the reference
/// attitude is a pure yaw.
rigid::SE3Spline<double> figure_eight(double size, double knot, int points) {
  std::vector<rigid::SE3d> poses;
  for (int m = 0; m < points; ++m) {
    const double th = 2 * rigid::pi<double>() * (m - 1) / 8.0;
    poses.emplace_back(rigid::SO3d::rot_z(0.6 * std::sin(th)),
                       Vec3(size * std::sin(th), size * std::sin(th) * std::cos(th),
                            0.2 * size * (1 - std::cos(th))));
  }
  return rigid::SE3Spline<double>(poses, knot, 0.0);
}

/// The reference of the spline at t: the pose's origin with its world velocity R v and
/// acceleration R (dv/dt + w x v) from the body twist (v, w) and its derivative, the yaw of
/// the pose, and the spline's body angular velocity and acceleration as feed-forward.
Target spline_target(const rigid::SE3Spline<double>& spline, double t) {
  const auto e = spline.evaluate(std::clamp(t, spline.t_min(), spline.t_max()));
  const rigid::SO3d r = e.value.rotation();
  const Vec3 v = e.velocity.head<3>(), w = e.velocity.tail<3>();
  Target g;
  g.r = e.value.translation();
  g.v = r * v;
  g.a = r * Vec3(e.acceleration.head<3>() + w.cross(v));
  g.yaw = rigid::EulerZXYd::from_so3(r).yaw();
  g.w_b = w;
  g.dw_b = e.acceleration.tail<3>();
  return g;
}

/// The four rotor speeds w_1..w_4 (rad/s).
using Rotors = std::array<double, 4>;

/// Rotor speeds (rad/s) realising thrust u1 and body moments M within 0 <= w_i <= w_max, by
/// inverting u1 = sum F_i, M = (L (F2 - F4), L (F3 - F1), g (F1 - F2 + F3 - F4)), g = k_M/k_F.
Rotors rotor_speeds(const Params& p, double u1, const Vec3& m) {
  const double gam = p.k_m / p.k_f, l = p.arm;
  const std::array<double, 4> f = {
      u1 / 4 - m[1] / (2 * l) + m[2] / (4 * gam), u1 / 4 + m[0] / (2 * l) - m[2] / (4 * gam),
      u1 / 4 + m[1] / (2 * l) + m[2] / (4 * gam), u1 / 4 - m[0] / (2 * l) - m[2] / (4 * gam)};
  Rotors w{};
  for (int i = 0; i < 4; ++i)
    w[std::size_t(i)] = std::min(p.w_max, std::sqrt(std::max(0.0, f[std::size_t(i)] / p.k_f)));
  return w;
}

/// The notes' rotor model at rotor speeds w: the thrust u = sum F_i (N, along body z) and the
/// body moment M = (L (F2 - F4), L (F3 - F1), M1 - M2 + M3 - M4) (N m), F_i = k_F w_i^2 and
/// M_i = k_M w_i^2.
struct RotorOutput {
  double thrust = 0;
  Vec3 moment_b = Vec3::Zero();
};

RotorOutput rotor_output(const Params& p, const Rotors& w) {
  std::array<double, 4> f{}, mo{};
  for (std::size_t i = 0; i < 4; ++i) {
    f[i] = p.k_f * w[i] * w[i];
    mo[i] = p.k_m * w[i] * w[i];
  }
  return {f[0] + f[1] + f[2] + f[3],
          Vec3(p.arm * (f[1] - f[3]), p.arm * (f[2] - f[0]), mo[0] - mo[1] + mo[2] - mo[3])};
}

double wrap_pi(double a) { return std::remainder(a, 2 * rigid::pi<double>()); }

/// What the controller and the log see of either model, in the 3D model's terms: position and
/// velocity in world axes (m, m/s), the Z-X-Y angles (rad) and the body rates (rad/s).
struct Measured {
  Vec3 p_w = Vec3::Zero(), v_w = Vec3::Zero();
  double roll = 0, pitch = 0, yaw = 0;
  Vec3 w_b = Vec3::Zero();
};

/// The angle of body z from world z for R = Rz(yaw) Rx(roll) Ry(pitch): body z is
/// Rz(yaw) (sin pitch, -sin roll cos pitch, cos roll cos pitch).
double tilt(const Measured& m) {
  const double cp = std::cos(m.pitch);
  return std::atan2(std::hypot(std::sin(m.pitch), std::sin(m.roll) * cp), std::cos(m.roll) * cp);
}

/// The target restricted to the y-z plane of the planar model: its y and z parts, zero yaw,
/// and the roll part (about x) of the feed-forward body rates.
Target in_plane(Target g) {
  g.r[0] = g.v[0] = g.a[0] = 0;
  g.yaw = 0;
  g.w_b = Vec3(g.w_b[0], 0, 0);
  g.dw_b = Vec3(g.dw_b[0], 0, 0);
  return g;
}

/// The notes' hover linearisation: PD on position gives the commanded acceleration, which
/// sets u1 and (through r1dd = g (th c psi + ph s psi), r2dd = g (th s psi - ph c psi)) the
/// roll and pitch commands; PD on the Z-X-Y angles and body rates gives the moments
/// M = I alpha. `planar` keeps y, z and roll only (the notes' planar model): one controller
/// for the 3D model, the planar model on SE2 and the 3D model restricted to the plane.
Rotors control(const Params& p, const Eigen::Matrix3d& inertia, const Measured& s, const Target& t,
               bool planar) {
  const Vec3 ep = t.r - s.p_w, ev = t.v - s.v_w;
  Vec3 acc = t.a;
  acc[0] += p.kd_xy * ev[0] + p.kp_xy * ep[0];
  acc[1] += p.kd_xy * ev[1] + p.kp_xy * ep[1];
  acc[2] += p.kd_z * ev[2] + p.kp_z * ep[2];
  if (planar) acc[0] = 0;
  const double u1 = p.mass * (p.g + acc[2]);
  const double lim = p.max_tilt * rigid::pi<double>() / 180;
  const double sy = std::sin(t.yaw), cy = std::cos(t.yaw);
  const double roll_c = std::clamp((acc[0] * sy - acc[1] * cy) / p.g, -lim, lim);
  const double pitch_c = planar ? 0 : std::clamp((acc[0] * cy + acc[1] * sy) / p.g, -lim, lim);
  const double yaw_c = planar ? 0 : t.yaw;
  // Rate errors against the reference's body angular velocity, plus its angular acceleration
  // (both zero except on the spline).
  const Vec3 alpha(
      p.kp_att * (roll_c - s.roll) + p.kd_att * (t.w_b[0] - s.w_b[0]) + t.dw_b[0],
      p.kp_att * (pitch_c - s.pitch) + p.kd_att * (t.w_b[1] - s.w_b[1]) + t.dw_b[1],
      p.kp_yaw * wrap_pi(yaw_c - s.yaw) + p.kd_yaw * (t.w_b[2] - s.w_b[2]) + t.dw_b[2]);
  Vec3 m = inertia * alpha;
  if (planar) m[1] = m[2] = 0;
  return rotor_speeds(p, u1, m);
}

/// The 3D Newton-Euler model: rigid::RigidBody's state (p_w, v_w, R_w_b, w_b) under the
/// rotors' wrench (gravity, thrust R (0, 0, u) in world axes, the moment in body axes),
/// stepped by RigidBody::step (RKMK4: RK4 for the translation, R exp(u) for the attitude).
class Model3D {
 public:
  using State = Body::State;

  Model3D(const Params& p, const Body& body) : p_(p), body_(body) {}

  /// At rest at p_w with attitude Rz(yaw) Rx(roll) Ry(pitch) (rad).
  State initial(const Vec3& p_w, double roll, double pitch, double yaw) const {
    State s;
    s.p_w = p_w;
    s.R_w_b = rigid::EulerZXYd::from_roll_pitch_yaw(roll, pitch, yaw).to_so3();
    return s;
  }

  Measured measure(const State& s) const {
    const auto e = rigid::EulerZXYd::from_so3(s.R_w_b);
    return {s.p_w, s.v_w, e.roll(), e.pitch(), e.yaw(), s.w_b};
  }

  /// One step of h seconds from time t with the rotor speeds w held over it: the wrench follows
  /// the attitude within the step (the thrust is along the body z axis).
  State step(const State& s, double t, double h, const Rotors& w) const {
    const RotorOutput r = rotor_output(p_, w);
    return body_.step(s, t, h, [&](double, const State& x) {
      rigid::Wrench<double> out;
      out.force_w = Vec3(0, 0, -p_.mass * p_.g) + x.R_w_b * Vec3(0, 0, r.thrust);
      out.moment_b = r.moment_b;
      return out;
    });
  }

 private:
  const Params& p_;
  const Body& body_;
};

/// The notes' planar quadrotor as a rigid body of the world's y-z plane on rigid::SE2.
/// Mapping: the plane's (y, z) are SE2's (x, y), and the body's (y_b, z_b) axes are the pose's
/// (x, y) axes, so that the normal x = y cross z is SE2's z and the SE2 angle, turning y
/// toward z, is the rotation Rx(phi) about x: phi is the 3D model's roll, with its sign. The
/// state is the pose T_w_b = (Rx(phi), (y, z)) and the body twist xi = (v_yb, v_zb, phi_dot)
/// (SE2's tangent order (vx, vy, w)), with
///
///     T_dot = T hat(xi),   m (v_dot + w x v) = (0, u) + R^T (0, -m g),   I_xx w_dot = M_x,
///
/// w x v = w (-v_zb, v_yb) in the plane, the thrust u along body z and M_x = L (F2 - F4).
class PlanarModel {
 public:
  /// The pose in the y-z plane and the body twist (v_yb, v_zb, phi_dot).
  struct State {
    rigid::SE2d T_w_b;
    Vec3 xi_b = Vec3::Zero();
  };

  PlanarModel(const Params& p, const Body& body)
      : p_(p), mass_(body.mass()), ixx_(body.inertia()(0, 0)) {}

  /// At rest at p_w = (0, y, z) with roll phi (rad); pitch and yaw do not exist in the plane.
  State initial(const Vec3& p_w, double roll, double, double) const {
    return {rigid::SE2d(roll, Eigen::Vector2d(p_w[1], p_w[2])), Vec3::Zero()};
  }

  /// The state in the 3D model's terms: the world velocity is R v.
  Measured measure(const State& s) const {
    const Eigen::Vector2d t = s.T_w_b.translation();
    const Eigen::Vector2d v = s.T_w_b.transform_vector(s.xi_b.head<2>());
    return {Vec3(0, t[0], t[1]), Vec3(0, v[0], v[1]), s.T_w_b.angle(), 0, 0, Vec3(s.xi_b[2], 0, 0)};
  }

  /// One step of h seconds with the rotor speeds w held over it, by RKMK4 on SE2 written as
  /// RigidBody::step is on SO3: the stage poses are T exp(u) with
  /// u' = J_r^-1(u) xi (SE2::right_jacobian_inverse), the twist advances by classical RK4,
  /// and the step ends at T exp(h/6 (a1 + 2 a2 + 2 a3 + a4)). Global error O(h^4).
  State step(const State& s, double, double h, const Rotors& w) const {
    const RotorOutput r = rotor_output(p_, w);
    const double torque = r.moment_b[0];
    const auto accel = [&](const rigid::SE2d& pose, const Vec3& xi) {
      return twist_rate(pose, xi, r.thrust, torque);
    };
    const auto dexpinv = [](const Vec3& u, const Vec3& xi) {
      return Vec3(rigid::SE2d::right_jacobian_inverse(u) * xi);
    };
    const double h2 = h / 2;
    const Vec3 a1 = s.xi_b, b1 = accel(s.T_w_b, s.xi_b);
    const Vec3 u2 = h2 * a1, x2 = s.xi_b + h2 * b1;
    const Vec3 a2 = dexpinv(u2, x2), b2 = accel(s.T_w_b * rigid::SE2d::exp(u2), x2);
    const Vec3 u3 = h2 * a2, x3 = s.xi_b + h2 * b2;
    const Vec3 a3 = dexpinv(u3, x3), b3 = accel(s.T_w_b * rigid::SE2d::exp(u3), x3);
    const Vec3 u4 = h * a3, x4 = s.xi_b + h * b3;
    const Vec3 a4 = dexpinv(u4, x4), b4 = accel(s.T_w_b * rigid::SE2d::exp(u4), x4);
    const double h6 = h / 6;
    return {s.T_w_b * rigid::SE2d::exp(Vec3(h6 * (a1 + 2 * (a2 + a3) + a4))),
            s.xi_b + h6 * (b1 + 2 * (b2 + b3) + b4)};
  }

 private:
  /// The body twist's rate: (v_dot, w_dot) = ((0, u)/m + R^T (0, -g) + w (v_zb, -v_yb),
  /// M_x / I_xx).
  Vec3 twist_rate(const rigid::SE2d& pose, const Vec3& xi, double thrust, double torque) const {
    const Eigen::Vector2d g_b = pose.rotation().matrix().transpose() * Eigen::Vector2d(0, -p_.g);
    return Vec3(g_b[0] + xi[2] * xi[1], thrust / mass_ + g_b[1] - xi[2] * xi[0], torque / ixx_);
  }

  const Params& p_;
  double mass_, ixx_;
};

/// What a flight reports besides its CSV.
struct Summary {
  double max_tilt = 0, max_err = 0, settle_time = 0, max_w = 0, min_w = 1e300;
  double max_yaw_err = 0;  // after the first knot (the start from rest)
  Vec3 final_p = Vec3::Zero();
};

/// The control loop shared by the models: every dt the controller sets the rotor speeds from
/// the sampled state (a zero-order hold), and the model advances by `substeps` integration
/// steps of dt / substeps. Writes a CSV row every `every` control steps (the planar columns
/// when `planar`).
template <class Model, class TargetAt>
Summary fly(const Model& model, typename Model::State s, const Params& p,
            const Eigen::Matrix3d& inertia, const TargetAt& target_at, bool planar, long n,
            double dt, int substeps, long every, double knot, double tol_settle, std::FILE* out) {
  Summary r;
  const double h = dt / substeps;
  for (long k = 0; k <= n; ++k) {
    const double t = double(k) * dt;
    const Target g = target_at(t);
    const Measured m = model.measure(s);
    const Rotors w = control(p, inertia, m, g, planar);
    const double err = (g.r - m.p_w).norm();
    r.max_tilt = std::max(r.max_tilt, tilt(m));
    r.max_err = std::max(r.max_err, err);
    if (t >= knot) r.max_yaw_err = std::max(r.max_yaw_err, std::abs(wrap_pi(g.yaw - m.yaw)));
    if (err > tol_settle) r.settle_time = t;
    for (double wi : w) {
      r.max_w = std::max(r.max_w, wi);
      r.min_w = std::min(r.min_w, wi);
    }
    if (k % every == 0) {
      if (planar)
        std::fprintf(out, "%.4f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g\n", t, m.p_w[1],
                     m.p_w[2], m.roll, m.v_w[1], m.v_w[2], m.w_b[0], w[0], w[1], w[2], w[3]);
      else
        std::fprintf(out,
                     "%.4f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,"
                     "%.6g,%.6g,%.6g\n",
                     t, m.p_w[0], m.p_w[1], m.p_w[2], m.v_w[0], m.v_w[1], m.v_w[2], m.yaw, m.roll,
                     m.pitch, m.w_b[0], m.w_b[1], m.w_b[2], w[0], w[1], w[2], w[3]);
    }
    r.final_p = m.p_w;
    if (k == n) break;
    for (int i = 0; i < substeps; ++i) s = model.step(s, t + double(i) * h, h, w);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "quadrotor-sim: the lecture notes' quadrotor, F_i = k_F w_i^2, M_i = k_M w_i^2, "
      "m r_ddot = (0, 0, -m g) + R (0, 0, u1), I w_dot = M - w x I w, with R = Rz(yaw) "
      "Rx(roll) Ry(pitch), flown by the notes' small-angle hover linearisation (PD position "
      "loop, PD attitude loop on the Z-X-Y angles) and integrated by rigid::RigidBody::step "
      "(RKMK4). --planar flies the notes' planar model, a rigid body of the y-z plane on "
      "rigid::SE2 (RKMK4 on SE2), with the same controller.");
  app.footer(
      "Rotors: 1 on +x, 2 on +y, 3 on -x, 4 on -y, so M = (L (F2 - F4), L (F3 - F1),\n"
      "M1 - M2 + M3 - M4). CSV columns: t,x,y,z,vx,vy,vz,yaw,roll,pitch,p,q,r,w1,w2,w3,w4\n"
      "(angles rad, body rates rad/s, rotor speeds rad/s); --planar: t,y,z,phi,vy,vz,phidot,\n"
      "w1,w2,w3,w4. The summary goes to stderr when the CSV goes to stdout.\n"
      "Planar model: the pose T_w_b in SE2 with the plane's (y, z) as SE2's (x, y) and the\n"
      "SE2 angle phi = the roll about x (y turns toward z), the body twist (v_yb, v_zb,\n"
      "phidot); m (v_dot + w x v) = (0, u1) + R^T (0, -m g), I_xx phi_ddot = L (F2 - F4).\n"
      "CSV vy, vz are world velocities R v. --planar-model 3d flies the plane with the 3D\n"
      "model instead (x, pitch and yaw held at zero), to compare the two.");
  Params p;
  std::string trajectory = "hover", output = "-", planar_model = "se2";
  double duration = 0, dt = 0.002, sample = 0.01, step_size = 0.5, radius = 0.5, rate = 1.0;
  double roll0 = 0, pitch0 = 0, yaw0 = 0;
  bool planar = false;
  double knot = 1.0;
  int substeps = 1;
  bool no_feedforward = false;
  app.add_option("--trajectory", trajectory,
                 "hover, step, circle, or spline (a cubic SE3 B-spline figure eight with yaw)")
      ->check(CLI::IsMember({"hover", "step", "circle", "spline"}))
      ->capture_default_str();
  app.add_option("--knot", knot, "spline: knot spacing (s)")->capture_default_str();
  app.add_flag("--no-feedforward", no_feedforward,
               "spline: without the angular velocity and acceleration feed-forward");
  auto* planar_flag =
      app.add_flag("--planar", planar,
                   "the notes' planar (y, z, phi) model; the target is the 3D one's y and z parts");
  app.add_option("--planar-model", planar_model,
                 "se2: a rigid body of the plane on rigid::SE2; 3d: the 3D model restricted to "
                 "the plane")
      ->check(CLI::IsMember({"se2", "3d"}))
      ->needs(planar_flag)
      ->capture_default_str();
  app.add_option("--duration", duration, "seconds (default 6; circle 4 turns)");
  app.add_option("--dt", dt, "control step (s): the rotor speeds are held over it")
      ->capture_default_str();
  app.add_option("--substeps", substeps, "integration steps per control step (of dt/substeps)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--sample", sample, "CSV sample period (s)")->capture_default_str();
  app.add_option("--output,-o", output, "CSV file, - for stdout")->capture_default_str();
  app.add_option("--step", step_size, "step: target (s, s, s/2) in 3D, (s, s/2) planar (m)")
      ->capture_default_str();
  app.add_option("--radius", radius, "circle radius; spline: figure-eight half-width (m)")
      ->capture_default_str();
  app.add_option("--rate", rate, "circle angular rate (rad/s)")->capture_default_str();
  app.add_option("--roll0", roll0, "initial roll (deg)")->capture_default_str();
  app.add_option("--pitch0", pitch0, "initial pitch (deg, 3D)")->capture_default_str();
  app.add_option("--yaw0", yaw0, "initial yaw (deg, 3D)")->capture_default_str();
  app.add_option("--mass", p.mass, "kg")->capture_default_str();
  app.add_option("--ixx", p.ixx, "kg m^2")->capture_default_str();
  app.add_option("--iyy", p.iyy, "kg m^2")->capture_default_str();
  app.add_option("--izz", p.izz, "kg m^2")->capture_default_str();
  app.add_option("--arm", p.arm, "arm length L (m)")->capture_default_str();
  app.add_option("--kf", p.k_f, "thrust coefficient k_F (N s^2)")->capture_default_str();
  app.add_option("--km", p.k_m, "moment coefficient k_M (N m s^2)")->capture_default_str();
  app.add_option("--w-max", p.w_max, "rotor speed limit (rad/s)")->capture_default_str();
  app.add_option("--kp-xy", p.kp_xy, "")->capture_default_str();
  app.add_option("--kd-xy", p.kd_xy, "")->capture_default_str();
  app.add_option("--kp-z", p.kp_z, "")->capture_default_str();
  app.add_option("--kd-z", p.kd_z, "")->capture_default_str();
  app.add_option("--kp-att", p.kp_att, "roll and pitch")->capture_default_str();
  app.add_option("--kd-att", p.kd_att, "roll and pitch")->capture_default_str();
  app.add_option("--kp-yaw", p.kp_yaw, "")->capture_default_str();
  app.add_option("--kd-yaw", p.kd_yaw, "")->capture_default_str();
  app.add_option("--max-tilt", p.max_tilt, "commanded roll/pitch limit (deg)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  const double pi = rigid::pi<double>(), deg = pi / 180;
  // The spline: 8 knots a lap, two laps (19 control poses, 16 segments).
  const int spline_points = 19;
  if (duration <= 0)
    duration = trajectory == "circle"   ? 4 * 2 * pi / rate
               : trajectory == "spline" ? (spline_points - 3) * knot
                                        : 6;
  if (trajectory == "spline" && !(knot > 0)) {
    std::fprintf(stderr, "quadrotor-sim: need --knot > 0\n");
    return 2;
  }
  if (!(dt > 0) || !(sample >= dt) || !(duration / dt < 1e8)) {
    std::fprintf(stderr, "quadrotor-sim: need 0 < dt <= sample and duration/dt < 1e8\n");
    return 2;
  }

  try {
    const Body body(p.mass, Vec3(p.ixx, p.iyy, p.izz).asDiagonal().toDenseMatrix());
    const auto spline = figure_eight(radius, trajectory == "spline" ? knot : 1.0, spline_points);
    const auto target_at = [&](double t) {
      Target g;
      if (trajectory == "spline") {
        g = spline_target(spline, t);
        if (no_feedforward) g.w_b = g.dw_b = Vec3::Zero();
      } else if (trajectory == "step") {
        g.r = Vec3(step_size, step_size, step_size / 2);
      } else if (trajectory == "circle") {
        const double c = std::cos(rate * t), s = std::sin(rate * t);
        g.r = Vec3(radius * c, radius * s, 0);
        g.v = Vec3(-radius * rate * s, radius * rate * c, 0);
        g.a = Vec3(-radius * rate * rate * c, -radius * rate * rate * s, 0);
      }
      return planar ? in_plane(g) : g;
    };

    Vec3 p0 = target_at(0).r;
    if (trajectory == "step") p0.setZero();

    std::FILE* out = output == "-" ? stdout : std::fopen(output.c_str(), "w");
    if (!out) {
      std::fprintf(stderr, "quadrotor-sim: cannot open %s\n", output.c_str());
      return 2;
    }
    std::FILE* summary = output == "-" ? stderr : stdout;
    std::fprintf(out, planar ? "t,y,z,phi,vy,vz,phidot,w1,w2,w3,w4\n"
                             : "t,x,y,z,vx,vy,vz,yaw,roll,pitch,p,q,r,w1,w2,w3,w4\n");

    const long n = std::lround(duration / dt);
    const long every = std::max(1L, std::lround(sample / dt));
    const Vec3 r_final_target = target_at(duration).r;
    const double tol_settle = trajectory == "step" ? 0.02 * step_size : 0.0;
    const auto run = [&](const auto& model, double pitch, double yaw) {
      return fly(model, model.initial(p0, roll0 * deg, pitch, yaw), p, body.inertia(), target_at,
                 planar, n, dt, substeps, every, knot, tol_settle, out);
    };
    const bool on_se2 = planar && planar_model == "se2";
    const Summary r = on_se2   ? run(PlanarModel(p, body), 0.0, 0.0)
                      : planar ? run(Model3D(p, body), 0.0, 0.0)
                               : run(Model3D(p, body), pitch0 * deg, yaw0 * deg);
    if (out != stdout) std::fclose(out);

    const double hover_w = std::sqrt(p.mass * p.g / (4 * p.k_f));
    std::fprintf(summary, "model: %s, trajectory: %s, duration %g s, dt %g s\n",
                 on_se2   ? "planar (y, z, phi) on SE2"
                 : planar ? "planar (y, z, phi) through the 3D model"
                          : "3D Newton-Euler",
                 trajectory.c_str(), duration, dt);
    std::fprintf(summary,
                 "controller: small-angle hover linearisation (PD position, PD attitude)\n");
    std::fprintf(summary, "hover rotor speed: %.6g rad/s\n", hover_w);
    std::fprintf(summary, "final position: %.9g %.9g %.9g\n", r.final_p[0], r.final_p[1],
                 r.final_p[2]);
    std::fprintf(summary, "final error: %.6g m\n", (r_final_target - r.final_p).norm());
    std::fprintf(summary, "max error: %.6g m\n", r.max_err);
    std::fprintf(summary, "max tilt: %.6g deg\n", r.max_tilt / deg);
    std::fprintf(summary, "rotor speeds: %.6g to %.6g rad/s\n", r.min_w, r.max_w);
    if (trajectory == "step") std::fprintf(summary, "settling time (2%%): %.4g s\n", r.settle_time);
    if (trajectory == "spline")
      std::fprintf(summary, "max yaw error after %g s: %.6g deg\n", knot, r.max_yaw_err / deg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quadrotor-sim: %s\n", e.what());
    return 2;
  }
  return 0;
}
