#pragma once
// How the ranks of a distributed genmodes run meet in solve_eigen_slepc.
// Rank 0 runs the whole program (spec, model, every mode set, modal
// integrals, files); the other ranks only join the eigen solves. Before each
// solve rank 0 broadcasts what the solve needs beyond the model, which every
// rank builds from the same spec: the elimination map T, the extra masses
// and the request. After a solve it may ask for element sums over the modes
// it kept (the modal integrals: each rank sums its own element items and
// rank 0 adds the parts, MPI_Reduce). At the end it broadcasts that there are
// no more. For the geometric-stiffness load cases it asks for mass products
// of linear fields, a distributed static factor and the K_G projections.
// For the Ritz bases of Craig-Bampton and residual-flexibility sets
// (modes/basis_operators.hpp) it asks for static factors of their reductions,
// products with the full K and M_aug, and element sums and K_G projections of
// full-DOF shapes (the identity map in place of T).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/eigensolver.hpp"
#include "fem/linear_field.hpp"
#include "fem/static_solver.hpp"

namespace fmbd::fem {

/// Rank 0: announces a solve, then calls solve_eigen_slepc itself. Collective.
void broadcast_eigen_job(const SparseMatrix& T, const std::vector<PointMass>& extra_masses, const EigenRequest& req);
/// A rank's share of element sums: the items [first, last) (fem::visit_elements'
/// order), the rows of the modes over every node of those items (node n's six
/// DOFs at rows node_row[n]..), `q_node` the set's inboard node. Returns the
/// values to add across the ranks (the same count on every rank).
using ElementSums = std::function<std::vector<double>(const Eigen::MatrixXd& rows, const std::vector<int>& node_row,
                                                      int q_node, int first, int last)>;

/// Rank 0, after a solve: the sums over every rank of `sums` for the modes
/// T X (X: n_r x NM reduced coordinates, T the last solve's). Each rank gets
/// only the rows of X its items touch (MPI_Gatherv of their indices,
/// MPI_Scatterv of the rows). Collective; returns the total on rank 0.
std::vector<double> broadcast_element_sums_job(const Model& model, const SparseMatrix& T, const Eigen::MatrixXd& X,
                                               int q_node, const ElementSums& sums);

/// The same for full-DOF shapes Phi (num_dofs x NM; the map T = I on every
/// rank): the modal integrals of a Ritz basis.
std::vector<double> broadcast_full_element_sums_job(const Model& model, const Eigen::MatrixXd& Phi, int q_node,
                                                    const ElementSums& sums);

/// Rank 0, for the geometric-stiffness load cases (modes/geometric_stiffness_cases.hpp):
/// M d_f of each linear field about x_q (fem/linear_field.hpp), each rank
/// summing its own element items, added on rank 0 (num_dofs x fields).
Eigen::MatrixXd broadcast_mass_fields_job(const Model& model, MassFormulation form, const Vec3& x_q,
                                          const std::vector<LinearField>& fields);
/// Rank 0: K_r + sigma M_r of the reduction T assembled and factorised across
/// the ranks (fem/slepc/static_solve.hpp); the other ranks serve its solver's
/// calls until rank 0 destroys it. T becomes the other ranks' map for the
/// element sums that follow.
StaticFactor broadcast_static_factor_job(const Model& model, MassFormulation form, const SparseMatrix& T,
                                         double sigma);
/// Rank 0, after a static factor job with the same T: Phi^T K_G(T u_c) Phi
/// (NM x NM, not symmetrised) for the modes Phi = T X and each column u_c of
/// U (reduced), each rank projecting the K_G of its own elements
/// (fem::geometric_stiffness_projection_sums), added on rank 0.
std::vector<Eigen::MatrixXd> broadcast_geometric_projection_job(const Model& model, const SparseMatrix& T,
                                                                const Eigen::MatrixXd& X, const Eigen::MatrixXd& U);

/// The same for full-DOF shapes Phi and full-DOF displacements U (columns
/// T u_c): the geometric stiffness of a Ritz basis.
std::vector<Eigen::MatrixXd> broadcast_full_geometric_projection_job(const Model& model, const Eigen::MatrixXd& Phi,
                                                                     const Eigen::MatrixXd& U);
/// Rank 0: K and M + extra masses over every DOF assembled across the ranks
/// (fem/slepc/static_solve.hpp full_products_distributed); the other ranks
/// serve the products until rank 0 destroys them.
std::unique_ptr<MatrixProducts> broadcast_full_products_job(const Model& model, MassFormulation form,
                                                            const std::vector<PointMass>& extra_masses);

/// Rank 0: no more solves. Collective.
void broadcast_no_more_jobs();
/// Ranks > 0: joins each solve rank 0 announces until it says no more.
/// `model` is called at the first solve (so a run whose files are all up to
/// date reads no mesh).
/// `sums` serves the element-sum jobs.
void serve_eigen_jobs(const std::function<const Model&()>& model, MassFormulation form, const ElementSums& sums);

}  // namespace fmbd::fem
