#pragma once
// Distributed assembly of the reduced stiffness and mass matrices into PETSc
// matrices (MATAIJ over PETSC_COMM_WORLD, rows split in contiguous blocks by
// PETSc).
//
// Each rank assembles its share of the element items (fem::visit_elements:
// beams, shells, concentrated masses, in equal-count blocks by rank) and
// eliminates the constraints element by element with the rows of the same
// elimination map T as the serial path (fem/constraints.hpp: u = T u_r):
// K_r = sum_e T_e^T K_e T_e, T_e the rows of T of the element's DOFs. That is
// T^T K T term by term, so the reduced matrices equal the serial path's up to
// the order of the sums. Its entries go to PETSc as coordinates
// (MatSetPreallocationCOO / MatSetValuesCOO), which preallocates exactly and
// sends entries of rows another rank owns to that rank.
#include <petscmat.h>

#include <vector>

#include "fem/assembly.hpp"

namespace fmbd::fem {

/// A PETSc matrix destroyed with its owner.
class PetscMatrix {
 public:
  PetscMatrix() = default;
  explicit PetscMatrix(Mat m) : m_(m) {}
  PetscMatrix(PetscMatrix&& o) noexcept : m_(o.m_) { o.m_ = nullptr; }
  PetscMatrix& operator=(PetscMatrix&& o) noexcept;
  PetscMatrix(const PetscMatrix&) = delete;
  PetscMatrix& operator=(const PetscMatrix&) = delete;
  ~PetscMatrix();
  Mat get() const { return m_; }

 private:
  Mat m_ = nullptr;
};

struct DistributedPencil {
  PetscMatrix K, M;   ///< reduced stiffness and mass, n_r x n_r
  long local_entries = 0;  ///< coordinate entries this rank contributed (K and M)
};

/// Collective over PETSC_COMM_WORLD; every rank passes the same model, T
/// (num_dofs x n_r) and extra masses (augmentation, added to M only).
DistributedPencil assemble_reduced_petsc(const Model& model, MassFormulation form, const SparseMatrix& T,
                                         const std::vector<PointMass>& extra_masses);

}  // namespace fmbd::fem
