#include "fem/slepc/slepc_eigensolver.hpp"

#include <slepceps.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <numeric>

#include "core/errors.hpp"
#include "fem/slepc/petsc_check.hpp"
#include "fem/eigen_pairs.hpp"
#include "fem/strain_energy.hpp"
#include "fem/slepc/petsc_assembly.hpp"
#include "fem/slepc/petsc_owned.hpp"
#include "fem/slepc/shifted_factor.hpp"

namespace fmbd::fem {
namespace {

using detail::world_rank;
using detail::world_size;

constexpr double kTwoPi = 6.283185307179586;
constexpr int kMumpsFactorEntries = 29;  // INFOG(29): entries of the factors (negative: millions)

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }


// Peak resident memory of this process so far, MiB (VmHWM).
double peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

using OwnedEps = detail::Owned<EPS, EPSDestroy>;
using detail::OwnedScatter;
using detail::OwnedVec;

// Sets a KSP to one MUMPS LDL^T factorisation (Cholesky of a symmetric
// matrix, indefinite allowed) and returns its preconditioner.
PC mumps_ldlt(KSP ksp) {
  PC pc;
  FMBD_PETSC(KSPSetType(ksp, KSPPREONLY));
  FMBD_PETSC(KSPGetPC(ksp, &pc));
  FMBD_PETSC(PCSetType(pc, PCCHOLESKY));
  FMBD_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  return pc;
}

long factor_entries(Mat F) {
  PetscInt v = 0;
  if (MatMumpsGetInfog(F, kMumpsFactorEntries, &v) != 0) return 0;
  return v < 0 ? -static_cast<long>(v) * 1000000L : static_cast<long>(v);
}

// max K_ii / M_ii over DOFs with mass (diagonal_ratio_max of the serial path).
double distributed_diagonal_ratio_max(const DistributedPencil& p) {
  OwnedVec kd, md;
  FMBD_PETSC(MatCreateVecs(p.K.get(), kd.out(), nullptr));
  FMBD_PETSC(VecDuplicate(kd.get(), md.out()));
  FMBD_PETSC(MatGetDiagonal(p.K.get(), kd.get()));
  FMBD_PETSC(MatGetDiagonal(p.M.get(), md.get()));
  PetscReal mmax = 0;
  FMBD_PETSC(VecNorm(md.get(), NORM_INFINITY, &mmax));
  const PetscScalar *k = nullptr, *m = nullptr;
  PetscInt nl = 0;
  FMBD_PETSC(VecGetLocalSize(kd.get(), &nl));
  FMBD_PETSC(VecGetArrayRead(kd.get(), &k));
  FMBD_PETSC(VecGetArrayRead(md.get(), &m));
  double r = 0;
  for (PetscInt i = 0; i < nl; ++i)
    if (m[i] > 1e-12 * mmax) r = std::max(r, k[i] / m[i]);
  FMBD_PETSC(VecRestoreArrayRead(kd.get(), &k));
  FMBD_PETSC(VecRestoreArrayRead(md.get(), &m));
  double all = 0;
  MPI_Allreduce(&r, &all, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return all > 0 ? all : 1.0;
}

using Inertia = ShiftedFactor::Inertia;

// Inertia of K - lambda M by one MUMPS LDL^T factorisation.
Inertia inertia(const DistributedPencil& p, double lambda, EigenSolution& sol) {
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  const Inertia in = ShiftedFactor(p, lambda).inertia();
  sol.seconds_sturm += seconds_since(t0);
  sol.cpu_seconds_sturm += cpu_now() - c0;
  return in;
}

// The `nev` eigenpairs of K x = lambda M x nearest above sigma (the lowest when
// sigma lies below the spectrum), ascending; eigenvectors on rank 0 only.
RawPairs krylov_schur(const DistributedPencil& p, int nev, double sigma, double tol, int maxit, EigenSolution& sol,
                      const EigenRequest& req, Eigen::VectorXd& residual) {
  PetscInt n = 0;
  FMBD_PETSC(MatGetSize(p.K.get(), &n, nullptr));
  // The CHOLMOD backend's basis size (eigensolver.cpp).
  const int ncv = std::min<int>(n, std::max(2 * nev + 1, nev + 20));
  if (req.progress)
    req.progress(msg("SLEPc Krylov-Schur: ", nev, " eigenpairs, ", ncv, " basis vectors, shift-and-invert at sigma = ",
                     sigma, " (MUMPS LDL^T on ", world_size(), " rank", world_size() > 1 ? "s" : "", ")"));
  OwnedEps eps;
  FMBD_PETSC(EPSCreate(PETSC_COMM_WORLD, eps.out()));
  FMBD_PETSC(EPSSetOperators(eps.get(), p.K.get(), p.M.get()));
  FMBD_PETSC(EPSSetProblemType(eps.get(), EPS_GHEP));
  FMBD_PETSC(EPSSetType(eps.get(), EPSKRYLOVSCHUR));
  FMBD_PETSC(EPSSetWhichEigenpairs(eps.get(), EPS_TARGET_MAGNITUDE));
  FMBD_PETSC(EPSSetTarget(eps.get(), sigma));
  FMBD_PETSC(EPSSetDimensions(eps.get(), nev, ncv, PETSC_DEFAULT));
  FMBD_PETSC(EPSSetTolerances(eps.get(), tol, maxit));
  ST st;
  FMBD_PETSC(EPSGetST(eps.get(), &st));
  FMBD_PETSC(STSetType(st, STSINVERT));
  FMBD_PETSC(STSetMatStructure(st, DIFFERENT_NONZERO_PATTERN));
  KSP ksp;
  FMBD_PETSC(STGetKSP(st, &ksp));
  PC pc = mumps_ldlt(ksp);
  FMBD_PETSC(EPSSetFromOptions(eps.get()));  // PETSC_OPTIONS may adjust
  auto t0 = Clock::now();
  double c0 = cpu_now();
  FMBD_PETSC(EPSSetUp(eps.get()));  // the factorisation of K - sigma M
  ++sol.factorizations;
  sol.seconds_factorization += seconds_since(t0);
  sol.cpu_seconds_factorization += cpu_now() - c0;
  Mat F;
  FMBD_PETSC(PCFactorGetMatrix(pc, &F));
  sol.factor_nonzeros = factor_entries(F);
  t0 = Clock::now();
  c0 = cpu_now();
  FMBD_PETSC(EPSSolve(eps.get()));
  sol.seconds_lanczos += seconds_since(t0);
  sol.cpu_seconds_lanczos += cpu_now() - c0;
  PetscInt nconv = 0, its = 0;
  FMBD_PETSC(EPSGetConverged(eps.get(), &nconv));
  FMBD_PETSC(EPSGetIterationNumber(eps.get(), &its));
  sol.lanczos_iterations += static_cast<int>(its);
  if (nconv < nev)
    throw NumericalError(msg("eigensolver (SLEPc): Krylov-Schur converged ", nconv, " of ", nev, " eigenpairs (",
                             ncv, " basis vectors, ", its, " restarts, tolerance ", tol,
                             "). Likely causes: many repeated or clustered frequencies near the highest "
                             "requested mode, or too tight a tolerance; ask for a few more modes"));
  // The lowest nev of the converged pairs, ascending; their eigenvectors to
  // rank 0, one at a time, straight into their sorted column (so rank 0 holds
  // n_r x nev doubles, once), mass-normalised and their residuals
  // ||K x - lambda M x|| / ||K x|| computed first with the distributed
  // matrices (classify_eigenpairs' first step, without serial ones).
  const bool root = world_rank() == 0;
  Eigen::VectorXd lambda_all(nconv);
  for (PetscInt k = 0; k < nconv; ++k) {
    PetscScalar lam = 0;
    FMBD_PETSC(EPSGetEigenvalue(eps.get(), k, &lam, nullptr));
    lambda_all(k) = PetscRealPart(lam);
  }
  std::vector<int> idx(nconv);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return lambda_all(a) < lambda_all(b); });
  RawPairs out{Eigen::VectorXd(nev), root ? Eigen::MatrixXd(n, nev) : Eigen::MatrixXd()};
  residual = Eigen::VectorXd(nev);
  OwnedVec x, x0, kx, mx;
  OwnedScatter to_zero;
  FMBD_PETSC(MatCreateVecs(p.K.get(), x.out(), nullptr));
  FMBD_PETSC(VecDuplicate(x.get(), kx.out()));
  FMBD_PETSC(VecDuplicate(x.get(), mx.out()));
  FMBD_PETSC(VecScatterCreateToZero(x.get(), to_zero.out(), x0.out()));
  for (int j = 0; j < nev; ++j) {
    PetscScalar lam = 0;
    FMBD_PETSC(EPSGetEigenpair(eps.get(), idx[j], &lam, nullptr, x.get(), nullptr));
    out.lambda(j) = PetscRealPart(lam);
    FMBD_PETSC(MatMult(p.K.get(), x.get(), kx.get()));
    FMBD_PETSC(MatMult(p.M.get(), x.get(), mx.get()));
    PetscScalar mk = 0;
    PetscReal kx_norm = 0, r_norm = 0;
    FMBD_PETSC(VecDot(x.get(), mx.get(), &mk));
    FMBD_PETSC(VecNorm(kx.get(), NORM_2, &kx_norm));
    FMBD_PETSC(VecAXPY(kx.get(), -lam, mx.get()));  // K x - lambda M x
    FMBD_PETSC(VecNorm(kx.get(), NORM_2, &r_norm));
    if (!(PetscRealPart(mk) > 0))
      throw InternalError(msg("eigensolver (SLEPc): pair ", j, " has non-positive modal mass ", PetscRealPart(mk)));
    residual(j) = r_norm / std::max<double>(kx_norm, 1e-300);
    FMBD_PETSC(VecScale(x.get(), 1.0 / std::sqrt(PetscRealPart(mk))));
    FMBD_PETSC(VecScatterBegin(to_zero.get(), x.get(), x0.get(), INSERT_VALUES, SCATTER_FORWARD));
    FMBD_PETSC(VecScatterEnd(to_zero.get(), x.get(), x0.get(), INSERT_VALUES, SCATTER_FORWARD));
    if (root) {
      const PetscScalar* a = nullptr;
      FMBD_PETSC(VecGetArrayRead(x0.get(), &a));
      out.X.col(j) = Eigen::Map<const Eigen::VectorXd>(a, n);
      FMBD_PETSC(VecRestoreArrayRead(x0.get(), &a));
    }
  }
  return out;
}

// The rigid eigenvalues from the strain energy, as fem::refine_rigid_eigenvalues
// for the CHOLMOD backend; the modes are mass-normalised (x^T M_r x = 1 to
// round-off), so no reduced mass matrix is needed.
void refine_rigid(const Model& model, const SparseMatrix& T, EigenSolution& sol) {
  sol.rigid_omega2_lanczos = sol.rigid_omega2;
  for (int k = 0; k < sol.rigid_modes.cols(); ++k)
    sol.rigid_omega2(k) = 2 * strain_energy(model, T * sol.rigid_modes.col(k));
}

}  // namespace

SlepcSession::SlepcSession() {
  FMBD_PETSC(SlepcInitializeNoArguments());
  rank_ = world_rank();
  size_ = world_size();
}
SlepcSession::~SlepcSession() { SlepcFinalize(); }
void SlepcSession::abort_all() {
  MPI_Abort(PETSC_COMM_WORLD, 1);
  std::abort();
}

EigenSolution solve_eigen_slepc(const Model& model, MassFormulation form, const SparseMatrix& T,
                                const std::vector<PointMass>& extra_masses, const EigenRequest& req) {
  const bool root = world_rank() == 0;
  const int n = static_cast<int>(T.cols());
  if (req.num_modes <= 0 && req.cutoff_hz <= 0)
    throw InputError("eigensolver: ask for a number of modes or a cutoff frequency (both are zero)");
  if (req.shift > 0) throw InputError(msg("eigensolver: the shift must be below zero, got ", req.shift));
  if (n == 0) throw InputError("eigensolver: the constrained model has no free DOFs");
  // Tiny problems (a few free DOFs): the dense path of the CHOLMOD backend on
  // rank 0 alone, which assembles the serial matrices for it.
  if (n <= 12) {
    if (!root) return EigenSolution{};
    const SystemMatrices KM = assemble(model, form);
    const SparseMatrix Maug = extra_masses.empty() ? KM.M : SparseMatrix(KM.M + assemble_point_masses(model, extra_masses));
    EigenSolution tiny = solve_eigen(T.transpose() * KM.K * T, T.transpose() * Maug * T, req);
    refine_rigid(model, T, tiny);
    return tiny;
  }

  EigenSolution sol;
  const int rigid = std::max(0, req.expected_rigid);
  const double lambda_cut = req.cutoff_hz > 0 ? std::pow(kTwoPi * req.cutoff_hz, 2) : 0.0;
  const int extra = kExtraPairs;
  int nev = rigid + (req.num_modes > 0 ? req.num_modes : 20) + extra;

  auto t0 = Clock::now();
  if (req.progress) req.progress(msg("distributed assembly of the reduced K and M (", n, " DOFs) on ", world_size(),
                                     " rank", world_size() > 1 ? "s" : ""));
  const DistributedPencil pencil = assemble_reduced_petsc(model, form, T, extra_masses);
  if (req.progress) req.progress(msg("distributed assembly: ", seconds_since(t0), " s"));

  int below_cut = -1;
  if (lambda_cut > 0) {
    if (req.progress) req.progress(msg("Sturm count below ", req.cutoff_hz, " Hz: inertia of the MUMPS LDL^T of K - lambda_cut M"));
    const Inertia in = inertia(pencil, lambda_cut, sol);
    below_cut = static_cast<int>(in.negative);
    sol.sturm_count = below_cut;
    if (in.zero > 0)
      sol.warnings.push_back(msg("WARNING: the cutoff ", req.cutoff_hz, " Hz lies within rounding of an eigenvalue (",
                                 in.zero, " zero pivots of K - lambda_cut M); a mode at the cutoff may be kept or "
                                 "dropped; move the cutoff slightly"));
    if (req.progress) req.progress(msg("Sturm count: ", below_cut, " eigenvalues below the cutoff"));
  }
  // As in solve_eigen: by count unless the cutoff binds and keeps an elastic mode.
  const bool by_count =
      lambda_cut <= 0 || below_cut <= rigid || (req.num_modes > 0 && below_cut - rigid > req.num_modes);
  if (lambda_cut > 0 && below_cut <= rigid) nev = rigid + 1 + extra;

  const double scale = distributed_diagonal_ratio_max(pencil);
  double sigma = req.shift != 0 ? req.shift : shift_policy::initial(scale);
  if (req.shift == 0 && rigid > 0) {
    Eigen::VectorXd unused;
    const RawPairs probe =
        krylov_schur(pencil, std::min(rigid + 1, n - 1), sigma, 1e-6, req.max_iterations, sol, req, unused);
    sigma = shift_policy::after_probe(sigma, probe.lambda(probe.lambda.size() - 1));
  }
  RawPairs raw;
  Eigen::VectorXd residual;  // per pair of raw
  auto run = [&](int want) {
    if (by_count) {
      raw = krylov_schur(pencil, std::min(want, n - 1), sigma, req.tolerance, req.max_iterations, sol, req, residual);
      return;
    }
    // Cutoff: the counted pairs and two more, of which exactly the count must lie below.
    RawPairs found = krylov_schur(pencil, std::min(below_cut + extra, n - 1), sigma, req.tolerance,
                                  req.max_iterations, sol, req, residual);
    const int below = static_cast<int>((found.lambda.array() < lambda_cut).count());
    if (below != below_cut)
      throw NumericalError(msg("eigensolver (SLEPc): Krylov-Schur found ", below, " eigenvalues below the cutoff of ",
                               req.cutoff_hz, " Hz but the inertia of K - lambda_cut M gives ", below_cut,
                               " (rigid included; tolerance ", req.tolerance,
                               "). Likely causes: an eigenvalue within the tolerance of the cutoff (move the cutoff "
                               "slightly) or an eigenvalue of high multiplicity"));
    // The pairs below the cutoff; the two beyond stay as unused columns of X
    // (no copy of the largest matrix of the stage).
    raw = std::move(found);
    raw.lambda = raw.lambda.head(below_cut).eval();
    residual = residual.head(below_cut).eval();
  };
  run(nev);
  if (req.shift == 0 && rigid == 0 && shift_policy::rigid_free_move(sigma, raw.lambda(0)) != 0) {
    sigma = shift_policy::rigid_free_move(sigma, raw.lambda(0));
    run(nev);
  }
  const int guard = by_count ? extra : 0;
  sol.shift = sigma;

  // Per-rank peak memory and CPU time, for the report.
  double mine[2] = {peak_rss_mib(), cpu_now()};
  std::vector<double> per_rank(2 * world_size());
  MPI_Gather(mine, 2, MPI_DOUBLE, per_rank.data(), 2, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  if (req.progress) {
    std::string line = "per-rank peak memory [MiB] / CPU [s]:";
    for (int r = 0; r < world_size(); ++r) line += msg(" rank ", r, " ", per_rank[2 * r], " / ", per_rank[2 * r + 1]);
    req.progress(line);
  }
  if (!root) return EigenSolution{};
  classify_normalised_eigenpairs(n, scale, req, std::move(raw), residual, guard, sol);
  refine_rigid(model, T, sol);
  return sol;
}

}  // namespace fmbd::fem
