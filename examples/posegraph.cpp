// rigid-posegraph: optimise a 3D pose graph in g2o format with Ceres and rigid's SE3 manifold.
//
//   rigid-posegraph INPUT.g2o -o OUTPUT.g2o [--summary FILE] [--manifold rigid|ceres]
//
// Input lines: `VERTEX_SE3:QUAT id x y z qx qy qz qw` and `EDGE_SE3:QUAT a b x y z qx qy qz qw`
// followed by the 21 upper-triangular entries of the 6x6 information matrix, row by row, in
// (translation, rotation) order, the measured pose of b in a's frame. Empty lines and lines
// starting with '#' are skipped. The residual of an edge is L log(T_ab^-1 T_a^-1 T_b) with
// L^T L the information; the first vertex is held fixed (the gauge). `--manifold ceres` solves
// the same problem the way Ceres's pose_graph_3d example does (autodiff residual, Ceres's
// EigenQuaternionManifold x EuclideanManifold<3>), for comparison.
//
// Output: the optimised graph (g2o, the edges as read) and a summary (key value lines:
// initial_cost, final_cost, iterations, time_s, vertices, edges) on stdout and in --summary.
// Exit status: 0 on success, 1 when the solver fails, 2 on bad input (the message names the
// line), as for the other examples.
#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>

#include <CLI/CLI.hpp>
#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <rigid/ceres.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Edge {
  int a = 0, b = 0;
  rigid::SE3d measured;
  rigid::Matrix6<double> information;
};

struct Graph {
  std::map<int, rigid::SE3d> vertices;  // node-based: the poses keep their addresses
  std::vector<Edge> edges;
};

/// A bad input line: the message names the line.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(int line, const std::string& what) {
  throw InputError("line " + std::to_string(line) + ": " + what);
}

/// The pose from x y z qx qy qz qw; the quaternion must be unit within 1e-6 (then normalised:
/// g2o files print a limited number of digits).
rigid::SE3d read_pose(std::istringstream& in, int line) {
  double v[7];
  for (double& x : v) {
    if (!(in >> x) || !std::isfinite(x)) fail(line, "expected 7 finite numbers x y z qx qy qz qw");
  }
  const Eigen::Vector4d q(v[3], v[4], v[5], v[6]);
  if (!(std::abs(q.norm() - 1.0) <= 1e-6)) {
    std::ostringstream os;
    os << "the quaternion (" << q.transpose() << ") has norm " << q.norm()
       << "; expected a unit quaternion (within 1e-6)";
    fail(line, os.str());
  }
  return rigid::SE3d(
      rigid::SO3d::from_quaternion(rigid::Quaterniond::from_xyzw(v[3], v[4], v[5], v[6])),
      Eigen::Vector3d(v[0], v[1], v[2]));
}

Graph read_g2o(std::istream& in) {
  Graph g;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text);
    std::string tag;
    if (!(ls >> tag) || tag[0] == '#') continue;
    if (tag == "VERTEX_SE3:QUAT") {
      int id = 0;
      if (!(ls >> id)) fail(line, "expected a vertex id after VERTEX_SE3:QUAT");
      const rigid::SE3d pose = read_pose(ls, line);
      if (!g.vertices.emplace(id, pose).second)
        fail(line, "vertex " + std::to_string(id) + " twice");
    } else if (tag == "EDGE_SE3:QUAT") {
      Edge e;
      if (!(ls >> e.a >> e.b)) fail(line, "expected two vertex ids after EDGE_SE3:QUAT");
      e.measured = read_pose(ls, line);
      for (int i = 0; i < 6; ++i) {
        for (int j = i; j < 6; ++j) {
          double x = 0;
          if (!(ls >> x) || !std::isfinite(x))
            fail(line, "expected the 21 finite upper-triangular information entries");
          e.information(i, j) = e.information(j, i) = x;
        }
      }
      const Eigen::LLT<rigid::Matrix6<double>> llt(e.information);
      if (llt.info() != Eigen::Success)
        fail(line, "the information matrix is not positive definite");
      g.edges.push_back(e);
    } else {
      fail(line, "unknown tag '" + tag + "'; expected VERTEX_SE3:QUAT or EDGE_SE3:QUAT");
    }
    std::string extra;
    if (ls >> extra) fail(line, "unexpected trailing '" + extra + "'");
  }
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const Edge& e = g.edges[k];
    if (!g.vertices.count(e.a) || !g.vertices.count(e.b))
      throw InputError("edge " + std::to_string(e.a) + " -> " + std::to_string(e.b) +
                       ": unknown vertex");
  }
  if (g.vertices.empty()) throw InputError("no VERTEX_SE3:QUAT in the input");
  return g;
}

void write_pose(std::ostream& out, const rigid::SE3d& t) {
  const auto& c = t.coeffs();
  out << c(4) << ' ' << c(5) << ' ' << c(6) << ' ' << c(0) << ' ' << c(1) << ' ' << c(2) << ' '
      << c(3);
}

void write_g2o(std::ostream& out, const Graph& g) {
  out.precision(17);
  for (const auto& [id, pose] : g.vertices) {
    out << "VERTEX_SE3:QUAT " << id << ' ';
    write_pose(out, pose);
    out << '\n';
  }
  for (const Edge& e : g.edges) {
    out << "EDGE_SE3:QUAT " << e.a << ' ' << e.b << ' ';
    write_pose(out, e.measured);
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) out << ' ' << e.information(i, j);
    }
    out << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Optimise a 3D pose graph (g2o VERTEX_SE3:QUAT / EDGE_SE3:QUAT) with Ceres"};
  std::string input, output, summary_file, manifold_name = "rigid";
  int max_iterations = 100;
  app.add_option("input", input, "g2o input file")->required();
  app.add_option("-o,--output", output, "optimised g2o output file")->required();
  app.add_option("--summary", summary_file, "also write the summary to this file");
  app.add_option("--manifold", manifold_name,
                 "rigid: rigid::ceres::SE3Manifold with analytic Jacobians; ceres: autodiff and "
                 "Ceres's EigenQuaternionManifold x EuclideanManifold<3>")
      ->check(CLI::IsMember({"rigid", "ceres"}));
  app.add_option("--max-iterations", max_iterations, "solver iterations")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  Graph g;
  try {
    std::ifstream in(input);
    if (!in) throw InputError("cannot open '" + input + "'");
    g = read_g2o(in);
  } catch (const InputError& e) {
    std::cerr << "rigid-posegraph: " << input << ": " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "rigid-posegraph: " << input << ": " << e.what() << "\n";
    return 2;
  }

  const bool use_rigid = manifold_name == "rigid";
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  rigid::ceres::SE3Manifold rigid_manifold;
  ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>
      ceres_manifold;
  for (const Edge& e : g.edges) {
    // L with L^T L = information: the transpose of the lower Cholesky factor.
    const rigid::Matrix6<double> L =
        Eigen::LLT<rigid::Matrix6<double>>(e.information).matrixL().transpose();
    ceres::CostFunction* f = nullptr;
    if (use_rigid) {
      f = new rigid::ceres::RelativePoseCost(e.measured, L);
    } else {
      f = new ceres::AutoDiffCostFunction<rigid::ceres::RelativePoseResidual, 6, 7, 7>(
          new rigid::ceres::RelativePoseResidual{e.measured, L});
    }
    problem.AddResidualBlock(f, nullptr, g.vertices.at(e.a).data(), g.vertices.at(e.b).data());
  }
  for (auto& [id, pose] : g.vertices) {
    if (!problem.HasParameterBlock(pose.data())) continue;
    if (use_rigid) {
      problem.SetManifold(pose.data(), &rigid_manifold);
    } else {
      problem.SetManifold(pose.data(), &ceres_manifold);
    }
  }
  rigid::SE3d& first = g.vertices.begin()->second;
  if (problem.HasParameterBlock(first.data())) problem.SetParameterBlockConstant(first.data());

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  std::ostringstream s;
  s.precision(17);
  s << "manifold " << manifold_name << "\nvertices " << g.vertices.size() << "\nedges "
    << g.edges.size() << "\ninitial_cost " << summary.initial_cost << "\nfinal_cost "
    << summary.final_cost << "\niterations " << summary.iterations.size() << "\ntime_s "
    << summary.total_time_in_seconds << "\ntermination "
    << ceres::TerminationTypeToString(summary.termination_type) << "\n";
  std::cout << s.str();
  if (!summary_file.empty()) std::ofstream(summary_file) << s.str();
  std::ofstream out(output);
  write_g2o(out, g);
  if (!out) {
    std::cerr << "rigid-posegraph: cannot write '" << output << "'\n";
    return 1;
  }
  if (!summary.IsSolutionUsable()) {
    std::cerr << "rigid-posegraph: the solver failed: " << summary.message << "\n";
    return 1;
  }
  return 0;
}
