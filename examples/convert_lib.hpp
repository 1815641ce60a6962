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
  pose2,
  sim3,
  sim3_matrix,
  sim3_tangent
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

/// True for the representations of a similarity (a scale besides rotation and translation).
inline bool is_similarity(Kind k) {
  return k == Kind::sim3 || k == Kind::sim3_matrix || k == Kind::sim3_tangent;
}

/// The representations `--to all` prints (Euler angles as the headline Z-X-Y): the rotation
/// forms, then the rigid-motion forms, or the similarity forms for a similarity input.
inline const std::vector<std::string>& all_rep_names(bool similarity = false) {
  static const std::vector<std::string> names = {"quat-wxyz",   "quat-xyzw", "matrix",
                                                 "axis-angle",  "rotvec",    "euler:ZXY",
                                                 "pose-matrix", "twist"};
  static const std::vector<std::string> sim3_names = {"quat-wxyz",  "quat-xyzw",   "matrix",
                                                      "axis-angle", "rotvec",      "euler:ZXY",
                                                      "sim3",       "sim3-matrix", "sim3-tangent"};
  return similarity ? sim3_names : names;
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
  else if (s == "sim3")
    r.kind = Kind::sim3;
  else if (s == "sim3-matrix")
    r.kind = Kind::sim3_matrix;
  else if (s == "sim3-tangent")
    r.kind = Kind::sim3_tangent;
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
        "pose-matrix, twist, pose2, sim3, sim3-matrix or sim3-tangent");
  }
  return r;
}

/// How many numbers a representation takes.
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
    case Kind::sim3_matrix:
      return "12 or 16";
    case Kind::twist:
      return "6";
    case Kind::sim3_tangent:
      return "7";
    case Kind::sim3:
      return "8";
  }
  return "?";
}

inline bool count_ok(const Rep& r, std::size_t n) {
  if (r.kind == Kind::pose_matrix || r.kind == Kind::sim3_matrix) return n == 12 || n == 16;
  return std::to_string(n) == expected_count(r);
}

/// Options that change the numbers.
struct Options {
  bool degrees = false;  // angles (axis-angle angle, rotvec, Euler) in degrees
  bool project = false;  // project a non-orthonormal matrix onto SO(3)
};

constexpr double deg = 3.14159265358979323846 / 180.0;

/// A number for a message, with round-trip precision (%.17g).
inline std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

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

/// The top-left 3x3 block of a 3x4 or 4x4 matrix given row major in 12 or 16 numbers; for 16,
/// the bottom row must be exactly (0, 0, 0, 1).
inline Eigen::Matrix3d linear_block(const Rep& r, const std::vector<double>& v) {
  if (v.size() == 16 && !(v[12] == 0 && v[13] == 0 && v[14] == 0 && v[15] == 1))
    throw InputError("the bottom row of " + r.name + " is not (0, 0, 0, 1)");
  Eigen::Matrix3d m;
  m << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
  return m;
}

/// The similarity [s R t] of sim3-matrix's block M = s R and translation t: Sim3::from_matrix
/// (s = |M|_F / sqrt(3), det M > 0, M / s a rotation within its tolerance), or with --project
/// the rotation nearest M / s.
inline rigid::Sim3d similarity_from_matrix(const Eigen::Matrix3d& m, const Eigen::Vector3d& t,
                                           const Options& o) {
  if (o.project) {
    const double s = std::sqrt(m.squaredNorm() / 3);
    if (!(s > 0) || !std::isfinite(s))
      throw InputError("not a similarity: the scale |M|/sqrt(3) of the block is " + number_text(s) +
                       "; expected a finite scale > 0");
    return rigid::Sim3d(rotation_from_matrix(m / s, o), t, s);
  }
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h.topLeftCorner<3, 3>() = m;
  h.topRightCorner<3, 1>() = t;
  try {
    return rigid::Sim3d::from_matrix(h);
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    const auto colon = msg.find(": ");
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    throw InputError("not a similarity: " + msg + " (use --project)");
  }
}

/// Numbers in representation `r` to a similarity; rotations get a zero translation, and
/// rotations and rigid motions the scale 1. Unchecked for overflow, see to_value.
inline rigid::Sim3d to_value_raw(const Rep& r, const std::vector<double>& v, const Options& o) {
  if (!count_ok(r, v.size()))
    throw InputError("expected " + expected_count(r) + " numbers for " + r.name + ", got " +
                     std::to_string(v.size()));
  const double a = o.degrees ? deg : 1.0;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto rotation = [&](const rigid::SO3d& rot) { return rigid::Sim3d(rot, zero, 1.0); };
  const auto motion = [](const rigid::SE3d& t) { return rigid::Sim3d(t); };
  const auto from_quat = [&](const rigid::Quaterniond& q) {
    try {
      return rigid::SO3d::from_quaternion(q);
    } catch (const std::invalid_argument&) {
      throw InputError("not a rotation: the quaternion is zero");
    }
  };
  switch (r.kind) {
    case Kind::quat_wxyz:
      return rotation(from_quat(rigid::Quaterniond::from_wxyz(v[0], v[1], v[2], v[3])));
    case Kind::quat_xyzw:
      return rotation(from_quat(rigid::Quaterniond::from_xyzw(v[0], v[1], v[2], v[3])));
    case Kind::matrix: {
      Eigen::Matrix3d m;
      m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      return rotation(rotation_from_matrix(m, o));
    }
    case Kind::axis_angle: {
      // Scaled to max |component| = 1 first: SO3::from_axis_angle divides sin(angle/2) by
      // |axis|, which overflows for a subnormal axis.
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      const double big = axis.cwiseAbs().maxCoeff();
      if (!(big > 0)) throw InputError("the axis of axis-angle is zero");
      return rotation(rigid::SO3d::from_axis_angle(Eigen::Vector3d(axis / big), v[3] * a));
    }
    case Kind::rotvec:
      return rotation(rigid::SO3d::exp(Eigen::Vector3d(v[0], v[1], v[2]) * a));
    case Kind::mrp:
      return rotation(rigid::SO3d::from_mrp(Eigen::Vector3d(v[0], v[1], v[2])));
    case Kind::euler: {
      Eigen::Vector3d ang(v[0] * a, v[1] * a, v[2] * a);
      if (r.extrinsic) ang.reverseInPlace();
      return rotation(euler_table()[std::size_t(r.euler_index)].to_so3(ang));
    }
    case Kind::pose_matrix:
      return motion(rigid::SE3d(rotation_from_matrix(linear_block(r, v), o),
                                Eigen::Vector3d(v[3], v[7], v[11])));
    case Kind::twist: {
      Eigen::Matrix<double, 6, 1> xi;
      xi << v[0], v[1], v[2], v[3], v[4], v[5];
      return motion(rigid::SE3d::exp(xi));
    }
    case Kind::pose2:
      return motion(rigid::SE2d::from_xy_theta(v[0], v[1], v[2] * a).to_se3());
    case Kind::sim3: {
      if (!(v[7] > 0))
        throw InputError("the scale s of sim3 is " + number_text(v[7]) +
                         "; expected qw qx qy qz tx ty tz s with a scale s > 0");
      return rigid::Sim3d(from_quat(rigid::Quaterniond::from_wxyz(v[0], v[1], v[2], v[3])),
                          Eigen::Vector3d(v[4], v[5], v[6]), v[7]);
    }
    case Kind::sim3_matrix:
      return similarity_from_matrix(linear_block(r, v), Eigen::Vector3d(v[3], v[7], v[11]), o);
    case Kind::sim3_tangent: {
      Eigen::Matrix<double, 7, 1> xi;
      xi << v[0], v[1], v[2], v[3], v[4], v[5], v[6];
      return rigid::Sim3d::exp(xi);
    }
  }
  throw InputError("unknown representation");
}

/// Numbers in representation `r` to a similarity (rotations and rigid motions with s = 1).
/// Throws InputError for a wrong count or a value that is not a rotation, pose or similarity,
/// and for one so large that the result overflows (e.g. a rotation vector beyond 1e154, whose
/// squared norm is inf) or whose scale exp(sigma) over- or underflows.
inline rigid::Sim3d to_value(const Rep& r, const std::vector<double>& v, const Options& o) {
  const rigid::Sim3d t = to_value_raw(r, v, o);
  if (!t.coeffs().allFinite())
    throw InputError("the value is too large to convert: the result is not finite");
  if (!(t.scale() > 0))
    throw InputError("the scale is too small to convert: exp(sigma) underflows to 0");
  return t;
}

/// The rigid motion (R, t) of a similarity whose scale is 1 within the default tolerance
/// (|log s| <= sqrt(epsilon)); throws InputError for another scale, as `rep` (a rigid-motion
/// representation) cannot hold it.
inline rigid::SE3d rigid_motion(const Rep& rep, const rigid::Sim3d& t) {
  const double tol = rigid::default_tolerance<double>();
  if (!(std::abs(t.log_scale()) <= tol))
    throw InputError("not a rigid motion: the scale is " + number_text(t.scale()) + "; " +
                     rep.name + " needs s = 1 (|log s| <= sqrt(epsilon) = " + number_text(tol) +
                     ")");
  return rigid::SE3d(t.rotation(), t.translation());
}

/// A similarity in representation `r`, unchecked; see from_value.
inline void from_value_raw(const Rep& r, const rigid::Sim3d& t, const Options& o,
                           std::vector<double>& out) {
  out.clear();
  const double a = o.degrees ? 1.0 / deg : 1.0;
  const rigid::SO3d rot = t.rotation();
  const auto push3 = [&](const Eigen::Vector3d& x, double s) {
    for (int i = 0; i < 3; ++i) out.push_back(x[i] * s);
  };
  // One representative of the rotation's quaternion: w >= 0, as (w, x, y, z).
  const auto quat_wxyz = [&] {
    Eigen::Vector4d q = rot.quaternion().wxyz();
    if (q[0] < 0) q = -q;
    return q;
  };
  switch (r.kind) {
    case Kind::quat_wxyz:
    case Kind::quat_xyzw: {
      const Eigen::Vector4d q = quat_wxyz();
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
      const Eigen::Matrix<double, 3, 4> m = rigid_motion(r, t).matrix3x4();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) out.push_back(m(i, j));
      return;
    }
    case Kind::twist: {
      const Eigen::Matrix<double, 6, 1> xi = rigid_motion(r, t).log();
      for (int i = 0; i < 6; ++i) out.push_back(xi[i]);
      return;
    }
    case Kind::pose2: {
      // Planar: a rotation about z (its z axis within the default tolerance of the world's)
      // and no z translation (within that tolerance of the translation's size).
      const rigid::SE3d pose = rigid_motion(r, t);
      const Eigen::Matrix3d m = rot.matrix();
      const Eigen::Vector3d p = pose.translation();
      const double tol = rigid::default_tolerance<double>();
      if (!(std::hypot(m(0, 2), m(1, 2)) <= tol && std::abs(p[2]) <= tol * (1 + p.norm())))
        throw InputError("not a planar pose: pose2 needs a rotation about z and z = 0");
      const rigid::SE2d planar(rigid::SO2d::from_complex(m(0, 0) + m(1, 1), m(1, 0) - m(0, 1)),
                               Eigen::Vector2d(p[0], p[1]));
      const Eigen::Vector3d x = planar.x_y_theta();
      out = {x[0], x[1], x[2] * a};
      return;
    }
    case Kind::sim3: {
      const Eigen::Vector4d q = quat_wxyz();
      const Eigen::Vector3d p = t.translation();
      out = {q[0], q[1], q[2], q[3], p[0], p[1], p[2], t.scale()};
      return;
    }
    case Kind::sim3_matrix: {
      const Eigen::Matrix4d m = t.matrix();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) out.push_back(m(i, j));
      return;
    }
    case Kind::sim3_tangent: {
      const Eigen::Matrix<double, 7, 1> xi = t.log();
      for (int i = 0; i < 7; ++i) out.push_back(xi[i]);
      return;
    }
  }
}

/// A similarity in representation `r`. Rotation representations describe its rotation part;
/// rigid-motion ones need the scale 1 (rigid_motion). Throws InputError when a number
/// overflows (e.g. the twist of a translation near 1e308).
inline void from_value(const Rep& r, const rigid::Sim3d& t, const Options& o,
                       std::vector<double>& out) {
  from_value_raw(r, t, o, out);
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
                          const rigid::Sim3d& t, const Options& o, Format f,
                          std::vector<double>& scratch) {
  if (f == Format::json) s += '{';
  for (std::size_t k = 0; k < reps.size(); ++k) {
    from_value(reps[k], t, o, scratch);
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
