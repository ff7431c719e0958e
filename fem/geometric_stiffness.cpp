// Element geometric stiffness of beams and flat shells and its assembly; the
// math and what is neglected are in fem/geometric_stiffness.hpp.
#include "fem/geometric_stiffness.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "core/errors.hpp"
#include "fem/element_scatter.hpp"
#include "fem/line_element.hpp"
#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {
namespace {

using detail::scatter;
using detail::Triplets;

// 3-point Gauss-Legendre on [0, 1]: exact for the quartic B^T B of a beam.
constexpr double kGauss3x[3] = {0.11270166537925831148, 0.5, 0.88729833462074168852};
constexpr double kGauss3w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};

Eigen::VectorXd element_dofs(const Eigen::VectorXd& u, const int* nodes, int n) {
  Eigen::VectorXd d(kDofsPerNode * n);
  for (int a = 0; a < n; ++a)
    d.segment<kDofsPerNode>(kDofsPerNode * a) = u.segment<kDofsPerNode>(kDofsPerNode * nodes[a]);
  return d;
}

// In-plane gradients (rows d/de1, d/de2) of the translation shape functions
// at a quadrature point: bilinear (quadrilateral) or linear (triangle).
Eigen::MatrixXd shape_gradients(const shell::ShellFrame& f, double xi, double eta) {
  if (f.n == 4) {
    const Eigen::Matrix<double, 2, 4> dN = shell::quad_shape_derivatives(xi, eta);
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    for (int i = 0; i < 4; ++i) J += dN.col(i) * f.p[i].transpose();
    return J.inverse() * dN;
  }
  Eigen::MatrixXd G(2, 3);
  for (int i = 0; i < 3; ++i) {
    const shell::Vec2& pj = f.p[(i + 1) % 3];
    const shell::Vec2& pk = f.p[(i + 2) % 3];
    G.col(i) = shell::Vec2(pj.y() - pk.y(), pk.x() - pj.x()) / (2.0 * f.area);
  }
  return G;
}

std::vector<Eigen::Vector3d> membrane_resultants(const shell::ShellFrame& f, const Material& mat, double thickness,
                                                 const Eigen::VectorXd& d_e, const ShellQuadrature& q) {
  const Eigen::VectorXd d_local = shell::local_from_model(f) * d_e;
  const std::vector<Eigen::Vector3d> strains = f.n == 4
                                                   ? shell::mitc4_membrane_strains(f, mat, thickness, d_local, q.points)
                                                   : shell::tri3_membrane_strains(f, d_local, q.points);
  const Eigen::Matrix3d C = shell::plane_stress(mat) * thickness;
  std::vector<Eigen::Vector3d> out;
  out.reserve(strains.size());
  for (const auto& e : strains) out.push_back(C * e);
  return out;
}

}  // namespace

double beam_axial_force(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec,
                        const Eigen::Matrix<double, 12, 1>& d_e) {
  const Vec3 ex = beam_axes(x1, x2, sec.orientation).row(0).transpose();
  const double L = (x2 - x1).norm();
  return mat.E * sec.A * ex.dot(d_e.segment<3>(6) - d_e.segment<3>(0)) / L;
}

Mat12 beam_geometric_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec, double N) {
  const double L = (x2 - x1).norm();
  Mat12 K = Mat12::Zero();
  for (int g = 0; g < 3; ++g) {
    const Eigen::Matrix<double, 3, 12> B = beam_translation_shape_derivative(x1, x2, mat, sec, kGauss3x[g]);
    K += (kGauss3w[g] * L) * B.transpose() * B;
  }
  return N * 0.5 * (K + K.transpose());
}

namespace {

// A shell's K_G acts on the translations only: G(a, b) on each of x, y, z of
// nodes a and b ([6 n, 6 n] from G [n, n]).
Eigen::MatrixXd on_translations(const Eigen::MatrixXd& G) {
  const int n = static_cast<int>(G.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(kDofsPerNode * n, kDofsPerNode * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int i = 0; i < 3; ++i) K(kDofsPerNode * a + i, kDofsPerNode * b + i) = G(a, b);
  return K;
}

// 9-node: resultants from the MITC9 membrane strains in each point's tangent
// frame; K_G with the shape gradients in that frame.
std::vector<Eigen::Vector3d> membrane_resultants9(const std::vector<Vec3>& x, const Material& mat, double thickness,
                                                  const Eigen::VectorXd& d_e, const ShellQuadrature& q) {
  const Eigen::Matrix3d C = shell::plane_stress(mat) * thickness;
  std::vector<Eigen::Vector3d> out;
  for (const auto& e : shell::mitc9_membrane_strains(x, d_e, q.points)) out.push_back(C * e);
  return out;
}

Eigen::MatrixXd shell_geometric_stiffness9(const std::vector<Vec3>& x, const Material& mat, double thickness,
                                           const Eigen::VectorXd& d_e) {
  const ShellQuadrature q = shell_mass_quadrature(x);
  const std::vector<Eigen::Vector3d> Nab = membrane_resultants9(x, mat, thickness, d_e, q);
  Eigen::Matrix<double, 9, 9> G = Eigen::Matrix<double, 9, 9>::Zero();
  for (std::size_t k = 0; k < q.weights.size(); ++k) {
    const shell::SurfacePoint p = shell::quad9_surface_point(x, q.points[k][0], q.points[k][1]);
    // d/de_a = (g^r . e_a) d/dr + (g^s . e_a) d/ds, g^i the surface's contravariant vectors.
    Mat3 M;
    M << p.g_r, p.g_s, p.R.row(2).transpose();
    const Mat3 Q = p.R * M.inverse().transpose();
    const Eigen::Matrix<double, 2, 9> dN =
        Q.topLeftCorner<2, 2>() * shell::quad9_shape_derivatives(q.points[k][0], q.points[k][1]);
    Eigen::Matrix2d S;
    S << Nab[k](0), Nab[k](2), Nab[k](2), Nab[k](1);
    G += q.weights[k] * dN.transpose() * S * dN;
  }
  const Eigen::MatrixXd K = on_translations(G);
  return 0.5 * (K + K.transpose());
}

}  // namespace

std::vector<Eigen::Vector3d> shell_membrane_resultants(const std::vector<Vec3>& x, const Material& mat,
                                                       double thickness, const Eigen::VectorXd& d_e, long tag) {
  shell::check_shell_material(mat, thickness, tag);
  if (x.size() == 9) {
    shell::check_quad9(x, tag);
    FMBD_CHECK(d_e.size() == kDofsPerNode * 9);
    return membrane_resultants9(x, mat, thickness, d_e, shell_mass_quadrature(x));
  }
  const shell::ShellFrame f = shell::shell_frame(x, tag);
  FMBD_CHECK(d_e.size() == kDofsPerNode * f.n);
  return membrane_resultants(f, mat, thickness, d_e, shell_mass_quadrature(x));
}

Eigen::MatrixXd shell_geometric_stiffness(const std::vector<Vec3>& x, const Material& mat, double thickness,
                                          const Eigen::VectorXd& d_e, long tag) {
  shell::check_shell_material(mat, thickness, tag);
  if (x.size() == 9) {
    shell::check_quad9(x, tag);
    FMBD_CHECK(d_e.size() == kDofsPerNode * 9);
    return shell_geometric_stiffness9(x, mat, thickness, d_e);
  }
  const shell::ShellFrame f = shell::shell_frame(x, tag);
  FMBD_CHECK(d_e.size() == kDofsPerNode * f.n);
  const ShellQuadrature q = shell_mass_quadrature(x);
  const std::vector<Eigen::Vector3d> Nab = membrane_resultants(f, mat, thickness, d_e, q);
  // G(a, b) = int grad N_a^T [N] grad N_b dA, the same for each translation
  // component.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(f.n, f.n);
  for (std::size_t k = 0; k < q.weights.size(); ++k) {
    const Eigen::MatrixXd dN = shape_gradients(f, q.points[k][0], q.points[k][1]);
    Eigen::Matrix2d S;
    S << Nab[k](0), Nab[k](2), Nab[k](2), Nab[k](1);
    G += q.weights[k] * dN.transpose() * S * dN;
  }
  // On the translations of the projected points (element axes), then to the
  // nodes' DOFs through the rigid offsets: K = A^T K_local A.
  const Eigen::MatrixXd A = shell::local_from_model(f);
  Eigen::MatrixXd K = A.transpose() * on_translations(G) * A;
  return 0.5 * (K + K.transpose());
}

namespace {

// Calls visit(nodes, num_nodes, K_G) for each element item in [first, last)
// (fem::visit_elements' order: beams and rods, shells; concentrated masses
// carry no stress), the element's prestress DOFs from dofs(nodes, num_nodes).
// Shared by the serial assembly and a rank's share of the projections.
template <class Dofs, class Visit>
void visit_geometric_stiffness(const Model& model, int first, int last, Dofs&& dofs, Visit&& visit) {
  detail::for_each_element(
      model, first, last, "geometric stiffness of ",
      [&](const BeamElement& e, const ElementSet& set, const Vec3& x1, const Vec3& x2) {
        const Eigen::Matrix<double, 12, 1> d = dofs(e.nodes.data(), 2);
        const double N = line_element_axial_force(x1, x2, set, d);
        visit(e.nodes.data(), 2, Eigen::MatrixXd(line_element_geometric_stiffness(x1, x2, set, N)));
      },
      [&](int, const ShellElement& e, const ElementSet& set, const std::vector<Vec3>& xs) {
        visit(e.nodes.data(), e.num_nodes,
              shell_geometric_stiffness(xs, set.material, set.shell.thickness, dofs(e.nodes.data(), e.num_nodes), e.tag));
      });
}

}  // namespace

SparseMatrix assemble_geometric_stiffness(const Model& model, const Eigen::VectorXd& u) {
  FMBD_CHECK(u.size() == model.num_dofs(), "displacement has ", u.size(), " entries, the model ", model.num_dofs());
  Triplets t;
  t.reserve(model.beams.size() * 144 + model.shells.size() * 144);
  visit_geometric_stiffness(
      model, 0, num_element_items(model), [&](const int* nodes, int n) { return element_dofs(u, nodes, n); },
      [&](const int* nodes, int n, const Eigen::MatrixXd& KG) { scatter(t, KG, nodes, n); });
  SparseMatrix K(model.num_dofs(), model.num_dofs());
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  return K;
}

std::vector<double> geometric_stiffness_projection_sums(const Model& model, const Eigen::MatrixXd& rows,
                                                        const std::vector<int>& node_row, int nm, int first,
                                                        int last) {
  const int nc = static_cast<int>(rows.cols()) - nm;
  FMBD_CHECK(nc >= 0, rows.cols(), " columns for ", nm, " modes");
  std::vector<Eigen::MatrixXd> sums(nc, Eigen::MatrixXd::Zero(nm, nm));
  Eigen::MatrixXd Xe;  // the element's rows: modes, then the load-case solutions
  auto gather = [&](const int* nodes, int n) {
    Xe.resize(kDofsPerNode * n, rows.cols());
    for (int a = 0; a < n; ++a) Xe.middleRows(kDofsPerNode * a, kDofsPerNode) = rows.middleRows(node_row[nodes[a]], kDofsPerNode);
  };
  for (int c = 0; c < nc; ++c)
    visit_geometric_stiffness(
        model, first, last,
        [&](const int* nodes, int n) -> Eigen::VectorXd {
          gather(nodes, n);
          return Xe.col(nm + c);
        },
        [&](const int*, int, const Eigen::MatrixXd& KG) {
          const auto Phi_e = Xe.leftCols(nm);
          sums[c].noalias() += Phi_e.transpose() * (KG * Phi_e);
        });
  std::vector<double> out;
  out.reserve(static_cast<size_t>(nc) * nm * nm);
  for (const auto& S : sums) out.insert(out.end(), S.data(), S.data() + S.size());
  return out;
}

}  // namespace fmbd::fem
