#include "fem/slepc/eigen_jobs.hpp"

#include <petscsys.h>

#include <algorithm>

#include "core/errors.hpp"
#include "fem/slepc/petsc_check.hpp"

#include "fem/geometric_stiffness.hpp"
#include "fem/slepc/slepc_eigensolver.hpp"
#include "fem/slepc/static_solve.hpp"

namespace fmbd::fem {
namespace {

using detail::world_rank;
using detail::world_size;

enum Job : int { kNoMoreJobs = 0, kSolve = 1, kElementSums = 2, kMassFields = 3, kStaticFactor = 4, kFullProducts = 5 };
// What an element-sum job sums (header[3]).
enum SumKind : int { kIntegrals = 0, kGeometricProjection = 1 };
// The map of an element-sum job's modes (header[5]): the last solve's or
// static factor's T, or the identity (full-DOF shapes: Ritz bases).
enum SumMap : int { kLastMap = 0, kIdentityMap = 1 };
constexpr int kHeader = 6;  // ints in a job's header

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

// This rank's share of the element items (the partition of every job).
std::pair<int, int> my_items(const Model& model) {
  const long items = num_element_items(model);
  const int rank = world_rank(), size = world_size();
  return {static_cast<int>(items * rank / size), static_cast<int>(items * (rank + 1) / size)};
}

// T to every rank (rank 0's; the others' is replaced).
void bcast_sparse(SparseMatrix& T) {
  int dims[3] = {static_cast<int>(T.rows()), static_cast<int>(T.cols()), static_cast<int>(T.nonZeros())};
  bcast(dims, 3, MPI_INT);
  if (world_rank() == 0) {
    FMBD_CHECK(T.isCompressed());
    bcast(T.outerIndexPtr(), dims[1] + 1, MPI_INT);
    bcast(T.innerIndexPtr(), dims[2], MPI_INT);
    bcast(T.valuePtr(), dims[2], MPI_DOUBLE);
    return;
  }
  std::vector<int> outer(dims[1] + 1), inner(dims[2]);
  std::vector<double> values(dims[2]);
  bcast(outer.data(), dims[1] + 1, MPI_INT);
  bcast(inner.data(), dims[2], MPI_INT);
  bcast(values.data(), dims[2], MPI_DOUBLE);
  T = Eigen::Map<const SparseMatrix>(dims[0], dims[1], dims[2], outer.data(), inner.data(), values.data());
}

// Extra (augmentation) masses to every rank (rank 0's; the others' replaced).
void bcast_point_masses(std::vector<PointMass>& masses) {
  int n = static_cast<int>(masses.size());
  bcast(&n, 1, MPI_INT);
  masses.resize(n);
  for (PointMass& pm : masses) {
    bcast(&pm.node, 1, MPI_INT);
    bcast(pm.M.data(), 36, MPI_DOUBLE);
  }
}

// Every rank's part of a mass-fields job: M_e d_f over its items, added on rank 0.
Eigen::MatrixXd mass_fields(const Model& model, MassFormulation form, Vec3 x_q, std::vector<LinearField> fields) {
  int nf = static_cast<int>(fields.size());
  bcast(&nf, 1, MPI_INT);
  fields.resize(nf);
  bcast(x_q.data(), 3, MPI_DOUBLE);
  for (LinearField& f : fields) {
    bcast(f.b0.data(), 3, MPI_DOUBLE);
    bcast(f.G.data(), 9, MPI_DOUBLE);
  }
  const auto [first, last] = my_items(model);
  const Eigen::MatrixXd part = element_mass_times_fields(model, form, x_q, fields, first, last);
  Eigen::MatrixXd total = world_rank() == 0 ? Eigen::MatrixXd(part.rows(), part.cols()) : Eigen::MatrixXd();
  MPI_Reduce(part.data(), total.data(), static_cast<int>(part.size()), MPI_DOUBLE, MPI_SUM, 0, PETSC_COMM_WORLD);
  return total;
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
  FMBD_CHECK(T.rows() == model.num_dofs(), "element sums: no elimination map on rank ", rank);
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
  int header[kHeader] = {kElementSums, static_cast<int>(X.cols()), q_node, kIntegrals, 0, kLastMap};
  bcast(header, kHeader, MPI_INT);
  return element_sums(model, T, &X, header[1], q_node, sums);
}

std::vector<double> broadcast_full_element_sums_job(const Model& model, const Eigen::MatrixXd& Phi, int q_node,
                                                    const ElementSums& sums) {
  FMBD_CHECK(Phi.rows() == model.num_dofs());
  int header[kHeader] = {kElementSums, static_cast<int>(Phi.cols()), q_node, kIntegrals, 0, kIdentityMap};
  bcast(header, kHeader, MPI_INT);
  return element_sums(model, identity_map(model), &Phi, header[1], q_node, sums);
}

Eigen::MatrixXd broadcast_mass_fields_job(const Model& model, MassFormulation form, const Vec3& x_q,
                                          const std::vector<LinearField>& fields) {
  int header[kHeader] = {kMassFields, 0, 0, 0, 0, 0};
  bcast(header, kHeader, MPI_INT);
  return mass_fields(model, form, x_q, fields);
}

StaticFactor broadcast_static_factor_job(const Model& model, MassFormulation form, const SparseMatrix& T,
                                         double sigma) {
  int header[kHeader] = {kStaticFactor, 0, 0, 0, 0, 0};
  bcast(header, kHeader, MPI_INT);
  SparseMatrix Tc = T;
  Tc.makeCompressed();
  bcast_sparse(Tc);
  bcast(&sigma, 1, MPI_DOUBLE);
  return factor_static_distributed(model, form, T, sigma);
}

namespace {

// Phi^T K_G(u_c) Phi for the modes T X and the displacements T U (T: the
// map `map` names on the other ranks).
std::vector<Eigen::MatrixXd> geometric_projection(const Model& model, const SparseMatrix& T, SumMap map,
                                                  const Eigen::MatrixXd& X, const Eigen::MatrixXd& U) {
  FMBD_CHECK(X.rows() == T.cols() && U.rows() == T.cols());
  const int nm = static_cast<int>(X.cols()), nc = static_cast<int>(U.cols());
  Eigen::MatrixXd XU(X.rows(), nm + nc);
  XU << X, U;
  int header[kHeader] = {kElementSums, nm + nc, 0, kGeometricProjection, nm, map};
  bcast(header, kHeader, MPI_INT);
  const std::vector<double> v = element_sums(
      model, T, &XU, nm + nc, 0,
      [&](const Eigen::MatrixXd& rows, const std::vector<int>& node_row, int, int first, int last) {
        return geometric_stiffness_projection_sums(model, rows, node_row, nm, first, last);
      });
  std::vector<Eigen::MatrixXd> out;
  for (int c = 0; c < nc; ++c) out.push_back(Eigen::Map<const Eigen::MatrixXd>(v.data() + static_cast<size_t>(c) * nm * nm, nm, nm));
  return out;
}

}  // namespace

std::vector<Eigen::MatrixXd> broadcast_geometric_projection_job(const Model& model, const SparseMatrix& T,
                                                                const Eigen::MatrixXd& X, const Eigen::MatrixXd& U) {
  return geometric_projection(model, T, kLastMap, X, U);
}

std::vector<Eigen::MatrixXd> broadcast_full_geometric_projection_job(const Model& model, const Eigen::MatrixXd& Phi,
                                                                     const Eigen::MatrixXd& U) {
  return geometric_projection(model, identity_map(model), kIdentityMap, Phi, U);
}

std::unique_ptr<MatrixProducts> broadcast_full_products_job(const Model& model, MassFormulation form,
                                                            const std::vector<PointMass>& extra_masses) {
  int header[kHeader] = {kFullProducts, 0, 0, 0, 0, 0};
  bcast(header, kHeader, MPI_INT);
  std::vector<PointMass> extra = extra_masses;
  bcast_point_masses(extra);
  return full_products_distributed(model, form, extra);
}

void broadcast_eigen_job(const SparseMatrix& T, const std::vector<PointMass>& extra_masses, const EigenRequest& req) {
  int header[kHeader] = {kSolve, static_cast<int>(T.rows()), static_cast<int>(T.cols()), static_cast<int>(T.nonZeros()),
                   static_cast<int>(extra_masses.size()), 0};
  bcast(header, kHeader, MPI_INT);
  FMBD_CHECK(T.isCompressed());
  bcast(const_cast<int*>(T.outerIndexPtr()), header[2] + 1, MPI_INT);
  bcast(const_cast<int*>(T.innerIndexPtr()), header[3], MPI_INT);
  bcast(const_cast<double*>(T.valuePtr()), header[3], MPI_DOUBLE);
  std::vector<PointMass> extra = extra_masses;
  bcast_point_masses(extra);
  double v[5] = {req.cutoff_hz, req.shift, req.tolerance, req.rigid_tolerance, 0};
  int k[3] = {req.num_modes, req.expected_rigid, req.max_iterations};
  bcast(v, 5, MPI_DOUBLE);
  bcast(k, 3, MPI_INT);
}

void broadcast_no_more_jobs() {
  int header[kHeader] = {kNoMoreJobs, 0, 0, 0, 0, 0};
  bcast(header, kHeader, MPI_INT);
}

void serve_eigen_jobs(const std::function<const Model&()>& model, MassFormulation form, const ElementSums& sums) {
  SparseMatrix T;  // the last solve's
  SparseMatrix identity;  // full-DOF shapes' map, formed at their first job
  auto map_of = [&](const int* header) -> const SparseMatrix& {
    if (header[5] != kIdentityMap) return T;
    if (identity.rows() == 0) identity = identity_map(model());
    return identity;
  };
  for (;;) {
    int header[kHeader];
    bcast(header, kHeader, MPI_INT);
    if (header[0] == kNoMoreJobs) return;
    if (header[0] == kElementSums) {
      if (header[3] == kIntegrals) {
        element_sums(model(), map_of(header), nullptr, header[1], header[2], sums);
      } else {
        const int nm = header[4];
        element_sums(model(), map_of(header), nullptr, header[1], header[2],
                     [&](const Eigen::MatrixXd& rows, const std::vector<int>& node_row, int, int first, int last) {
                       return geometric_stiffness_projection_sums(model(), rows, node_row, nm, first, last);
                     });
      }
      continue;
    }
    if (header[0] == kMassFields) {
      mass_fields(model(), form, Vec3::Zero(), {});
      continue;
    }
    if (header[0] == kFullProducts) {
      std::vector<PointMass> extra;
      bcast_point_masses(extra);
      serve_full_products(model(), form, extra);
      continue;
    }
    if (header[0] == kStaticFactor) {
      bcast_sparse(T);  // the load cases' reduction, also for the projection that follows
      double sigma = 0;
      bcast(&sigma, 1, MPI_DOUBLE);
      serve_static_solve(model(), form, T, sigma);
      continue;
    }
    const int rows = header[1], cols = header[2], nnz = header[3];
    std::vector<int> outer(cols + 1), inner(nnz);
    std::vector<double> values(nnz);
    bcast(outer.data(), cols + 1, MPI_INT);
    bcast(inner.data(), nnz, MPI_INT);
    bcast(values.data(), nnz, MPI_DOUBLE);
    T = Eigen::Map<const SparseMatrix>(rows, cols, nnz, outer.data(), inner.data(), values.data());
    std::vector<PointMass> extra;
    bcast_point_masses(extra);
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
