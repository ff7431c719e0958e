#include "fem/slepc/eigen_jobs.hpp"

#include <petscsys.h>

#include <algorithm>

#include "core/errors.hpp"
#include "fem/slepc/petsc_check.hpp"

#include "fem/slepc/slepc_eigensolver.hpp"

namespace fmbd::fem {
namespace {

using detail::world_rank;
using detail::world_size;

enum Job : int { kNoMoreJobs = 0, kSolve = 1, kElementSums = 2 };

template <class T>
void bcast(T* data, int count, MPI_Datatype type) {
  if (count > 0) MPI_Bcast(data, count, type, 0, PETSC_COMM_WORLD);
}


// The nodes of element item `item` (beams, shells, concentrated masses).
template <class F>
void item_nodes(const Model& model, int item, F&& f) {
  const int nb = static_cast<int>(model.beams.size()), ns = static_cast<int>(model.shells.size());
  if (item < nb) {
    for (int a : model.beams[item].nodes) f(a);
  } else if (item < nb + ns) {
    const auto& e = model.shells[item - nb];
    for (int a = 0; a < e.num_nodes; ++a) f(e.nodes[a]);
  } else {
    f(model.masses[item - nb - ns].node);
  }
}

// Every rank's part of an element-sum job: the reduced DOFs its items touch
// to rank 0, their rows of X back, the full-DOF rows T X of its nodes, its
// sums, added on rank 0. X is rank 0's (n_r x nm); the others pass null.
std::vector<double> element_sums(const Model& model, const SparseMatrix& T, const Eigen::MatrixXd* X, int nm,
                                 int q_node, const ElementSums& sums) {
  using RowMajorT = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  const int rank = world_rank(), size = world_size();
  const long items = num_element_items(model);
  const int first = static_cast<int>(items * rank / size), last = static_cast<int>(items * (rank + 1) / size);
  std::vector<int> node_row(model.num_nodes(), -1), nodes;
  for (int item = first; item < last; ++item)
    item_nodes(model, item, [&](int a) {
      if (node_row[a] < 0) {
        node_row[a] = kDofsPerNode * static_cast<int>(nodes.size());
        nodes.push_back(a);
      }
    });
  const RowMajorT Tr = T;
  std::vector<int> needed;
  for (int a : nodes)
    for (int i = 0; i < kDofsPerNode; ++i)
      for (RowMajorT::InnerIterator it(Tr, kDofsPerNode * a + i); it; ++it) needed.push_back(it.col());
  std::sort(needed.begin(), needed.end());
  needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
  // Indices to rank 0, rows back (row-major, nm values per index).
  int count = static_cast<int>(needed.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, PETSC_COMM_WORLD);
  std::vector<int> all;
  if (rank == 0) {
    for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(displs[size - 1] + counts[size - 1]);
  }
  MPI_Gatherv(needed.data(), count, MPI_INT, all.data(), counts.data(), displs.data(), MPI_INT, 0, PETSC_COMM_WORLD);
  std::vector<double> packed;
  std::vector<int> vcounts(size), vdispls(size);
  if (rank == 0) {
    packed.resize(all.size() * static_cast<size_t>(nm));
    for (size_t j = 0; j < all.size(); ++j)
      for (int m = 0; m < nm; ++m) packed[j * nm + m] = (*X)(all[j], m);
    for (int r = 0; r < size; ++r) {
      vcounts[r] = counts[r] * nm;
      vdispls[r] = displs[r] * nm;
    }
  }
  std::vector<double> mine(static_cast<size_t>(count) * nm);
  MPI_Scatterv(packed.data(), vcounts.data(), vdispls.data(), MPI_DOUBLE, mine.data(), count * nm, MPI_DOUBLE, 0,
               PETSC_COMM_WORLD);
  std::vector<double>().swap(packed);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Xl(mine.data(), count,
                                                                                                       nm);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(kDofsPerNode * nodes.size(), nm);
  for (size_t j = 0; j < nodes.size(); ++j)
    for (int i = 0; i < kDofsPerNode; ++i)
      for (RowMajorT::InnerIterator it(Tr, kDofsPerNode * nodes[j] + i); it; ++it) {
        const int at = static_cast<int>(std::lower_bound(needed.begin(), needed.end(), it.col()) - needed.begin());
        rows.row(kDofsPerNode * j + i) += it.value() * Xl.row(at);
      }
  const std::vector<double> part = sums(rows, node_row, q_node, first, last);
  int len = static_cast<int>(part.size()), len0 = len;
  MPI_Bcast(&len0, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  FMBD_CHECK(len == len0, "element sums of ", len, " values on rank ", rank, ", ", len0, " on rank 0");
  std::vector<double> total(rank == 0 ? len : 0);
  MPI_Reduce(part.data(), total.data(), len, MPI_DOUBLE, MPI_SUM, 0, PETSC_COMM_WORLD);
  return total;
}

}  // namespace

std::vector<double> broadcast_element_sums_job(const Model& model, const SparseMatrix& T, const Eigen::MatrixXd& X,
                                               int q_node, const ElementSums& sums) {
  FMBD_CHECK(X.rows() == T.cols());
  int header[5] = {kElementSums, static_cast<int>(X.cols()), q_node, 0, 0};
  bcast(header, 5, MPI_INT);
  return element_sums(model, T, &X, header[1], q_node, sums);
}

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

void serve_eigen_jobs(const std::function<const Model&()>& model, MassFormulation form, const ElementSums& sums) {
  SparseMatrix T;  // the last solve's
  for (;;) {
    int header[5];
    bcast(header, 5, MPI_INT);
    if (header[0] == kNoMoreJobs) return;
    if (header[0] == kElementSums) {
      element_sums(model(), T, nullptr, header[1], header[2], sums);
      continue;
    }
    const int rows = header[1], cols = header[2], nnz = header[3];
    std::vector<int> outer(cols + 1), inner(nnz);
    std::vector<double> values(nnz);
    bcast(outer.data(), cols + 1, MPI_INT);
    bcast(inner.data(), nnz, MPI_INT);
    bcast(values.data(), nnz, MPI_DOUBLE);
    T = Eigen::Map<const SparseMatrix>(rows, cols, nnz, outer.data(), inner.data(), values.data());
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
    solve_eigen_slepc(model(), form, T, extra, req);
  }
}

}  // namespace fmbd::fem
