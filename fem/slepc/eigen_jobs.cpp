#include "fem/slepc/eigen_jobs.hpp"

#include <petscsys.h>

#include "core/errors.hpp"

#include "fem/slepc/slepc_eigensolver.hpp"

namespace fmbd::fem {
namespace {

enum Job : int { kNoMoreJobs = 0, kSolve = 1 };

template <class T>
void bcast(T* data, int count, MPI_Datatype type) {
  if (count > 0) MPI_Bcast(data, count, type, 0, PETSC_COMM_WORLD);
}


}  // namespace

void broadcast_eigen_job(const SparseMatrix& T, const std::vector<PointMass>& extra_masses, const EigenRequest& req) {
  int header[5] = {kSolve, static_cast<int>(T.rows()), static_cast<int>(T.cols()), static_cast<int>(T.nonZeros()),
                   static_cast<int>(extra_masses.size())};
  bcast(header, 5, MPI_INT);
  FMBD_CHECK(T.isCompressed());
  bcast(const_cast<int*>(T.outerIndexPtr()), header[2] + 1, MPI_INT);
  bcast(const_cast<int*>(T.innerIndexPtr()), header[3], MPI_INT);
  bcast(const_cast<double*>(T.valuePtr()), header[3], MPI_DOUBLE);
  for (const PointMass& pm : extra_masses) {
    int node = pm.node;
    bcast(&node, 1, MPI_INT);
    bcast(const_cast<double*>(pm.M.data()), 36, MPI_DOUBLE);
  }
  double v[5] = {req.cutoff_hz, req.shift, req.tolerance, req.rigid_tolerance, 0};
  int k[3] = {req.num_modes, req.expected_rigid, req.max_iterations};
  bcast(v, 5, MPI_DOUBLE);
  bcast(k, 3, MPI_INT);
}

void broadcast_no_more_jobs() {
  int header[5] = {kNoMoreJobs, 0, 0, 0, 0};
  bcast(header, 5, MPI_INT);
}

void serve_eigen_jobs(const std::function<const Model&()>& model, MassFormulation form) {
  for (;;) {
    int header[5];
    bcast(header, 5, MPI_INT);
    if (header[0] == kNoMoreJobs) return;
    const int rows = header[1], cols = header[2], nnz = header[3];
    std::vector<int> outer(cols + 1), inner(nnz);
    std::vector<double> values(nnz);
    bcast(outer.data(), cols + 1, MPI_INT);
    bcast(inner.data(), nnz, MPI_INT);
    bcast(values.data(), nnz, MPI_DOUBLE);
    const SparseMatrix T = Eigen::Map<const SparseMatrix>(rows, cols, nnz, outer.data(), inner.data(), values.data());
    std::vector<PointMass> extra(header[4]);
    for (PointMass& pm : extra) {
      bcast(&pm.node, 1, MPI_INT);
      bcast(pm.M.data(), 36, MPI_DOUBLE);
    }
    double v[5];
    int k[3];
    bcast(v, 5, MPI_DOUBLE);
    bcast(k, 3, MPI_INT);
    EigenRequest req;
    req.cutoff_hz = v[0];
    req.shift = v[1];
    req.tolerance = v[2];
    req.rigid_tolerance = v[3];
    req.num_modes = k[0];
    req.expected_rigid = k[1];
    req.max_iterations = k[2];
    solve_eigen_slepc(model(), form, T, extra, req, nullptr, nullptr);
  }
}

}  // namespace fmbd::fem
