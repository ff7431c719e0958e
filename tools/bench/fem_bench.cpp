// Benchmark (not a test): the FE stage on a beam lattice of about 100k DOFs.
// Times separately the assembly, the constraint reduction, the CHOLMOD
// factorisation of K - sigma M, the shift-invert Lanczos iteration for 20 modes
// over that factor, and solve_eigen end to end. Prints DOFs, nonzeros and the
// peak resident memory (getrusage ru_maxrss).
//
//   fem_bench [--lattice=NX,NY,NZ] [benchmark flags]
// The lattice has NX x NY x NZ nodes 1 m apart, a steel tube along every edge
// between neighbours, the bottom layer clamped. Default 26,26,26: 105,456 DOFs.
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "fem/assembly.hpp"
#include "fem/cholmod_factor.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/model.hpp"

namespace {

using namespace fmbd::fem;

constexpr int kModes = 20;
int g_nx = 26, g_ny = 26, g_nz = 26;

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;  // kB on Linux
}

Model lattice(int nx, int ny, int nz) {
  Model m;
  m.source = "beam lattice";
  const Material steel{"steel", 210e9, 0.3, 7850};
  BeamSection horizontal = BeamSection::circular_tube(0.1, 0.005, steel.nu);
  horizontal.orientation = {0, 0, 1};
  BeamSection vertical = horizontal;
  vertical.orientation = {1, 0, 0};
  m.sets = {{"horizontal", SetKind::Beam, steel, horizontal, {}}, {"vertical", SetKind::Beam, steel, vertical, {}}};
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.add_node(Vec3(i, j, k));
  long tag = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.beams.push_back({0, {id(i, j, k), id(i + 1, j, k)}, tag++});
        if (j + 1 < ny) m.beams.push_back({0, {id(i, j, k), id(i, j + 1, k)}, tag++});
        if (k + 1 < nz) m.beams.push_back({1, {id(i, j, k), id(i, j, k + 1)}, tag++});
      }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.node_sets["base"].push_back(id(i, j, 0));
  return m;
}

// Everything built once, shared by the benchmarks.
struct Problem {
  Model model;
  SystemMatrices sys;
  Reduction red;
  SparseMatrix K, M;  // reduced
  double sigma = 0;
  EigenSolution sol;  // solve_eigen once, end to end, with its own stage timings
};

Problem& problem() {
  static std::unique_ptr<Problem> p;
  if (!p) {
    p = std::make_unique<Problem>();
    p->model = lattice(g_nx, g_ny, g_nz);
    p->sys = assemble(p->model);
    std::vector<NodeCondition> conds;
    for (int n : p->model.node_set("base")) conds.push_back(NodeCondition::fixed(n, "base"));
    p->red = build_reduction(p->model, conds);
    p->K = SparseMatrix(p->red.T.transpose() * p->sys.K * p->red.T);
    p->M = SparseMatrix(p->red.T.transpose() * p->sys.M * p->red.T);
    // The shift solve_eigen picks for this model, so the factor timed is the one it uses.
    EigenRequest req;
    req.num_modes = kModes;
    p->sol = solve_eigen(p->K, p->M, req);
    p->sigma = p->sol.shift;
    std::printf("lattice %d x %d x %d nodes: %d beams, %d DOFs (%d after clamping the base), "
                "K nonzeros %ld (full), reduced K nonzeros %ld, M nonzeros %ld, shift sigma %.4g\n",
                g_nx, g_ny, g_nz, static_cast<int>(p->model.beams.size()), p->model.num_dofs(),
                p->red.num_reduced, static_cast<long>(p->sys.K.nonZeros()), static_cast<long>(p->K.nonZeros()),
                static_cast<long>(p->M.nonZeros()), p->sigma);
    // The stage split as solve_eigen measures it (wall s), so one factorisation
    // suffices when the benchmarks below are filtered out on a busy machine.
    const EigenSolution& s = p->sol;
    std::printf("solve_eigen (%d modes): %d factorisation(s) %.2f s (L nonzeros %ld), Lanczos %.2f s of which "
                "%d forward-backward solves %.2f s, %d restarts; f1 %.4g Hz, f%d %.4g Hz, max residual %.2g; "
                "peak resident %.1f MB\n",
                kModes, s.factorizations, s.seconds_factorization, s.factor_nonzeros, s.seconds_lanczos,
                s.operator_applications, s.seconds_solves, s.lanczos_iterations, s.frequency_hz()(0),
                static_cast<int>(s.omega2.size()), s.frequency_hz()(s.omega2.size() - 1), s.residual.maxCoeff(),
                peak_rss_mb());
    std::fflush(stdout);
  }
  return *p;
}

void report(benchmark::State& state) {
  state.counters["dofs"] = problem().red.num_reduced;
  state.counters["peak_MB"] = peak_rss_mb();
}

void BM_Assemble(benchmark::State& state) {
  Problem& p = problem();
  for (auto _ : state) {
    SystemMatrices s = assemble(p.model);
    benchmark::DoNotOptimize(s.K.nonZeros());
  }
  state.counters["K_nnz"] = p.sys.K.nonZeros();
  report(state);
}

void BM_Reduce(benchmark::State& state) {
  Problem& p = problem();
  std::vector<NodeCondition> conds;
  for (int n : p.model.node_set("base")) conds.push_back(NodeCondition::fixed(n, "base"));
  for (auto _ : state) {
    const Reduction red = build_reduction(p.model, conds);
    SparseMatrix K = red.T.transpose() * p.sys.K * red.T;
    SparseMatrix M = red.T.transpose() * p.sys.M * red.T;
    benchmark::DoNotOptimize(K.nonZeros() + M.nonZeros());
  }
  report(state);
}

void BM_Factorise(benchmark::State& state) {
  Problem& p = problem();
  long factor_nnz = 0;
  for (auto _ : state) {
    CholmodFactor f;  // symbolic analysis (ordering) and numeric factorisation
    const SparseMatrix A = p.K - p.sigma * p.M;
    if (f.factor(A) >= 0) state.SkipWithError("K - sigma M is not positive definite");
    factor_nnz = f.factor_nonzeros();
  }
  state.counters["L_nnz"] = factor_nnz;
  report(state);
}

// (K - sigma M)^{-1} x over a factor computed outside the timed loop.
class PrefactoredShiftInvert {
 public:
  using Scalar = double;
  PrefactoredShiftInvert(CholmodFactor& f, Eigen::Index n) : f_(f), n_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double) {}  // factor already holds K - sigma M
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    y = f_.solve(x);
    ++solves;
  }
  mutable long solves = 0;

 private:
  CholmodFactor& f_;
  Eigen::Index n_;
};

void BM_Lanczos(benchmark::State& state) {
  Problem& p = problem();
  CholmodFactor f;
  if (f.factor(SparseMatrix(p.K - p.sigma * p.M)) >= 0) {
    state.SkipWithError("K - sigma M is not positive definite");
    return;
  }
  const int nev = kModes + 2;  // as solve_eigen: two guard pairs
  const int ncv = std::max(2 * nev + 1, nev + 20);
  long solves = 0, restarts = 0;
  for (auto _ : state) {
    PrefactoredShiftInvert op(f, p.K.rows());
    Spectra::SparseSymMatProd<double> bop(p.M);
    Spectra::SymGEigsShiftSolver<PrefactoredShiftInvert, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>
        eigs(op, bop, nev, ncv, p.sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-10, Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful) state.SkipWithError("Lanczos did not converge");
    benchmark::DoNotOptimize(eigs.eigenvalues().data());
    solves = op.solves;
    restarts = eigs.num_iterations();
  }
  state.counters["solves"] = solves;
  state.counters["restarts"] = restarts;
  report(state);
}

void BM_SolveEigen(benchmark::State& state) {
  Problem& p = problem();
  EigenSolution sol;
  for (auto _ : state) {
    EigenRequest req;
    req.num_modes = kModes;
    sol = solve_eigen(p.K, p.M, req);
  }
  state.counters["factorizations"] = sol.factorizations;
  state.counters["f1_Hz"] = sol.frequency_hz()(0);
  state.counters["f20_Hz"] = sol.frequency_hz()(sol.omega2.size() - 1);
  state.counters["max_residual"] = sol.residual.maxCoeff();
  report(state);
}

BENCHMARK(BM_Assemble)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Reduce)->Unit(benchmark::kMillisecond)->Iterations(3);
// One iteration each: a factorisation of the lattice takes minutes with the
// reference BLAS (nested-dissection separators of a 3D lattice are dense).
BENCHMARK(BM_Factorise)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Lanczos)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SolveEigen)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--lattice=", 10) == 0 &&
        std::sscanf(argv[i] + 10, "%d,%d,%d", &g_nx, &g_ny, &g_nz) == 3 && g_nx > 1 && g_ny > 1 && g_nz > 1)
      continue;
    std::fprintf(stderr, "fem_bench: unknown or bad argument '%s'\nusage: fem_bench [--lattice=NX,NY,NZ] "
                 "[Google Benchmark flags]\n", argv[i]);
    return 2;
  }
  problem();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("peak resident memory %.1f MB\n", peak_rss_mb());
  return 0;
}
