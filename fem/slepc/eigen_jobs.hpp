#pragma once
// How the ranks of a distributed genmodes run meet in solve_eigen_slepc.
// Rank 0 runs the whole program (spec, model, every mode set, modal
// integrals, files); the other ranks only join the eigen solves. Before each
// solve rank 0 broadcasts what the solve needs beyond the model, which every
// rank builds from the same spec: the elimination map T, the extra masses
// and the request. At the end it broadcasts that there are no more.
#include <functional>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/eigensolver.hpp"

namespace fmbd::fem {

/// Rank 0: announces a solve, then calls solve_eigen_slepc itself. Collective.
void broadcast_eigen_job(const SparseMatrix& T, const std::vector<PointMass>& extra_masses, const EigenRequest& req);
/// Rank 0: no more solves. Collective.
void broadcast_no_more_jobs();
/// Ranks > 0: joins each solve rank 0 announces until it says no more.
/// `model` is called at the first solve (so a run whose files are all up to
/// date reads no mesh).
void serve_eigen_jobs(const std::function<const Model&()>& model, MassFormulation form);

}  // namespace fmbd::fem
