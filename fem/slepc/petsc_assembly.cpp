#include "fem/slepc/petsc_assembly.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "core/errors.hpp"
#include "fem/element_scatter.hpp"
#include "fem/slepc/petsc_check.hpp"

namespace fmbd::fem {
namespace {

using RowMajorT = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// T_e^T A_e T_e of one item, added to the reduced triplets.
class ElementReducer {
 public:
  explicit ElementReducer(const SparseMatrix& T) : T_(T) {}
  void add(detail::Triplets& out, const Eigen::MatrixXd& Ae, const int* nodes, int num_nodes) {
    const int rows = kDofsPerNode * num_nodes;
    cols_.clear();
    for (int a = 0; a < num_nodes; ++a)
      for (int i = 0; i < kDofsPerNode; ++i)
        for (RowMajorT::InnerIterator it(T_, kDofsPerNode * nodes[a] + i); it; ++it)
          if (std::find(cols_.begin(), cols_.end(), it.col()) == cols_.end()) cols_.push_back(it.col());
    Te_.setZero(rows, cols_.size());
    for (int a = 0; a < num_nodes; ++a)
      for (int i = 0; i < kDofsPerNode; ++i)
        for (RowMajorT::InnerIterator it(T_, kDofsPerNode * nodes[a] + i); it; ++it) {
          const auto c = std::find(cols_.begin(), cols_.end(), it.col()) - cols_.begin();
          Te_(kDofsPerNode * a + i, c) = it.value();
        }
    Ar_.noalias() = Te_.transpose() * Ae * Te_;
    for (int j = 0; j < Ar_.cols(); ++j)
      for (int i = 0; i < Ar_.rows(); ++i)
        if (Ar_(i, j) != 0.0) out.emplace_back(cols_[i], cols_[j], Ar_(i, j));
  }

 private:
  RowMajorT T_;
  std::vector<int> cols_;
  Eigen::MatrixXd Te_, Ar_;
};

// The triplets summed per entry (Eigen), then handed to PETSc as coordinates.
PetscMatrix to_petsc(detail::Triplets& t, int n) {
  SparseMatrix local(n, n);
  local.setFromTriplets(t.begin(), t.end());
  detail::Triplets().swap(t);
  std::vector<PetscInt> ii, jj;
  std::vector<PetscScalar> vv;
  ii.reserve(local.nonZeros());
  jj.reserve(local.nonZeros());
  vv.reserve(local.nonZeros());
  for (int j = 0; j < local.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(local, j); it; ++it) {
      ii.push_back(it.row());
      jj.push_back(it.col());
      vv.push_back(it.value());
    }
  local = SparseMatrix();
  Mat A;
  FMBD_PETSC(MatCreate(PETSC_COMM_WORLD, &A));
  PetscMatrix out(A);
  FMBD_PETSC(MatSetSizes(A, PETSC_DECIDE, PETSC_DECIDE, n, n));
  FMBD_PETSC(MatSetType(A, MATAIJ));
  FMBD_PETSC(MatSetPreallocationCOO(A, static_cast<PetscCount>(ii.size()), ii.data(), jj.data()));
  FMBD_PETSC(MatSetValuesCOO(A, vv.data(), ADD_VALUES));
  FMBD_PETSC(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
  return out;
}

}  // namespace

PetscMatrix& PetscMatrix::operator=(PetscMatrix&& o) noexcept {
  if (this != &o) {
    if (m_) MatDestroy(&m_);
    m_ = o.m_;
    o.m_ = nullptr;
  }
  return *this;
}
PetscMatrix::~PetscMatrix() {
  if (m_) MatDestroy(&m_);
}

DistributedPencil assemble_reduced_petsc(const Model& model, MassFormulation form, const SparseMatrix& T,
                                         const std::vector<PointMass>& extra_masses) {
  FMBD_CHECK(T.rows() == model.num_dofs(), "T has ", T.rows(), " rows for ", model.num_dofs(), " DOFs");
  PetscMPIInt rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const int n = static_cast<int>(T.cols());
  const long items = num_element_items(model) + static_cast<long>(extra_masses.size());
  const int first = static_cast<int>(items * rank / size), last = static_cast<int>(items * (rank + 1) / size);

  ElementReducer reduce(T);
  detail::Triplets tk, tm;
  visit_elements(model, form, first, last,
                 [&](const int* nodes, int num_nodes, const Eigen::MatrixXd* Ke, const Eigen::MatrixXd& Me) {
                   if (Ke) reduce.add(tk, *Ke, nodes, num_nodes);
                   reduce.add(tm, Me, nodes, num_nodes);
                 });
  // The extra masses are the last items.
  const int base = num_element_items(model);
  for (int k = std::max(first - base, 0); k < last - base; ++k) {
    const PointMass& pm = extra_masses[k];
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    reduce.add(tm, Eigen::MatrixXd(pm.M), &pm.node, 1);
  }
  DistributedPencil out;
  out.local_entries = static_cast<long>(tk.size() + tm.size());
  out.K = to_petsc(tk, n);
  out.M = to_petsc(tm, n);
  return out;
}

}  // namespace fmbd::fem
