#include "fem/slepc/static_solve.hpp"

#include <optional>

#include "core/errors.hpp"
#include "fem/slepc/petsc_assembly.hpp"
#include "fem/slepc/petsc_check.hpp"
#include "fem/slepc/petsc_owned.hpp"
#include "fem/slepc/shifted_factor.hpp"

namespace fmbd::fem {
namespace {

enum Op : int { kEnd = 0, kSolve = 1, kStiffness = 2, kMass = 3, kNorm = 4 };

// What every rank holds: the pencil, the factor (none for products alone),
// work vectors and the scatter between rank 0's whole vector and the
// distributed one.
class Collective {
 public:
  // K_r + sigma M_r of T factorised.
  Collective(const Model& model, MassFormulation form, const SparseMatrix& T, double sigma)
      : pencil_(assemble_reduced_petsc(model, form, T, {})) {
    factor_.emplace(pencil_, -sigma);
    make_vectors(static_cast<int>(T.cols()));
  }
  // K and M + extra masses over every DOF (T = I), for products only.
  Collective(const Model& model, MassFormulation form, const std::vector<PointMass>& extra_masses)
      : pencil_(assemble_reduced_petsc(model, form, identity_map(model), extra_masses)) {
    make_vectors(model.num_dofs());
  }
  ShiftedFactor::Inertia inertia() const { return factor_->inertia(); }

  // op applied to the `cols` columns of B (rank 0's; null elsewhere).
  Eigen::MatrixXd apply(Op op, const Eigen::MatrixXd* B, int cols) {
    const bool root = detail::world_rank() == 0;
    Eigen::MatrixXd out = root ? Eigen::MatrixXd(n_, cols) : Eigen::MatrixXd();
    for (int c = 0; c < cols; ++c) {
      if (root) {
        PetscScalar* a = nullptr;
        FMBD_PETSC(VecGetArray(whole_.get(), &a));
        Eigen::Map<Eigen::VectorXd>(a, n_) = B->col(c);
        FMBD_PETSC(VecRestoreArray(whole_.get(), &a));
      }
      FMBD_PETSC(VecScatterBegin(to_zero_.get(), whole_.get(), x_.get(), INSERT_VALUES, SCATTER_REVERSE));
      FMBD_PETSC(VecScatterEnd(to_zero_.get(), whole_.get(), x_.get(), INSERT_VALUES, SCATTER_REVERSE));
      if (op == kSolve) FMBD_PETSC(KSPSolve(factor_->ksp(), x_.get(), y_.get()));
      if (op == kStiffness) FMBD_PETSC(MatMult(pencil_.K.get(), x_.get(), y_.get()));
      if (op == kMass) FMBD_PETSC(MatMult(pencil_.M.get(), x_.get(), y_.get()));
      FMBD_PETSC(VecScatterBegin(to_zero_.get(), y_.get(), whole_.get(), INSERT_VALUES, SCATTER_FORWARD));
      FMBD_PETSC(VecScatterEnd(to_zero_.get(), y_.get(), whole_.get(), INSERT_VALUES, SCATTER_FORWARD));
      if (root) {
        const PetscScalar* a = nullptr;
        FMBD_PETSC(VecGetArrayRead(whole_.get(), &a));
        out.col(c) = Eigen::Map<const Eigen::VectorXd>(a, n_);
        FMBD_PETSC(VecRestoreArrayRead(whole_.get(), &a));
      }
    }
    return out;
  }
  double K_norm1() const {
    PetscReal v = 0;
    FMBD_PETSC(MatNorm(pencil_.K.get(), NORM_1, &v));
    return v;
  }

 private:
  void make_vectors(int n) {
    FMBD_PETSC(MatCreateVecs(pencil_.K.get(), x_.out(), nullptr));
    FMBD_PETSC(VecDuplicate(x_.get(), y_.out()));
    FMBD_PETSC(VecScatterCreateToZero(x_.get(), to_zero_.out(), whole_.out()));
    n_ = n;
  }
  DistributedPencil pencil_;
  std::optional<ShiftedFactor> factor_;
  detail::OwnedVec x_, y_, whole_;
  detail::OwnedScatter to_zero_;
  int n_ = 0;
};

void bcast_op(int* op) { MPI_Bcast(op, 2, MPI_INT, 0, PETSC_COMM_WORLD); }

// The ops loop of the ranks > 0, until rank 0 ends it.
void serve(Collective& c) {
  for (;;) {
    int op[2];
    bcast_op(op);
    if (op[0] == kEnd) return;
    if (op[0] == kNorm)
      c.K_norm1();
    else
      c.apply(static_cast<Op>(op[0]), nullptr, op[1]);
  }
}

bool accepted(const ShiftedFactor::Inertia& in) { return in.negative == 0 && in.zero == 0; }

// Rank 0's side of the collective: each call tells the other ranks which
// operation follows; the end when it is destroyed.
class Rank0Ops {
 public:
  explicit Rank0Ops(std::unique_ptr<Collective> c) : c_(std::move(c)) {}
  ~Rank0Ops() {
    int op[2] = {kEnd, 0};
    bcast_op(op);
  }
  Rank0Ops(const Rank0Ops&) = delete;
  Rank0Ops& operator=(const Rank0Ops&) = delete;
  Eigen::MatrixXd run(Op o, const Eigen::MatrixXd& B) {
    int op[2] = {o, static_cast<int>(B.cols())};
    bcast_op(op);
    return c_->apply(o, &B, op[1]);
  }
  double K_norm1() {
    int op[2] = {kNorm, 0};
    bcast_op(op);
    return c_->K_norm1();
  }

 private:
  std::unique_ptr<Collective> c_;
};

class Rank0Solver : public StaticSolver {
 public:
  explicit Rank0Solver(std::unique_ptr<Collective> c) : ops_(std::move(c)) {}
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) override { return ops_.run(kSolve, B); }
  Eigen::MatrixXd K_times(const Eigen::MatrixXd& U) override { return ops_.run(kStiffness, U); }
  Eigen::MatrixXd M_times(const Eigen::MatrixXd& X) override { return ops_.run(kMass, X); }
  double K_norm1() override { return ops_.K_norm1(); }

 private:
  Rank0Ops ops_;
};

// Rank 0's products over every DOF.
class Rank0Products : public MatrixProducts {
 public:
  explicit Rank0Products(std::unique_ptr<Collective> c) : ops_(std::move(c)) {}
  Eigen::MatrixXd K_times(const Eigen::MatrixXd& B) override { return ops_.run(kStiffness, B); }
  Eigen::MatrixXd M_times(const Eigen::MatrixXd& B) override { return ops_.run(kMass, B); }

 private:
  Rank0Ops ops_;
};

}  // namespace

SparseMatrix identity_map(const Model& model) {
  SparseMatrix I(model.num_dofs(), model.num_dofs());
  I.setIdentity();
  I.makeCompressed();
  return I;
}

std::unique_ptr<MatrixProducts> full_products_distributed(const Model& model, MassFormulation form,
                                                          const std::vector<PointMass>& extra_masses) {
  return std::make_unique<Rank0Products>(std::make_unique<Collective>(model, form, extra_masses));
}

void serve_full_products(const Model& model, MassFormulation form, const std::vector<PointMass>& extra_masses) {
  Collective c(model, form, extra_masses);
  serve(c);
}

StaticFactor factor_static_distributed(const Model& model, MassFormulation form, const SparseMatrix& T, double sigma) {
  auto c = std::make_unique<Collective>(model, form, T, sigma);
  const ShiftedFactor::Inertia in = c->inertia();
  StaticFactor out;
  if (!accepted(in))
    out.failure = msg("(MUMPS LDL^T on ", detail::world_size(), " rank", detail::world_size() > 1 ? "s" : "",
                      ": ", in.negative, " negative and ", in.zero, " zero pivots)");
  else
    out.solver = std::make_unique<Rank0Solver>(std::move(c));
  return out;
}

void serve_static_solve(const Model& model, MassFormulation form, const SparseMatrix& T, double sigma) {
  Collective c(model, form, T, sigma);
  if (!accepted(c.inertia())) return;  // rank 0 reports it
  serve(c);
}

}  // namespace fmbd::fem
