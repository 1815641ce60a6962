// rigid-convert: convert rotations, poses and similarities between representations, one value
// from the arguments or a stream from standard input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "convert_lib.hpp"

namespace rc = rigid_convert;

namespace {

constexpr const char* conventions = R"(Conventions (those of rigid, see docs/conventions.md):
  Rotations are active and map body to reference coordinates: p_a = R_ab p_b.
  Quaternions are Hamilton (i^2 = j^2 = k^2 = ijk = -1); quat-wxyz is (w, x, y, z),
    quat-xyzw is (x, y, z, w); output takes the representative with w >= 0.
  matrix: 9 numbers, row major. pose-matrix: 12 numbers ([R t] row major) or 16 (with the
    bottom row 0 0 0 1); output is 12 numbers.
  axis-angle: axis (3 numbers, any non-zero length) then angle; output has a unit axis and
    angle in [0, pi]; at angle 0 the axis is (1, 0, 0), at pi the first non-zero component
    of the axis is positive.
  rotvec: angle times unit axis, |rotvec| in [0, pi] on output.
  mrp: modified Rodrigues parameters tan(angle/4) times unit axis; any finite input (the
    shadow set |p| > 1 too), output the set with |p| <= 1 (SciPy's as_mrp).
  euler:SEQ (SciPy's rule): upper case is intrinsic (moving axes), R = R_A(a) R_B(b) R_C(c)
    for euler:ABC, angles in sequence order; lower case is extrinsic (fixed axes, applied
    left to right): euler:xyz equals euler:ZYX with the angles reversed. Output is the
    principal solution: first and third angle in (-pi, pi], middle angle in [-pi/2, pi/2]
    (three distinct axes) or [0, pi] (e.g. ZXZ); at gimbal lock the third (intrinsic) angle
    is 0. The headline sequence is euler:ZXY = Rz(yaw) Rx(roll) Ry(pitch).
  twist: (v, w), linear part first; T = exp(hat(xi)).
  pose2: planar pose (x, y, theta): translation (x, y, 0), rotation by theta about z (GTSAM
    Pose2's order); output theta in (-pi, pi]; a pose that is not planar is an error.
  sim3: a similarity p -> s R p + t as qw qx qy qz tx ty tz s (the quaternion of R as
    quat-wxyz, any non-zero length on input; the scale s > 0). sim3-matrix: [s R t] as
    pose-matrix (12 or 16 numbers; validated as rigid::Sim3::from_matrix, s = |sR|/sqrt(3),
    or --project). sim3-tangent: (v, w, sigma), sigma = log s; S = exp(hat(xi)), output
    |w| in [0, pi].
  Rotations and poses convert to sim3 forms with s = 1; a similarity converts to pose-matrix,
    twist or pose2 only when s = 1 (|log s| <= sqrt(epsilon)), else it is an error.
  Rotation representations of a pose or similarity describe its rotation part.
  --to all: the rotation forms (Euler as euler:ZXY and the input's sequence), pose-matrix
    and twist; for a sim3, sim3-matrix or sim3-tangent input the sim3 forms instead.
  Angles are radians unless --degrees (axis-angle angle, rotvec, Euler angles, pose2 theta).
Input: VALUES on the command line, or one value per line on standard input (numbers
  separated by spaces or commas; blank lines are skipped). Text output: numbers separated by
  single spaces, %.17g (round trip). Bad input: exit status 2 and one line on stderr.)";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("rigid-convert: convert rotations, poses and similarities between representations");
  app.footer(conventions);
  std::string from, to, format = "text";
  std::vector<std::string> values;
  rc::Options opt;
  bool keep_going = false;
  app.add_option("--from", from, "input representation")->required();
  app.add_option("--to", to, "output representation, or all")->required();
  app.add_option("--format", format, "text, json or csv")
      ->check(CLI::IsMember({"text", "json", "csv"}));
  app.add_flag("--degrees", opt.degrees, "angles in degrees");
  app.add_flag("--project", opt.project,
               "project a non-orthonormal matrix to the nearest rotation");
  app.add_flag("--keep-going", keep_going, "stream mode: report bad lines and continue");
  app.add_option("values", values, "the numbers of one value (otherwise read standard input)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  rc::Rep in_rep;
  std::vector<rc::Rep> out_reps;
  try {
    in_rep = rc::parse_rep(from);
    if (to == "all") {
      for (const auto& n : rc::all_rep_names(rc::is_similarity(in_rep.kind)))
        out_reps.push_back(rc::parse_rep(n));
      // An Euler input also shows its own sequence.
      if (in_rep.kind == rc::Kind::euler && in_rep.name != "euler:ZXY")
        out_reps.insert(out_reps.begin() + 6, in_rep);
    } else {
      out_reps.push_back(rc::parse_rep(to));
    }
  } catch (const rc::InputError& e) {
    std::fprintf(stderr, "rigid-convert: %s\n", e.what());
    return 2;
  }
  const rc::Format fmt = format == "json"  ? rc::Format::json
                         : format == "csv" ? rc::Format::csv
                                           : rc::Format::text;
  const bool labelled = to == "all";

  std::vector<std::string_view> fields;
  std::vector<double> nums, scratch;
  std::string out;
  // Converts one input's fields; appends to `out` or returns the error message.
  const auto convert = [&](std::string& err) {
    const std::size_t mark = out.size();  // drop a partial result on error
    try {
      nums.clear();
      for (const auto f : fields) nums.push_back(rc::parse_number(f));
      rc::format_result(out, out_reps, labelled, rc::to_value(in_rep, nums, opt), opt, fmt,
                        scratch);
      return true;
    } catch (const rc::InputError& e) {
      err = e.what();
    } catch (const std::exception& e) {
      err = e.what();  // a library check we did not anticipate: still a bad input
    }
    out.resize(mark);
    return false;
  };

  std::string err;
  if (!values.empty()) {
    fields.clear();
    for (const auto& v : values) {
      std::vector<std::string_view> parts;
      rc::split_fields(v, parts);
      fields.insert(fields.end(), parts.begin(), parts.end());
    }
    if (!convert(err)) {
      std::fprintf(stderr, "rigid-convert: arguments: %s\n", err.c_str());
      return 2;
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
  }

  // Stream mode: line by line, output flushed in blocks.
  std::ios::sync_with_stdio(false);
  std::string line;
  long line_no = 0;
  int status = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    rc::split_fields(line, fields);
    if (fields.empty()) continue;
    if (!convert(err)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
      std::fflush(stdout);
      std::fprintf(stderr, "rigid-convert: line %ld: %s\n", line_no, err.c_str());
      status = 2;
      if (!keep_going) return 2;
    }
    if (out.size() > (1 << 16)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return status;
}
