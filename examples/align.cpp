// rigid-align: trajectory evaluation in the TUM RGB-D benchmark's terms (Sturm et al., "A
// Benchmark for the Evaluation of RGB-D SLAM Systems", IROS 2012): association by
// timestamp, alignment of the estimate onto the reference (rigid::align_points), the absolute
// trajectory error and the relative pose error over a time delta.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "parse_numbers.hpp"
#include "rigid/rigid.hpp"

namespace {

using rigid::SE3d;
using rigid::SO3d;
using Vec3 = Eigen::Vector3d;
using rigid_convert::InputError;

struct Stamped {
  double t;
  SE3d pose;  // T_world_camera: p_world = R p_camera + t
};

/// A TUM trajectory file: `timestamp tx ty tz qx qy qz qw` per line, `#` comments; the
/// quaternion is normalised (a zero one is an error). Throws InputError naming the line.
std::vector<Stamped> read_tum(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::vector<Stamped> out;
  rigid_convert::for_each_record(in, file, [&](const std::vector<std::string_view>& f) {
    if (f.size() != 8)
      throw InputError("expected 8 numbers 'timestamp tx ty tz qx qy qz qw', got " +
                       std::to_string(f.size()) + " fields");
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = rigid_convert::parse_number(f[static_cast<std::size_t>(k)]);
    const auto r = SO3d::try_from_quaternion(rigid::Quaterniond::from_xyzw(v[4], v[5], v[6], v[7]));
    if (!r) throw InputError("the quaternion (qx qy qz qw) is zero");
    out.push_back({v[0], SE3d(*r, Vec3(v[1], v[2], v[3]))});
  });
  if (out.empty()) throw InputError(file + ": no poses");
  std::stable_sort(out.begin(), out.end(),
                   [](const Stamped& a, const Stamped& b) { return a.t < b.t; });
  return out;
}

/// TUM's association: all (reference, estimate) pairs closer in time than max_diff, taken
/// greedily by increasing time difference so that each pose is used at most once; returned
/// in time order as index pairs.
std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<Stamped>& ref,
                                                           const std::vector<Stamped>& est,
                                                           double max_diff) {
  struct Candidate {
    double dt;
    std::size_t i, j;
  };
  std::vector<Candidate> c;
  for (std::size_t j = 0; j < est.size(); ++j) {
    const double t = est[j].t;
    auto lo = std::lower_bound(ref.begin(), ref.end(), t - max_diff,
                               [](const Stamped& s, double x) { return s.t < x; });
    for (auto it = lo; it != ref.end() && it->t <= t + max_diff; ++it)
      c.push_back({std::abs(it->t - t), static_cast<std::size_t>(it - ref.begin()), j});
  }
  std::stable_sort(c.begin(), c.end(),
                   [](const Candidate& a, const Candidate& b) { return a.dt < b.dt; });
  std::vector<char> used_i(ref.size(), 0), used_j(est.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const Candidate& k : c) {
    if (used_i[k.i] || used_j[k.j]) continue;
    used_i[k.i] = used_j[k.j] = 1;
    out.emplace_back(k.i, k.j);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Stats {
  double rmse = 0, mean = 0, median = 0, max = 0;
  std::size_t count = 0;
};

Stats stats(std::vector<double> e) {
  Stats s;
  s.count = e.size();
  if (e.empty()) return s;
  double sum = 0, sum2 = 0;
  for (double x : e) {
    sum += x;
    sum2 += x * x;
    s.max = std::max(s.max, x);
  }
  const double n = static_cast<double>(e.size());
  s.rmse = std::sqrt(sum2 / n);
  s.mean = sum / n;
  std::sort(e.begin(), e.end());
  const std::size_t m = e.size() / 2;
  s.median = e.size() % 2 ? e[m] : 0.5 * (e[m - 1] + e[m]);
  return s;
}

std::string json_stats(const Stats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "\"rmse\": %.17g, \"mean\": %.17g, \"median\": %.17g, \"max\": %.17g", s.rmse,
                s.mean, s.median, s.max);
  return buf;
}

/// A Python script that draws both trajectories from above and the error over time, fed
/// with the CSV rigid-align writes next to the PNG.
constexpr const char* kPlotScript = R"PY(
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
f = lambda k: [float(r[k]) for r in rows]
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
a.plot(f("ref_x"), f("ref_y"), label="reference")
a.plot(f("est_x"), f("est_y"), label="estimate (aligned)")
a.set_xlabel("x (m)"); a.set_ylabel("y (m)"); a.axis("equal"); a.legend(); a.set_title("from above")
b.plot(f("t"), f("ate"))
b.set_xlabel("t (s)"); b.set_ylabel("translation error (m)"); b.set_title("absolute trajectory error")
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=100)
)PY";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "rigid-align: absolute trajectory error (ATE) and relative pose error (RPE) of an "
      "estimated trajectory against a reference, both in the TUM format");
  app.footer(
      "Files: one pose a line, 'timestamp tx ty tz qx qy qz qw' (T_world_camera, Hamilton\n"
      "quaternion, scalar last), '#' comments. Poses are associated by timestamp (each used\n"
      "once, nearest first, within --max-diff). --align se3 finds the motion T minimising\n"
      "sum |p_ref - T p_est|^2 over the associated positions (sim3: with a scale; none: the\n"
      "identity). ATE: |p_ref - T p_est| per pair (m). RPE over --delta seconds: E = (Q_i^-1\n"
      "Q_j)^-1 (P_i^-1 P_j) for reference Q and aligned estimate P, its translation (m) and\n"
      "rotation angle (rad). Bad files exit with status 2 naming the line.");
  std::string ref_file, est_file, mode = "se3", plot;
  double max_diff = 0.02, delta = 1.0;
  bool json = false;
  app.add_option("reference", ref_file, "reference (ground truth) trajectory")->required();
  app.add_option("estimate", est_file, "estimated trajectory")->required();
  app.add_option("--align,-a", mode, "se3, sim3 or none")
      ->check(CLI::IsMember({"se3", "sim3", "none"}))
      ->capture_default_str();
  app.add_option("--max-diff", max_diff, "largest timestamp difference of a pair (s)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--delta", delta, "RPE time step (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--json", json, "print one JSON object instead of text");
  app.add_option("--plot", plot, "write a PNG of both trajectories and the ATE over time");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    const auto ref = read_tum(ref_file);
    const auto est = read_tum(est_file);
    const auto pairs = associate(ref, est, max_diff);
    if (pairs.empty())
      throw InputError("no poses within --max-diff " + std::to_string(max_diff) +
                       " s of each other");
    const auto n = static_cast<Eigen::Index>(pairs.size());
    rigid::Matrix3X<double> p_est(3, n), p_ref(3, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      p_ref.col(k) = ref[pairs[static_cast<std::size_t>(k)].first].pose.translation();
      p_est.col(k) = est[pairs[static_cast<std::size_t>(k)].second].pose.translation();
    }
    SE3d align;
    double scale = 1.0;
    if (mode != "none") {
      const auto fit = rigid::try_align_points(p_est, p_ref, {}, mode == "sim3");
      if (!fit || fit->degenerate())
        throw InputError("cannot align: the associated positions are collinear or coincide (" +
                         std::to_string(pairs.size()) + " pairs); use --align none");
      align = fit->pose;
      scale = fit->scale;
    }
    // The aligned estimate: rotation R R_k, position s R p_k + t.
    std::vector<SE3d> aligned;
    std::vector<double> ate;
    for (Eigen::Index k = 0; k < n; ++k) {
      const SE3d& pk = est[pairs[static_cast<std::size_t>(k)].second].pose;
      const Vec3 p = scale * (align.rotation() * pk.translation()) + align.translation();
      aligned.emplace_back(align.rotation() * pk.rotation(), p);
      ate.push_back((p - p_ref.col(k)).norm());
    }
    // RPE: for each pair i, the first later pair j at least delta seconds on.
    std::vector<double> rpe_t, rpe_r;
    for (std::size_t i = 0, j = 0; i < pairs.size(); ++i) {
      const double ti = ref[pairs[i].first].t;
      j = std::max(j, i + 1);
      while (j < pairs.size() && ref[pairs[j].first].t < ti + delta) ++j;
      if (j >= pairs.size()) break;
      const SE3d dq = ref[pairs[i].first].pose.inverse() * ref[pairs[j].first].pose;
      const SE3d dp = aligned[i].inverse() * aligned[j];
      const SE3d e = dq.inverse() * dp;
      rpe_t.push_back(e.translation().norm());
      rpe_r.push_back(e.rotation().angle());
    }
    const Stats a = stats(ate), rt = stats(rpe_t), rr = stats(rpe_r);
    const auto q = align.rotation().coeffs();
    const Vec3 t = align.translation();
    if (json) {
      std::printf(
          "{\"pairs\": %zu, \"alignment\": {\"mode\": \"%s\", \"scale\": %.17g, "
          "\"rotation_xyzw\": [%.17g, %.17g, %.17g, %.17g], \"translation\": [%.17g, %.17g, "
          "%.17g]},\n \"ate\": {%s},\n \"rpe\": {\"delta\": %.17g, \"pairs\": %zu, %s, "
          "\"rotation\": {%s}}}\n",
          pairs.size(), mode.c_str(), scale, q(0), q(1), q(2), q(3), t(0), t(1), t(2),
          json_stats(a).c_str(), delta, rt.count, json_stats(rt).c_str(), json_stats(rr).c_str());
    } else {
      std::printf("pairs      %zu (max time difference %g s)\n", pairs.size(), max_diff);
      std::printf(
          "alignment  %s: scale %.9g, rotation (x y z w) %.9f %.9f %.9f %.9f, "
          "translation %.6f %.6f %.6f\n",
          mode.c_str(), scale, q(0), q(1), q(2), q(3), t(0), t(1), t(2));
      std::printf("ATE (m)    rmse %.6f  mean %.6f  median %.6f  max %.6f\n", a.rmse, a.mean,
                  a.median, a.max);
      std::printf(
          "RPE %g s (%zu pairs)\n  translation (m)  rmse %.6f  mean %.6f  median %.6f  "
          "max %.6f\n  rotation (rad)   rmse %.6f  mean %.6f  median %.6f  max %.6f\n",
          delta, rt.count, rt.rmse, rt.mean, rt.median, rt.max, rr.rmse, rr.mean, rr.median,
          rr.max);
    }
    if (!plot.empty()) {
      const std::string csv = plot + ".csv", script = plot + ".py";
      {
        std::ofstream c(csv), s(script);
        c << "t,ref_x,ref_y,est_x,est_y,ate\n";
        c.precision(17);
        for (Eigen::Index k = 0; k < n; ++k) {
          const auto& pk = aligned[static_cast<std::size_t>(k)].translation();
          c << ref[pairs[static_cast<std::size_t>(k)].first].t << ',' << p_ref(0, k) << ','
            << p_ref(1, k) << ',' << pk(0) << ',' << pk(1) << ','
            << ate[static_cast<std::size_t>(k)] << '\n';
        }
        s << kPlotScript;
      }
      // Debian's interpreter has matplotlib; one first on PATH (pyenv, venv) may not.
      const std::string python =
          std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
      const std::string cmd = python + " '" + script + "' '" + csv + "' '" + plot + "'";
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "rigid-align: plotting needs python3 with matplotlib (%s)\n",
                     cmd.c_str());
        return 1;
      }
      std::remove(csv.c_str());
      std::remove(script.c_str());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "rigid-align: %s\n", e.what());
    return 2;
  }
  return 0;
}
