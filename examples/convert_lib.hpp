// Parsing, conversion and formatting for rigid-convert, kept out of main() so that the number
// parser and the representation table can be unit-tested (and fuzzed) on their own.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "parse_numbers.hpp"
#include "rigid/rigid.hpp"

namespace rigid_convert {

enum class Kind {
  quat_wxyz,
  quat_xyzw,
  matrix,
  axis_angle,
  rotvec,
  mrp,
  euler,
  pose_matrix,
  twist,
  pose2
};

/// A representation: its kind and, for Euler angles, the intrinsic sequence (index into
/// euler_table()) and whether the user wrote it extrinsic (lower case, SciPy's rule).
struct Rep {
  Kind kind = Kind::matrix;
  int euler_index = -1;
  bool extrinsic = false;
  std::string name;  // as the user spells it, e.g. "euler:zxy"
};

/// One Euler sequence, dispatched to the Euler template at compile time.
struct EulerEntry {
  const char* name;  // intrinsic, upper case
  rigid::SO3d (*to_so3)(const Eigen::Vector3d& angles);
  Eigen::Vector3d (*from_so3)(const rigid::SO3d& r);
  /// The angles of the reversed (extrinsic) sequence, SciPy's principal solution for it.
  Eigen::Vector3d (*from_so3_extrinsic)(const rigid::SO3d& r);
};

template <int A0, int A1, int A2>
EulerEntry euler_entry() {
  using E = rigid::Euler<double, A0, A1, A2>;
  return {E::name(), [](const Eigen::Vector3d& a) { return E(a[0], a[1], a[2]).to_so3(); },
          [](const rigid::SO3d& r) { return Eigen::Vector3d(E::from_so3(r).angles()); },
          [](const rigid::SO3d& r) { return Eigen::Vector3d(E::from_so3(r).to_extrinsic()); }};
}

/// The twelve intrinsic sequences.
inline const std::array<EulerEntry, 12>& euler_table() {
  static const std::array<EulerEntry, 12> table = {
      euler_entry<0, 1, 2>(), euler_entry<0, 2, 1>(), euler_entry<1, 0, 2>(),
      euler_entry<1, 2, 0>(), euler_entry<2, 0, 1>(), euler_entry<2, 1, 0>(),
      euler_entry<0, 1, 0>(), euler_entry<0, 2, 0>(), euler_entry<1, 0, 1>(),
      euler_entry<1, 2, 1>(), euler_entry<2, 0, 2>(), euler_entry<2, 1, 2>()};
  return table;
}

/// The representations `--to all` prints (Euler angles as the headline Z-X-Y).
inline const std::vector<std::string>& all_rep_names() {
  static const std::vector<std::string> names = {"quat-wxyz",   "quat-xyzw", "matrix",
                                                 "axis-angle",  "rotvec",    "euler:ZXY",
                                                 "pose-matrix", "twist"};
  return names;
}

/// Parses a representation name; throws InputError for an unknown one.
inline Rep parse_rep(const std::string& s) {
  Rep r;
  r.name = s;
  if (s == "quat-wxyz")
    r.kind = Kind::quat_wxyz;
  else if (s == "quat-xyzw")
    r.kind = Kind::quat_xyzw;
  else if (s == "matrix")
    r.kind = Kind::matrix;
  else if (s == "axis-angle")
    r.kind = Kind::axis_angle;
  else if (s == "rotvec")
    r.kind = Kind::rotvec;
  else if (s == "mrp")
    r.kind = Kind::mrp;
  else if (s == "pose-matrix")
    r.kind = Kind::pose_matrix;
  else if (s == "pose2")
    r.kind = Kind::pose2;
  else if (s == "twist")
    r.kind = Kind::twist;
  else if (s.rfind("euler:", 0) == 0) {
    const std::string seq = s.substr(6);
    const auto all_of = [&](char lo) {
      for (char c : seq)
        if (c < lo || c > lo + 2) return false;
      return true;
    };
    const bool upper = seq.size() == 3 && all_of('X');
    const bool lower = seq.size() == 3 && all_of('x');
    std::string intrinsic;
    // Extrinsic a-b-c (fixed axes) is intrinsic C-B-A with the angles reversed.
    if (upper) intrinsic = seq;
    if (lower)
      for (int i = 2; i >= 0; --i) intrinsic += char(seq[std::size_t(i)] - 'x' + 'X');
    for (std::size_t i = 0; i < euler_table().size(); ++i)
      if (intrinsic == euler_table()[i].name) r.euler_index = int(i);
    if (r.euler_index < 0)
      throw InputError("unknown Euler sequence '" + seq +
                       "': expected three axes from XYZ (intrinsic) or xyz (extrinsic), no two "
                       "consecutive equal, e.g. ZXY or zyz");
    r.kind = Kind::euler;
    r.extrinsic = lower;
  } else {
    throw InputError(
        "unknown representation '" + s +
        "': expected quat-wxyz, quat-xyzw, matrix, axis-angle, rotvec, mrp, euler:SEQ, "
        "pose-matrix, twist or pose2");
  }
  return r;
}

/// How many numbers a representation takes (pose-matrix: 12 or 16, reported as 12).
inline std::string expected_count(const Rep& r) {
  switch (r.kind) {
    case Kind::quat_wxyz:
    case Kind::quat_xyzw:
    case Kind::axis_angle:
      return "4";
    case Kind::matrix:
      return "9";
    case Kind::rotvec:
    case Kind::mrp:
    case Kind::euler:
    case Kind::pose2:
      return "3";
    case Kind::pose_matrix:
      return "12 or 16";
    case Kind::twist:
      return "6";
  }
  return "?";
}

inline bool count_ok(const Rep& r, std::size_t n) {
  if (r.kind == Kind::pose_matrix) return n == 12 || n == 16;
  return std::to_string(n) == expected_count(r);
}

/// Options that change the numbers.
struct Options {
  bool degrees = false;  // angles (axis-angle angle, rotvec, Euler) in degrees
  bool project = false;  // project a non-orthonormal matrix onto SO(3)
};

constexpr double deg = 3.14159265358979323846 / 180.0;

inline rigid::SO3d rotation_from_matrix(const Eigen::Matrix3d& m, const Options& o) {
  try {
    return o.project ? rigid::SO3d::project(m) : rigid::SO3d::from_matrix(m);
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    // Keep the library's reason, drop its function prefix.
    const auto colon = msg.find(": ");
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    throw InputError("not a rotation: " + msg + (o.project ? "" : " (use --project)"));
  }
}

/// Numbers in representation `r` to a pose (rotations get a zero translation); unchecked
/// for overflow, see to_pose.
inline rigid::SE3d to_pose_raw(const Rep& r, const std::vector<double>& v, const Options& o) {
  if (!count_ok(r, v.size()))
    throw InputError("expected " + expected_count(r) + " numbers for " + r.name + ", got " +
                     std::to_string(v.size()));
  const double a = o.degrees ? deg : 1.0;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto from_quat = [&](const rigid::Quaterniond& q) {
    try {
      return rigid::SE3d(rigid::SO3d::from_quaternion(q), zero);
    } catch (const std::invalid_argument&) {
      throw InputError("not a rotation: the quaternion is zero");
    }
  };
  switch (r.kind) {
    case Kind::quat_wxyz:
      return from_quat(rigid::Quaterniond::from_wxyz(v[0], v[1], v[2], v[3]));
    case Kind::quat_xyzw:
      return from_quat(rigid::Quaterniond::from_xyzw(v[0], v[1], v[2], v[3]));
    case Kind::matrix: {
      Eigen::Matrix3d m;
      m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      return rigid::SE3d(rotation_from_matrix(m, o), zero);
    }
    case Kind::axis_angle: {
      // Scaled to max |component| = 1 first: SO3::from_axis_angle divides sin(angle/2) by
      // |axis|, which overflows for a subnormal axis.
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      const double big = axis.cwiseAbs().maxCoeff();
      if (!(big > 0)) throw InputError("the axis of axis-angle is zero");
      return rigid::SE3d(rigid::SO3d::from_axis_angle(Eigen::Vector3d(axis / big), v[3] * a), zero);
    }
    case Kind::rotvec:
      return rigid::SE3d(rigid::SO3d::exp(Eigen::Vector3d(v[0], v[1], v[2]) * a), zero);
    case Kind::mrp:
      return rigid::SE3d(rigid::SO3d::from_mrp(Eigen::Vector3d(v[0], v[1], v[2])), zero);
    case Kind::euler: {
      Eigen::Vector3d ang(v[0] * a, v[1] * a, v[2] * a);
      if (r.extrinsic) ang.reverseInPlace();
      return rigid::SE3d(euler_table()[std::size_t(r.euler_index)].to_so3(ang), zero);
    }
    case Kind::pose_matrix: {
      Eigen::Matrix3d m;
      m << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
      if (v.size() == 16 && !(v[12] == 0 && v[13] == 0 && v[14] == 0 && v[15] == 1))
        throw InputError("the bottom row of pose-matrix is not (0, 0, 0, 1)");
      return rigid::SE3d(rotation_from_matrix(m, o), Eigen::Vector3d(v[3], v[7], v[11]));
    }
    case Kind::twist: {
      Eigen::Matrix<double, 6, 1> xi;
      xi << v[0], v[1], v[2], v[3], v[4], v[5];
      return rigid::SE3d::exp(xi);
    }
    case Kind::pose2:
      return rigid::SE2d::from_xy_theta(v[0], v[1], v[2] * a).to_se3();
  }
  throw InputError("unknown representation");
}

/// Numbers in representation `r` to a pose. Throws InputError for a wrong count or a value
/// that is not a rotation or pose, and for one so large that the result overflows (e.g. a
/// rotation vector beyond 1e154, whose squared norm is inf).
inline rigid::SE3d to_pose(const Rep& r, const std::vector<double>& v, const Options& o) {
  const rigid::SE3d t = to_pose_raw(r, v, o);
  if (!Eigen::Map<const Eigen::Matrix<double, 7, 1>>(t.data()).allFinite())
    throw InputError("the value is too large to convert: the result is not finite");
  return t;
}

/// A pose in representation `r`, unchecked; see from_pose.
inline void from_pose_raw(const Rep& r, const rigid::SE3d& t, const Options& o,
                          std::vector<double>& out) {
  out.clear();
  const double a = o.degrees ? 1.0 / deg : 1.0;
  const rigid::SO3d rot = t.rotation();
  const auto push3 = [&](const Eigen::Vector3d& x, double s) {
    for (int i = 0; i < 3; ++i) out.push_back(x[i] * s);
  };
  switch (r.kind) {
    case Kind::quat_wxyz:
    case Kind::quat_xyzw: {
      // One representative: w >= 0.
      Eigen::Vector4d q = rot.quaternion().wxyz();
      if (q[0] < 0) q = -q;
      if (r.kind == Kind::quat_wxyz)
        out = {q[0], q[1], q[2], q[3]};
      else
        out = {q[1], q[2], q[3], q[0]};
      return;
    }
    case Kind::matrix: {
      const Eigen::Matrix3d m = rot.matrix();
      for (int i = 0; i < 3; ++i) push3(m.row(i).transpose(), 1.0);
      return;
    }
    case Kind::axis_angle: {
      auto aa = rot.axis_angle();
      if (!aa.axis.allFinite()) {
        // SO3::axis_angle divides by |vec(q)|, which overflows for a subnormal angle: rescale.
        const Eigen::Vector4d q = rot.quaternion().wxyz();
        Eigen::Vector3d u = q.tail<3>() * (q[0] < 0 ? -1.0 : 1.0);
        aa.axis = (u / u.cwiseAbs().maxCoeff()).normalized();
      }
      push3(aa.axis, 1.0);
      out.push_back(aa.angle * a);
      return;
    }
    case Kind::rotvec:
      push3(rot.log(), a);
      return;
    case Kind::mrp:
      push3(rot.mrp(), 1.0);
      return;
    case Kind::euler: {
      const EulerEntry& e = euler_table()[std::size_t(r.euler_index)];
      push3(r.extrinsic ? e.from_so3_extrinsic(rot) : e.from_so3(rot), a);
      return;
    }
    case Kind::pose_matrix: {
      const Eigen::Matrix<double, 3, 4> m = t.matrix3x4();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) out.push_back(m(i, j));
      return;
    }
    case Kind::twist: {
      const Eigen::Matrix<double, 6, 1> xi = t.log();
      for (int i = 0; i < 6; ++i) out.push_back(xi[i]);
      return;
    }
    case Kind::pose2: {
      // Planar: a rotation about z (its z axis within the default tolerance of the world's)
      // and no z translation (within that tolerance of the translation's size).
      const Eigen::Matrix3d m = rot.matrix();
      const Eigen::Vector3d p = t.translation();
      const double tol = rigid::default_tolerance<double>();
      if (!(std::hypot(m(0, 2), m(1, 2)) <= tol && std::abs(p[2]) <= tol * (1 + p.norm())))
        throw InputError("not a planar pose: pose2 needs a rotation about z and z = 0");
      const rigid::SE2d planar(rigid::SO2d::from_complex(m(0, 0) + m(1, 1), m(1, 0) - m(0, 1)),
                               Eigen::Vector2d(p[0], p[1]));
      const Eigen::Vector3d x = planar.x_y_theta();
      out = {x[0], x[1], x[2] * a};
      return;
    }
  }
}

/// A pose in representation `r`. Rotation representations describe the rotation part.
/// Throws InputError when a number overflows (e.g. the twist of a translation near 1e308).
inline void from_pose(const Rep& r, const rigid::SE3d& t, const Options& o,
                      std::vector<double>& out) {
  from_pose_raw(r, t, o, out);
  for (const double x : out)
    if (!std::isfinite(x))
      throw InputError("the value is too large to convert to " + r.name +
                       ": the result is not finite");
}

enum class Format { text, json, csv };

/// Appends numbers with round-trip precision (%.17g), separated by `sep`.
inline void append_numbers(std::string& s, const std::vector<double>& v, const char* sep) {
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += sep;
    // -0 prints as 0.
    const double x = v[i] == 0 ? 0.0 : v[i];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    s += buf;
  }
}

/// Formats the result of one input: a single representation, or all with labels.
inline void format_result(std::string& s, const std::vector<Rep>& reps, bool labelled,
                          const rigid::SE3d& t, const Options& o, Format f,
                          std::vector<double>& scratch) {
  if (f == Format::json) s += '{';
  for (std::size_t k = 0; k < reps.size(); ++k) {
    from_pose(reps[k], t, o, scratch);
    switch (f) {
      case Format::text:
        if (labelled) s += reps[k].name + ": ";
        append_numbers(s, scratch, " ");
        s += '\n';
        break;
      case Format::csv:
        if (labelled) s += reps[k].name + ",";
        append_numbers(s, scratch, ",");
        s += '\n';
        break;
      case Format::json:
        if (k) s += ", ";
        s += '"' + reps[k].name + "\": [";
        append_numbers(s, scratch, ", ");
        s += ']';
        break;
    }
  }
  if (f == Format::json) s += "}\n";
}

}  // namespace rigid_convert
