// rigid-chain: forward kinematics and Jacobians of a screw chain (product of exponentials).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "parse_numbers.hpp"
#include "rigid/rigid.hpp"

namespace {

using rigid::SE3d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct Joint {
  std::string type;  // revolute or prismatic
  Vec3 axis;
  Vec3 point;  // a point on a revolute axis (unused for prismatic)
};

/// Numbers of a whitespace/comma separated field list; throws InputError.
std::vector<double> numbers(const std::vector<std::string_view>& f, std::size_t first) {
  std::vector<double> v;
  for (std::size_t i = first; i < f.size(); ++i) v.push_back(rigid_convert::parse_number(f[i]));
  return v;
}

/// "revolute ax ay az px py pz" or "prismatic ax ay az".
Joint parse_joint(const std::vector<std::string_view>& f) {
  Joint j;
  j.type = std::string(f.at(0));
  const std::vector<double> v = numbers(f, 1);
  if (j.type == "revolute" && v.size() == 6) {
    j.axis = Vec3(v[0], v[1], v[2]);
    j.point = Vec3(v[3], v[4], v[5]);
  } else if (j.type == "prismatic" && v.size() == 3) {
    j.axis = Vec3(v[0], v[1], v[2]);
    j.point.setZero();
  } else {
    throw rigid_convert::InputError(
        "a joint is 'revolute AX AY AZ PX PY PZ' or 'prismatic AX AY AZ', got '" + j.type +
        "' with " + std::to_string(v.size()) + " numbers");
  }
  return j;
}

/// Values that print as zero print without a sign ("-0.000000" is rounding noise).
double clean(double x) { return std::abs(x) < 5e-10 ? 0.0 : x; }

void show(const char* label, const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("  %-10s [", i == 0 ? label : "");
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %12.6f", clean(m(i, j)));
    std::printf(" ]\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "rigid-chain: forward kinematics T(q) = exp(S1 q1) ... exp(Sn qn) M of a screw chain, "
      "its Z-X-Y angles and its space and body Jacobians");
  app.footer(
      "Joints are space-frame screws at home: 'revolute AX AY AZ PX PY PZ' (axis through the\n"
      "point, right-hand rule, q in radians) or 'prismatic AX AY AZ' (q in metres); twists\n"
      "are (v, w), linear first. A chain file has one joint per line and optionally a line\n"
      "'home X Y Z [YAW ROLL PITCH]' (Z-X-Y angles, radians) and a line 'q Q1 ... Qn';\n"
      "'#' starts a comment. Without --joint or --file the chain is the lecture notes'\n"
      "revolute-prismatic arm: revolute about z at the origin, prismatic along z, home\n"
      "translation (0, l2 + l3, l1 - l4).");
  std::vector<std::string> joint_specs;
  std::string file;
  std::vector<double> home_t, home_zxy, q;
  double l1 = 0.5, l2 = 0.3, l3 = 0.2, l4 = 0.1;
  app.add_option("--joint", joint_specs, "a joint, e.g. --joint 'revolute 0 0 1 0 0 0'");
  app.add_option("--file", file, "a chain file")->check(CLI::ExistingFile);
  app.add_option("--home", home_t, "home translation X Y Z")->expected(3);
  app.add_option("--home-zxy", home_zxy, "home orientation, Z-X-Y angles YAW ROLL PITCH")
      ->expected(3);
  app.add_option("-q,--q", q, "joint values Q1 ... Qn");
  app.add_option("--l1", l1, "default chain: height of the first link")->capture_default_str();
  app.add_option("--l2", l2, "default chain: first horizontal offset")->capture_default_str();
  app.add_option("--l3", l3, "default chain: second horizontal offset")->capture_default_str();
  app.add_option("--l4", l4, "default chain: drop of the tool")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    std::vector<Joint> joints;
    std::vector<std::string_view> f;
    for (const auto& s : joint_specs) {
      rigid_convert::split_fields(s, f);
      if (f.empty()) throw rigid_convert::InputError("empty --joint");
      joints.push_back(parse_joint(f));
    }
    if (!file.empty()) {
      std::ifstream in(file);
      rigid_convert::for_each_record(in, file, [&](const std::vector<std::string_view>& fields) {
        if (fields[0] == "home") {
          const auto v = numbers(fields, 1);
          if (v.size() != 3 && v.size() != 6)
            throw rigid_convert::InputError("'home' takes 3 or 6 numbers");
          home_t.assign(v.begin(), v.begin() + 3);
          if (v.size() == 6) home_zxy.assign(v.begin() + 3, v.end());
        } else if (fields[0] == "q") {
          if (q.empty()) q = numbers(fields, 1);  // the command line wins
        } else {
          joints.push_back(parse_joint(fields));
        }
      });
    }
    const bool default_chain = joints.empty();
    if (default_chain) {
      joints.push_back({"revolute", Vec3::UnitZ(), Vec3::Zero()});
      joints.push_back({"prismatic", Vec3::UnitZ(), Vec3::Zero()});
      if (home_t.empty()) home_t = {0, l2 + l3, l1 - l4};
      if (q.empty()) q = {rigid::pi<double>() / 6, 0.25};
    }
    if (home_t.empty()) home_t = {0, 0, 0};
    if (q.empty()) q.assign(joints.size(), 0.0);
    if (q.size() != joints.size())
      throw rigid_convert::InputError("expected " + std::to_string(joints.size()) +
                                      " joint values, got " + std::to_string(q.size()));

    const rigid::SO3d home_r =
        home_zxy.empty() ? rigid::SO3d()
                         : rigid::EulerZXYd(home_zxy[0], home_zxy[1], home_zxy[2]).to_so3();
    const SE3d home(home_r, Vec3(home_t[0], home_t[1], home_t[2]));
    std::vector<Vec6> screws;
    for (const auto& j : joints)
      screws.push_back(j.type == "revolute" ? rigid::revolute_screw(j.axis, j.point)
                                            : rigid::prismatic_screw(j.axis));
    const rigid::ScrewChain<double> chain(screws, home);
    const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), Eigen::Index(q.size()));

    if (default_chain)
      std::printf("Revolute-prismatic chain of the notes: l1 = %g, l2 = %g, l3 = %g, l4 = %g\n", l1,
                  l2, l3, l4);
    std::printf("Joints (space frame, at home):\n");
    for (std::size_t i = 0; i < joints.size(); ++i)
      std::printf("  %zu: %-9s axis (%g, %g, %g)  point (%g, %g, %g)  q = %.17g\n", i + 1,
                  joints[i].type.c_str(), joints[i].axis[0], joints[i].axis[1], joints[i].axis[2],
                  joints[i].point[0], joints[i].point[1], joints[i].point[2], q[i]);
    show("S =", chain.space_screws());
    show("M =", home.matrix());

    const SE3d t = chain.forward(qv);
    std::printf("End-effector pose T(q):\n");
    show("T =", t.matrix());
    const auto zxy = rigid::EulerZXYd::from_so3(t.rotation());
    std::printf("  Z-X-Y angles (rad): yaw %.9f  roll %.9f  pitch %.9f%s\n", clean(zxy.yaw()),
                clean(zxy.roll()), clean(zxy.pitch()),
                zxy.is_gimbal_locked() ? "  (gimbal lock)" : "");
    std::printf("Space Jacobian J_s(q) (rows v then w; vee(Tdot T^-1) = J_s qdot):\n");
    show("J_s =", chain.space_jacobian(qv));
    std::printf("Body Jacobian J_b(q) (rows v then w; vee(T^-1 Tdot) = J_b qdot):\n");
    show("J_b =", chain.body_jacobian(qv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rigid-chain: %s\n", e.what());
    return 2;
  }
  return 0;
}
