// quadrotor-sim: the lecture notes' quadrotor (Newton-Euler, Z-X-Y angles) flown by the notes'
// small-angle hover linearisation, integrated with rigid::RigidBody (RKMK4 on SO3).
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
using State = Body::State;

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

/// Rotor speeds (rad/s) realising thrust u1 and body moments M within 0 <= w_i <= w_max, by
/// inverting u1 = sum F_i, M = (L (F2 - F4), L (F3 - F1), g (F1 - F2 + F3 - F4)), g = k_M/k_F.
std::array<double, 4> rotor_speeds(const Params& p, double u1, const Vec3& m) {
  const double gam = p.k_m / p.k_f, l = p.arm;
  const std::array<double, 4> f = {
      u1 / 4 - m[1] / (2 * l) + m[2] / (4 * gam), u1 / 4 + m[0] / (2 * l) - m[2] / (4 * gam),
      u1 / 4 + m[1] / (2 * l) + m[2] / (4 * gam), u1 / 4 - m[0] / (2 * l) - m[2] / (4 * gam)};
  std::array<double, 4> w{};
  for (int i = 0; i < 4; ++i)
    w[std::size_t(i)] = std::min(p.w_max, std::sqrt(std::max(0.0, f[std::size_t(i)] / p.k_f)));
  return w;
}

/// The notes' rotor model: the wrench of rotor speeds w at attitude R (thrust along body z).
rigid::Wrench<double> rotor_wrench(const Params& p, const std::array<double, 4>& w,
                                   const rigid::SO3d& r) {
  std::array<double, 4> f{}, mo{};
  for (std::size_t i = 0; i < 4; ++i) {
    f[i] = p.k_f * w[i] * w[i];
    mo[i] = p.k_m * w[i] * w[i];
  }
  rigid::Wrench<double> out;
  out.force_w = Vec3(0, 0, -p.mass * p.g) + r * Vec3(0, 0, f[0] + f[1] + f[2] + f[3]);
  out.moment_b = Vec3(p.arm * (f[1] - f[3]), p.arm * (f[2] - f[0]), mo[0] - mo[1] + mo[2] - mo[3]);
  return out;
}

double wrap_pi(double a) { return std::remainder(a, 2 * rigid::pi<double>()); }

/// The notes' hover linearisation: PD on position gives the commanded acceleration, which
/// sets u1 and (through r1dd = g (th c psi + ph s psi), r2dd = g (th s psi - ph c psi)) the
/// roll and pitch commands; PD on the Z-X-Y angles and body rates gives the moments.
/// `planar` keeps y, z and roll only (the notes' planar model).
std::array<double, 4> control(const Params& p, const Body& body, const State& s, const Target& t,
                              bool planar) {
  const auto e = rigid::EulerZXYd::from_so3(s.R_w_b);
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
      p.kp_att * (roll_c - e.roll()) + p.kd_att * (t.w_b[0] - s.w_b[0]) + t.dw_b[0],
      p.kp_att * (pitch_c - e.pitch()) + p.kd_att * (t.w_b[1] - s.w_b[1]) + t.dw_b[1],
      p.kp_yaw * wrap_pi(yaw_c - e.yaw()) + p.kd_yaw * (t.w_b[2] - s.w_b[2]) + t.dw_b[2]);
  Vec3 m = body.inertia() * alpha;
  if (planar) m[1] = m[2] = 0;
  return rotor_speeds(p, u1, m);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "quadrotor-sim: the lecture notes' quadrotor, F_i = k_F w_i^2, M_i = k_M w_i^2, "
      "m r_ddot = (0, 0, -m g) + R (0, 0, u1), I w_dot = M - w x I w, with R = Rz(yaw) "
      "Rx(roll) Ry(pitch), flown by the notes' small-angle hover linearisation (PD position "
      "loop, PD attitude loop on the Z-X-Y angles) and integrated by rigid::RigidBody::step "
      "(RKMK4).");
  app.footer(
      "Rotors: 1 on +x, 2 on +y, 3 on -x, 4 on -y, so M = (L (F2 - F4), L (F3 - F1),\n"
      "M1 - M2 + M3 - M4). CSV columns: t,x,y,z,vx,vy,vz,yaw,roll,pitch,p,q,r,w1,w2,w3,w4\n"
      "(angles rad, body rates rad/s, rotor speeds rad/s); --planar: t,y,z,phi,vy,vz,phidot,\n"
      "w1,w2,w3,w4. The summary goes to stderr when the CSV goes to stdout.");
  Params p;
  std::string trajectory = "hover", output = "-";
  double duration = 0, dt = 0.002, sample = 0.01, step_size = 0.5, radius = 0.5, rate = 1.0;
  double roll0 = 0, pitch0 = 0, yaw0 = 0;
  bool planar = false;
  double knot = 1.0;
  bool no_feedforward = false;
  app.add_option("--trajectory", trajectory,
                 "hover, step, circle, or spline (a cubic SE3 B-spline figure eight with yaw)")
      ->check(CLI::IsMember({"hover", "step", "circle", "spline"}))
      ->capture_default_str();
  app.add_option("--knot", knot, "spline: knot spacing (s)")->capture_default_str();
  app.add_flag("--no-feedforward", no_feedforward,
               "spline: without the angular velocity and acceleration feed-forward");
  app.add_flag("--planar", planar, "the notes' planar (y, z, phi) model");
  app.add_option("--duration", duration, "seconds (default 6; circle 4 turns)");
  app.add_option("--dt", dt, "integration and control step (s)")->capture_default_str();
  app.add_option("--sample", sample, "CSV sample period (s)")->capture_default_str();
  app.add_option("--output,-o", output, "CSV file, - for stdout")->capture_default_str();
  app.add_option("--step", step_size, "step: target (s, s, s/2) in 3D, (s, s/2) planar (m)")
      ->capture_default_str();
  app.add_option("--radius", radius, "circle radius; spline: figure-eight half-width (m)")
      ->capture_default_str();
  app.add_option("--rate", rate, "circle angular rate (rad/s)")->capture_default_str();
  app.add_option("--roll0", roll0, "initial roll (deg)")->capture_default_str();
  app.add_option("--pitch0", pitch0, "initial pitch (deg)")->capture_default_str();
  app.add_option("--yaw0", yaw0, "initial yaw (deg)")->capture_default_str();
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
        g.r =
            planar ? Vec3(0, step_size, step_size / 2) : Vec3(step_size, step_size, step_size / 2);
      } else if (trajectory == "circle") {
        const double c = std::cos(rate * t), s = std::sin(rate * t);
        g.r = Vec3(radius * c, radius * s, 0);
        g.v = Vec3(-radius * rate * s, radius * rate * c, 0);
        g.a = Vec3(-radius * rate * rate * c, -radius * rate * rate * s, 0);
        if (planar) {
          // The planar model flies the circle's y component.
          g.r[0] = g.v[0] = g.a[0] = 0;
        }
      }
      return g;
    };

    State s;
    s.p_w = target_at(0).r;
    if (trajectory == "step") s.p_w.setZero();
    s.R_w_b =
        planar
            ? rigid::SO3d::rot_x(roll0 * deg)
            : rigid::EulerZXYd::from_roll_pitch_yaw(roll0 * deg, pitch0 * deg, yaw0 * deg).to_so3();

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
    double max_tilt = 0, max_err = 0, settle_time = 0, max_w = 0, min_w = 1e300;
    double max_yaw_err = 0;  // after the first knot (the start from rest)
    const Vec3 r_final_target = target_at(duration).r;
    const double tol_settle = trajectory == "step" ? 0.02 * step_size : 0.0;
    for (long k = 0; k <= n; ++k) {
      const double t = double(k) * dt;
      const Target g = target_at(t);
      // Zero-order hold: the rotor speeds are set once per step, the wrench follows the
      // attitude within the step (the thrust is along the body z axis).
      const auto w = control(p, body, s, g, planar);
      const double err = (g.r - s.p_w).norm();
      const Vec3 zb = s.R_w_b * Vec3::UnitZ();  // tilt: angle of body z from world z
      const double tilt = std::atan2(std::hypot(zb[0], zb[1]), zb[2]);
      max_tilt = std::max(max_tilt, tilt);
      max_err = std::max(max_err, err);
      if (t >= knot)
        max_yaw_err = std::max(
            max_yaw_err, std::abs(wrap_pi(g.yaw - rigid::EulerZXYd::from_so3(s.R_w_b).yaw())));
      if (trajectory == "step" && err > tol_settle) settle_time = t;
      for (double wi : w) {
        max_w = std::max(max_w, wi);
        min_w = std::min(min_w, wi);
      }
      if (k % every == 0) {
        const auto e = rigid::EulerZXYd::from_so3(s.R_w_b);
        if (planar)
          std::fprintf(out, "%.4f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g\n", t, s.p_w[1],
                       s.p_w[2], e.roll(), s.v_w[1], s.v_w[2], s.w_b[0], w[0], w[1], w[2], w[3]);
        else
          std::fprintf(out,
                       "%.4f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,"
                       "%.6g,%.6g,%.6g\n",
                       t, s.p_w[0], s.p_w[1], s.p_w[2], s.v_w[0], s.v_w[1], s.v_w[2], e.yaw(),
                       e.roll(), e.pitch(), s.w_b[0], s.w_b[1], s.w_b[2], w[0], w[1], w[2], w[3]);
      }
      if (k == n) break;
      s = body.step(s, t, dt, [&](double, const State& x) { return rotor_wrench(p, w, x.R_w_b); });
    }
    if (out != stdout) std::fclose(out);

    const double hover_w = std::sqrt(p.mass * p.g / (4 * p.k_f));
    std::fprintf(summary, "model: %s, trajectory: %s, duration %g s, dt %g s\n",
                 planar ? "planar (y, z, phi)" : "3D Newton-Euler", trajectory.c_str(), duration,
                 dt);
    std::fprintf(summary,
                 "controller: small-angle hover linearisation (PD position, PD attitude)\n");
    std::fprintf(summary, "hover rotor speed: %.6g rad/s\n", hover_w);
    std::fprintf(summary, "final position: %.9g %.9g %.9g\n", s.p_w[0], s.p_w[1], s.p_w[2]);
    std::fprintf(summary, "final error: %.6g m\n", (r_final_target - s.p_w).norm());
    std::fprintf(summary, "max error: %.6g m\n", max_err);
    std::fprintf(summary, "max tilt: %.6g deg\n", max_tilt / deg);
    std::fprintf(summary, "rotor speeds: %.6g to %.6g rad/s\n", min_w, max_w);
    if (trajectory == "step") std::fprintf(summary, "settling time (2%%): %.4g s\n", settle_time);
    if (trajectory == "spline")
      std::fprintf(summary, "max yaw error after %g s: %.6g deg\n", knot, max_yaw_err / deg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quadrotor-sim: %s\n", e.what());
    return 2;
  }
  return 0;
}
