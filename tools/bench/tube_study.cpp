// The tube of issue 13: L = 6.4 m, outer diameter 0.33 m, wall 2.3 mm,
// E = 1.1e11 Pa, nu = 0.3, rho = 1600 kg/m^3, shell at the wall's mid-surface
// radius; structured quadrilaterals, both end rings tied rigidly to axis
// nodes, the one at x = 0 clamped; lowest 20 modes. Not a test: one mesh per
// run, for the convergence study and the benchmark in tools/bench/README.md.
//
//   tube_study --element mitc9 --around 16 [--along N] [--modes 20]
//
// --around: elements around (MITC4: facets; MITC9: 9-node elements, midside
// and centre nodes on the exact cylinder); --along defaults to the nearly
// square element, round(around * L / (2 pi R)). Prints one line per mode and a
// final summary line "SUMMARY element around along dofs seconds peak_MiB
// cpu_seconds", the whole solve (mesh, assembly, reduction, eigen) timed in
// one process (wall and CPU: the machine's cores are shared); peak memory is
// the process's maximum resident set (ru_maxrss). Before it a line "STAGES"
// gives the CPU time of mesh, assembly, reduction (rigid rings, clamp) and
// eigen stage, and the eigen stage's factorisation and Lanczos (solve count,
// their wall time). The program re-executes itself once with glibc's malloc on
// transparent huge pages (fem/huge_pages.hpp): the speed of a run, not its results.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/huge_pages.hpp"
#include "fem/model.hpp"
#include "tools/cli_parse.hpp"

namespace {

using namespace fmbd::fem;

constexpr double kLength = 6.4, kOuterDiameter = 0.33, kWall = 2.3e-3;
constexpr double kRadius = (kOuterDiameter - kWall) / 2;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

Model tube(bool mitc9, int around, int along) {
  Model m;
  m.source = "issue 13 tube";
  ElementSet set;
  set.name = "tube";
  set.kind = SetKind::Shell;
  set.material = Material{"tube", 1.1e11, 0.3, 1600};
  set.shell.thickness = kWall;
  set.shell.formulation = mitc9 ? ShellFormulation::Mitc9 : ShellFormulation::Mitc4;
  m.sets.push_back(set);
  const int q = mitc9 ? 2 : 1;  // nodes per element edge - 1
  const int na = q * around, nx = q * along;
  auto node = [&](int i, int j) { return j * na + (i % na); };  // i around, j along
  for (int j = 0; j <= nx; ++j)
    for (int i = 0; i < na; ++i) {
      const double phi = 2 * std::numbers::pi * i / na;
      m.add_node(Vec3(kLength * j / nx, kRadius * std::cos(phi), kRadius * std::sin(phi)));
    }
  long tag = 1;
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      ShellElement e;
      e.set = 0;
      e.tag = tag++;
      // Counter-clockwise about the outward normal: (along x) x (around) = outward.
      const int I = q * i, J = q * j;
      if (mitc9) {
        e.num_nodes = 9;
        e.nodes = {node(I, J),     node(I, J + 2),     node(I + 2, J + 2), node(I + 2, J),    node(I, J + 1),
                   node(I + 1, J + 2), node(I + 2, J + 1), node(I + 1, J),    node(I + 1, J + 1)};
      } else {
        e.num_nodes = 4;
        e.nodes = {node(I, J), node(I, J + 1), node(I + 1, J + 1), node(I + 1, J)};
      }
      m.shells.push_back(e);
    }
  const int a = m.add_node(Vec3(0, 0, 0));
  const int b = m.add_node(Vec3(kLength, 0, 0));
  RigidLink r0{"ring x=0", a, {}}, r1{"ring x=L", b, {}};
  for (int i = 0; i < na; ++i) {
    r0.dependents.push_back(node(i, 0));
    r1.dependents.push_back(node(i, nx));
  }
  m.rigid_links = {r0, r1};
  m.node_sets["clamp"] = {a};
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  reexec_with_huge_page_malloc(argv);
  std::string element = "mitc9";
  int around = 16, along = 0, modes = 20;
  CLI::App app{"tube_study: modes of the issue-13 tube, MITC4 or MITC9 shells"};
  app.add_option("-e,--element", element, "shell element")->check(CLI::IsMember({"mitc4", "mitc9"}));
  app.add_option("--around", around, "elements around the circumference")
      ->check(fmbd::tools::number_in(4, 4096, "a count from 4 to 4096"));
  app.add_option("--along", along, "elements along the tube (default: square elements)")
      ->check(fmbd::tools::at_least(0, "a count >= 0"));
  app.add_option("--modes", modes, "modes to compute")->check(fmbd::tools::number_in(1, 1000, "a count from 1 to 1000"));
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "tube_study")) return *status;
  if (along <= 0) along = static_cast<int>(std::lround(around * kLength / (2 * std::numbers::pi * kRadius)));
  std::printf("tube_study: element %s, %d around x %d along, %d modes\n", element.c_str(), around, along, modes);
  const auto t0 = std::chrono::steady_clock::now();
  // CPU time per stage (the cores are shared: CPU, not wall, is comparable).
  double c_prev = cpu_seconds();
  std::vector<std::pair<const char*, double>> stages;
  auto stage = [&](const char* name) {
    const double c = cpu_seconds();
    stages.emplace_back(name, c - c_prev);
    c_prev = c;
  };
  const Model m = tube(element == "mitc9", around, along);
  stage("mesh");
  SystemMatrices sys = assemble(m);
  stage("assembly");
  const Reduction red = build_reduction(m, {NodeCondition::fixed(m.node_sets.at("clamp")[0], "clamp")});
  const SparseMatrix K = congruence(red.T, sys.K);
  const SparseMatrix M = congruence(red.T, sys.M);
  sys = SystemMatrices{};  // the unreduced matrices are not needed by the eigen stage
  stage("reduction");
  EigenRequest req;
  req.num_modes = modes;
  req.expected_rigid = 0;
  const EigenSolution sol = solve_eigen(K, M, req);
  stage("eigen");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Eigen::VectorXd f = sol.frequency_hz();
  for (int k = 0; k < f.size(); ++k) std::printf("mode %2d  %.9g Hz  residual %.1e\n", k + 1, f(k), sol.residual(k));
  std::printf("STAGES cpu s:");
  for (const auto& [name, c] : stages) std::printf(" %s %.2f", name, c);
  std::printf(" | eigen: factorisation %.2f (%d), lanczos %.2f (solves %d, wall %.2f), rest %.2f | nnz K %ld L %ld\n",
              sol.cpu_seconds_factorization, sol.factorizations, sol.cpu_seconds_lanczos, sol.operator_applications,
              sol.seconds_solves, stages.back().second - sol.cpu_seconds_factorization - sol.cpu_seconds_lanczos,
              static_cast<long>(K.nonZeros()), sol.factor_nonzeros);
  std::printf("SUMMARY %s %d %d %d %.2f %.1f %.2f\n", element.c_str(), around, along, red.num_reduced, seconds,
              peak_mib(), cpu_seconds());
  return 0;
}
