#include "fem/constraints.hpp"

#include <Eigen/Dense>
#include <map>

#include "core/errors.hpp"
#include "core/so3.hpp"

namespace fmbd::fem {

using core::skew;
namespace {

// Orthonormal basis (columns) of the span of `dirs`; throws on zero vectors.
Eigen::MatrixXd span_basis(const std::vector<Vec3>& dirs, const std::string& where) {
  if (dirs.empty()) return Eigen::MatrixXd(3, 0);
  Eigen::MatrixXd A(3, dirs.size());
  for (size_t k = 0; k < dirs.size(); ++k) {
    if (!(dirs[k].norm() > 0) || !dirs[k].allFinite())
      throw InputError(msg(where, ": axis ", k + 1, " is zero or not finite (", dirs[k].transpose(), ")"));
    A.col(k) = dirs[k].normalized();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU);
  int rank = 0;
  for (int k = 0; k < svd.singularValues().size(); ++k)
    if (svd.singularValues()(k) > 1e-9) ++rank;
  return svd.matrixU().leftCols(rank);
}

std::string node_name(const Model& m, int node) {
  return msg("node id ", node < static_cast<int>(m.node_tags.size()) ? m.node_tags[node] : node + 1);
}

}  // namespace

NodeCondition NodeCondition::fixed(int node, std::string name) {
  return NodeCondition{node, std::move(name), {}, {}};
}
NodeCondition NodeCondition::pinned(int node, std::vector<Vec3> axes, std::string name) {
  return NodeCondition{node, std::move(name), {}, std::move(axes)};
}
NodeCondition NodeCondition::free(int node, std::string name) {
  return NodeCondition{node, std::move(name), {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()},
                       {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}};
}

Eigen::MatrixXd rigid_body_modes(const Model& model, const Vec3& o) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(model.num_dofs(), 6);
  for (int n = 0; n < model.num_nodes(); ++n) {
    R.block<3, 3>(6 * n, 0) = Mat3::Identity();
    R.block<3, 3>(6 * n, 3) = -skew(model.nodes[n] - o);  // w x r = -[r]x w
    R.block<3, 3>(6 * n + 3, 3) = Mat3::Identity();
  }
  return R;
}

Reduction build_reduction(const Model& model, const std::vector<NodeCondition>& conditions) {
  const int nn = model.num_nodes();
  const std::string src = model.source.empty() ? "model" : model.source;

  // 1. Rigid links: each dependent node follows one master (chains resolved).
  std::vector<int> link_of(nn, -1), parent(nn, -1);
  for (size_t l = 0; l < model.rigid_links.size(); ++l) {
    const RigidLink& link = model.rigid_links[l];
    const std::string lname = msg(src, ": rigid link '", link.name, "'");
    if (link.reference < 0 || link.reference >= nn) throw InputError(lname + " has no valid reference node");
    if (link.dependents.empty()) throw InputError(lname + " has an empty set of dependent nodes");
    for (int d : link.dependents) {
      if (d < 0 || d >= nn) throw InputError(msg(lname, " names a node that is not in the mesh"));
      if (d == link.reference)
        throw InputError(msg(lname, " contains its own reference node (", node_name(model, d),
                             ") among its dependents"));
      if (link_of[d] >= 0)
        throw InputError(msg(lname, ": ", node_name(model, d), " is already a dependent of rigid link '",
                             model.rigid_links[link_of[d]].name, "'; a node may follow one reference only"));
      link_of[d] = static_cast<int>(l);
      parent[d] = link.reference;
    }
  }
  std::vector<int> master(nn);
  for (int n = 0; n < nn; ++n) {
    int m = n, steps = 0;
    while (parent[m] >= 0) {
      m = parent[m];
      if (++steps > nn)
        throw InputError(msg(src, ": rigid links form a cycle through ", node_name(model, n)));
    }
    master[n] = m;
  }

  // 2. Free directions per independent node.
  std::vector<Eigen::MatrixXd> Bt(nn), Br(nn);
  std::vector<const NodeCondition*> cond_of(nn, nullptr);
  for (const auto& c : conditions) {
    const std::string where = msg(src, ": interface '", c.name, "'");
    if (c.node < 0 || c.node >= nn) throw InputError(where + " names a node that is not in the mesh");
    if (parent[c.node] >= 0)
      throw InputError(msg(where, ": ", node_name(model, c.node), " is a dependent node of rigid link '",
                           model.rigid_links[link_of[c.node]].name,
                           "'; put the boundary condition on the link's reference node"));
    if (cond_of[c.node])
      throw InputError(msg(where, ": ", node_name(model, c.node), " already has a boundary condition (interface '",
                           cond_of[c.node]->name, "')"));
    cond_of[c.node] = &c;
  }
  std::vector<Eigen::MatrixXd> unresisted(nn);  // 3 x k: axes no element resists
  for (const auto& u : unresisted_rotations(model)) {
    auto& U = unresisted[u.node];
    U.conservativeResize(3, U.cols() + 1);
    U.col(U.cols() - 1) = u.axis;
  }
  std::vector<int> first_col(nn, -1);
  std::vector<Eigen::MatrixXd> Br_cond(nn);  // the conditions' own, for the rigid-mode count
  Reduction red;
  int ncols = 0;
  for (int n = 0; n < nn; ++n) {
    if (parent[n] >= 0) continue;
    if (cond_of[n]) {
      const std::string where = msg(src, ": interface '", cond_of[n]->name, "'");
      Bt[n] = span_basis(cond_of[n]->free_translations, where + " free translation");
      Br[n] = span_basis(cond_of[n]->free_rotations, where + " free rotation");
    } else {
      Bt[n] = Eigen::Matrix3d::Identity();
      Br[n] = Eigen::Matrix3d::Identity();
    }
    Br_cond[n] = Br[n];
    if (unresisted[n].cols() > 0 && Br[n].cols() > 0) {
      // Keep the free rotations B c normal to every unresisted axis: c in null(U^T B).
      const Eigen::MatrixXd UB = unresisted[n].transpose() * Br[n];
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(UB, Eigen::ComputeFullV);
      int rank = 0;
      for (int k = 0; k < svd.singularValues().size(); ++k) rank += svd.singularValues()(k) > 1e-9;
      if (rank > 0) {
        Br[n] = Br[n] * svd.matrixV().rightCols(Br[n].cols() - rank);
        for (int k = 0; k < unresisted[n].cols(); ++k) red.eliminated_rotations.push_back({n, unresisted[n].col(k)});
      }
    }
    first_col[n] = ncols;
    ncols += static_cast<int>(Bt[n].cols() + Br[n].cols());
  }

  // 3. T: rows of node n from its master's columns (identity map for masters).
  red.num_reduced = ncols;
  red.reduced_to_full.assign(ncols, 0);
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(6 * nn * 4);
  for (int n = 0; n < nn; ++n) {
    const int m = master[n];
    const int nt = static_cast<int>(Bt[m].cols()), nr = static_cast<int>(Br[m].cols());
    const int c0 = first_col[m];
    // u_n = Bt a - [r]x Br b,  theta_n = Br b,  r = x_n - x_m
    Eigen::MatrixXd rows(6, nt + nr);
    rows.setZero();
    rows.block(0, 0, 3, nt) = Bt[m];
    rows.block(0, nt, 3, nr) = -skew(model.nodes[n] - model.nodes[m]) * Br[m];
    rows.block(3, nt, 3, nr) = Br[m];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < nt + nr; ++j)
        if (std::abs(rows(i, j)) > 0) trip.emplace_back(6 * n + i, c0 + j, rows(i, j));
    if (n == m)  // a master's column stands for the DOF of its largest component
      for (int j = 0; j < nt + nr; ++j) {
        Eigen::Index k;
        rows.col(j).cwiseAbs().maxCoeff(&k);
        red.reduced_to_full[c0 + j] = 6 * n + static_cast<int>(k);
      }
  }
  red.T.resize(model.num_dofs(), ncols);
  red.T.setFromTriplets(trip.begin(), trip.end());
  red.T.makeCompressed();

  // 4. Rigid motions the conditions leave free: 6 - rank of the constrained
  // components of (v, w) at the conditioned nodes. Rotations scaled by a
  // model length so that the rank test is unit-free.
  if (nn == 0) return red;
  Vec3 lo = model.nodes[0], hi = model.nodes[0];
  for (const auto& x : model.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double L = std::max((hi - lo).norm(), 1e-300);
  std::vector<Eigen::RowVectorXd> rows;
  for (const auto& c : conditions) {
    const int n = c.node;
    const Eigen::Matrix3d Pt = Eigen::Matrix3d::Identity() - Bt[n] * Bt[n].transpose();
    const Eigen::Matrix3d Pr = Eigen::Matrix3d::Identity() - Br_cond[n] * Br_cond[n].transpose();
    Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
    G.block<3, 3>(0, 0) = Pt;
    G.block<3, 3>(0, 3) = -Pt * skew((model.nodes[n] - centre) / L);  // columns (v, w L)
    G.block<3, 3>(3, 3) = Pr;
    for (int i = 0; i < 6; ++i) rows.push_back(G.row(i));
  }
  if (rows.empty()) {
    red.expected_rigid_modes = 6;
  } else {
    Eigen::MatrixXd C(rows.size(), 6);
    for (size_t i = 0; i < rows.size(); ++i) C.row(i) = rows[i];
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
    const double smax = svd.singularValues().maxCoeff();
    int rank = 0;
    for (int k = 0; k < svd.singularValues().size(); ++k)
      if (svd.singularValues()(k) > 1e-9 * std::max(smax, 1e-300)) ++rank;
    red.expected_rigid_modes = 6 - rank;
  }
  return red;
}

}  // namespace fmbd::fem
