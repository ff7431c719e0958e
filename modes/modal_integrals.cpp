#include "modes/modal_integrals.hpp"

#include <Eigen/Geometry>

#include "fem/beam_element.hpp"
#include "fem/check.hpp"
#include "fem/constraints.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::modes {
namespace {

// Mass points of the translational field: position from q, mass, and the
// field of every mode there (3 x NM).
struct MassPoints {
  std::vector<Vec3> rho;
  std::vector<double> w;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> u;
  void add(const Vec3& r, double m, Eigen::Matrix<double, 3, Eigen::Dynamic> field) {
    rho.push_back(r);
    w.push_back(m);
    u.push_back(std::move(field));
  }
};

Eigen::MatrixXd element_dofs(const Eigen::MatrixXd& Phi, const int* nodes, int n) {
  Eigen::MatrixXd d(6 * n, Phi.cols());
  for (int a = 0; a < n; ++a) d.middleRows(6 * a, 6) = Phi.middleRows(6 * nodes[a], 6);
  return d;
}

Vec3 centre_offset(const fem::Mat6& M) {
  // M = [m U, -m[c]x; m[c]x, ...] (fem::point_mass_matrix).
  const double m = M(0, 0);
  const Mat3 C = M.block<3, 3>(3, 0) / m;
  return Vec3(C(2, 1), C(0, 2), C(1, 0));
}

MassPoints mass_points(const fem::Model& model, fem::MassFormulation form, const Eigen::MatrixXd& Phi,
                       const Vec3& xq) {
  MassPoints pts;
  // 4-point Gauss-Legendre on [0, 1]: exact for the degree-7 integrands
  // (position x cubic x cubic) of a two-node beam.
  static const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
  static const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
  for (const auto& e : model.beams) {
    const auto& set = model.sets[e.set];
    const Vec3& x1 = model.nodes[e.nodes[0]];
    const Vec3& x2 = model.nodes[e.nodes[1]];
    const double mass = set.material.rho * set.beam.A * (x2 - x1).norm();
    const Eigen::MatrixXd d = element_dofs(Phi, e.nodes.data(), 2);
    if (form == fem::MassFormulation::Lumped) {
      pts.add(x1 - xq, 0.5 * mass, Phi.middleRows(6 * e.nodes[0], 3));
      pts.add(x2 - xq, 0.5 * mass, Phi.middleRows(6 * e.nodes[1], 3));
      continue;
    }
    for (int g = 0; g < 4; ++g) {
      const auto N = fem::beam_translation_shape(x1, x2, set.material, set.beam, gx[g]);
      pts.add(x1 + gx[g] * (x2 - x1) - xq, mass * gw[g], N * d);
    }
  }
  std::vector<Vec3> xs;
  for (const auto& e : model.shells) {
    const auto& set = model.sets[e.set];
    xs.clear();
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    const double rho_t = set.material.rho * set.shell.thickness;
    if (form == fem::MassFormulation::Lumped) {
      const fem::ShellQuadrature q = fem::shell_mass_quadrature(xs);
      double area = 0;
      for (double w : q.weights) area += w;
      for (int a = 0; a < e.num_nodes; ++a)
        pts.add(xs[a] - xq, rho_t * area / e.num_nodes, Phi.middleRows(6 * e.nodes[a], 3));
      continue;
    }
    const Eigen::MatrixXd d = element_dofs(Phi, e.nodes.data(), e.num_nodes);
    const fem::ShellQuadrature q = fem::shell_mass_quadrature(xs);
    for (size_t g = 0; g < q.weights.size(); ++g) {
      const Eigen::MatrixXd N = fem::shell_translation_shape(xs, q.points[g][0], q.points[g][1]);
      // Position by the same bilinear/linear interpolation of the node coordinates.
      Eigen::MatrixXd X(6 * e.num_nodes, 1);
      X.setZero();
      for (int a = 0; a < e.num_nodes; ++a) X.block<3, 1>(6 * a, 0) = xs[a];
      const Vec3 x = N * X;
      pts.add(x - xq, rho_t * q.weights[g], N * d);
    }
  }
  for (const auto& pm : model.masses) {
    const Vec3 c = centre_offset(pm.M);
    // Translation of the centre: u + theta x c.
    Eigen::Matrix<double, 3, Eigen::Dynamic> u = Phi.middleRows(6 * pm.node, 3);
    const Eigen::MatrixXd th = Phi.middleRows(6 * pm.node + 3, 3);
    for (int i = 0; i < Phi.cols(); ++i) u.col(i) += Vec3(th.col(i)).cross(c);
    pts.add(model.nodes[pm.node] + c - xq, pm.M(0, 0), u);
  }
  return pts;
}

}  // namespace

void compute_modal_integrals(const fem::Model& model, const fem::SparseMatrix& K, const fem::SparseMatrix& M,
                             fem::MassFormulation form, const Eigen::MatrixXd& Phi, int q_node, ModalData& out) {
  FMBD_CHECK(Phi.rows() == model.num_dofs());
  const int nm = static_cast<int>(Phi.cols());
  const Vec3 xq = model.nodes[q_node];

  // Zeroth order from M.
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, xq);
  const Eigen::MatrixXd MR = M * R;
  const Eigen::MatrixXd G = R.transpose() * MR;  // 6x6 rigid mass about q
  out.mass = G(0, 0);
  const Mat3 S = G.block<3, 3>(0, 3);            // S = -[m r_qc]x
  const Vec3 s(S(1, 2), -S(0, 2), -S(1, 0));     // first moment m r_qc
  out.r_qc = s / out.mass;
  out.I_q = 0.5 * (G.block<3, 3>(3, 3) + G.block<3, 3>(3, 3).transpose());
  const Eigen::MatrixXd PhiMR = Phi.transpose() * MR;  // NM x 6
  out.alpha = PhiMR.leftCols(3);
  out.h = PhiMR.rightCols(3);
  const Eigen::MatrixXd MPhi = M * Phi;
  out.modal_mass = Phi.transpose() * MPhi;
  out.modal_mass = 0.5 * (out.modal_mass + out.modal_mass.transpose()).eval();
  out.modal_stiffness = Phi.transpose() * (K * Phi);
  out.modal_stiffness = 0.5 * (out.modal_stiffness + out.modal_stiffness.transpose()).eval();

  // First and second order by quadrature: stack sqrt(w)-weighted fields so
  // that every sum over points is one matrix product.
  const MassPoints pts = mass_points(model, form, Phi, xq);
  const int np = static_cast<int>(pts.w.size());
  std::array<Eigen::MatrixXd, 3> W;   // np x NM, component a of every mode
  std::array<Eigen::VectorXd, 3> Rw;  // np, component a of rho
  for (int a = 0; a < 3; ++a) {
    W[a].resize(np, nm);
    Rw[a].resize(np);
  }
  for (int p = 0; p < np; ++p) {
    const double sw = std::sqrt(pts.w[p]);
    for (int a = 0; a < 3; ++a) {
      W[a].row(p) = sw * pts.u[p].row(a);
      Rw[a](p) = sw * pts.rho[p](a);
    }
  }
  Eigen::MatrixXd A[3][3];  // A_ab(i,k) = sum w phi_i,a phi_k,b
  Eigen::RowVectorXd B[3][3];  // B_ab(i) = sum w rho_a phi_i,b
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      A[a][b] = W[a].transpose() * W[b];
      B[a][b] = Rw[a].transpose() * W[b];
    }
  out.M.assign(nm, Mat3::Zero());
  out.Y.assign(nm, std::vector<Vec3>(nm, Vec3::Zero()));
  out.P.assign(nm, std::vector<Mat3>(nm, Mat3::Zero()));
  for (int i = 0; i < nm; ++i) {
    const double tr = B[0][0](i) + B[1][1](i) + B[2][2](i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out.M[i](a, b) = (a == b ? tr : 0.0) - B[a][b](i);
    for (int k = 0; k < nm; ++k) {
      out.Y[i][k] = Vec3(A[1][2](i, k) - A[2][1](i, k), A[2][0](i, k) - A[0][2](i, k), A[0][1](i, k) - A[1][0](i, k));
      const double dot = A[0][0](i, k) + A[1][1](i, k) + A[2][2](i, k);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) out.P[i][k](a, b) = (a == b ? dot : 0.0) - A[a][b](i, k);
    }
  }
  out.first_includes_rotary = false;
  out.second_includes_rotary = false;
}

Interface interface_record(const fem::Model& model, const Eigen::MatrixXd& Phi, int node, int q_node,
                           const std::string& name, const std::string& role) {
  Interface f;
  f.name = name;
  f.role = role;
  f.node = model.node_tags[node];
  f.position = model.nodes[node] - model.nodes[q_node];
  f.phi = Phi.middleRows(6 * node, 3).transpose();
  f.phi_rot = Phi.middleRows(6 * node + 3, 3).transpose();
  return f;
}

Eigen::MatrixXd rigid_elastic_mass(const ModalData& d) {
  const int nm = d.num_modes();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6 + nm, 6 + nm);
  const Vec3 s = d.mass * d.r_qc;
  Mat3 Sx;
  Sx << 0, -s.z(), s.y(), s.z(), 0, -s.x(), -s.y(), s.x(), 0;
  G.block<3, 3>(0, 0) = d.mass * Mat3::Identity();
  G.block<3, 3>(0, 3) = -Sx;
  G.block<3, 3>(3, 0) = Sx;
  G.block<3, 3>(3, 3) = d.I_q;
  if (nm > 0) {
    G.block(6, 0, nm, 3) = d.alpha;
    G.block(0, 6, 3, nm) = d.alpha.transpose();
    G.block(6, 3, nm, 3) = d.h;
    G.block(3, 6, 3, nm) = d.h.transpose();
    G.block(6, 6, nm, nm) = d.modal_mass;
  }
  return G;
}

}  // namespace fmbd::modes
