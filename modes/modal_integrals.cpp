#include "modes/modal_integrals.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/rod_element.hpp"
#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"
#include "core/so3.hpp"

namespace fmbd::modes {

using core::skew;
namespace {

using Field = Eigen::Matrix<double, 3, Eigen::Dynamic>;  // 3 x NM, one column per mode

// Mass points of the translational field: position from q, mass, and the
// field of every mode there (3 x NM).
struct MassPoints {
  std::vector<Vec3> rho;
  std::vector<double> w;
  std::vector<Field> u;
  void add(const Vec3& r, double m, Field field) {
    rho.push_back(r);
    w.push_back(m);
    u.push_back(std::move(field));
  }
};

// Rotary points: inertia J about the element's own centre (body axes,
// quadrature weight included) and the small rotation of every mode there.
struct RotaryPoints {
  std::vector<Mat3> J;
  std::vector<Field> theta;
  void add(const Mat3& j, Field th) {
    J.push_back(j);
    theta.push_back(std::move(th));
  }
};


// The rotary integrands of the header, per element of inertia J, for rotation
// fields x = theta_i, y = theta_k. One place for each formula.
Mat3 rotary_M(const Mat3& J, const Vec3& x) {  // M_i: 1/2([x]J - J[x]) + 1/2 [J x]x
  return 0.5 * (skew(x) * J - J * skew(x)) + 0.5 * skew(J * x);
}
Vec3 rotary_Y(const Mat3& J, const Vec3& x, const Vec3& y) {  // Y_ik: x x (J y) - 1/2 J (x x y)
  return x.cross(J * y) - 0.5 * J * x.cross(y);
}
Mat3 rotary_P(const Mat3& J, const Vec3& x, const Vec3& y) {  // P_ik: 1/2([x][y]J + J[y][x]) - [x]J[y]
  return 0.5 * (skew(x) * skew(y) * J + J * skew(y) * skew(x)) - skew(x) * J * skew(y);
}

Eigen::MatrixXd element_dofs(const ModeRows& Phi, const int* nodes, int n) {
  Eigen::MatrixXd d(6 * n, Phi.cols());
  for (int a = 0; a < n; ++a) d.middleRows(6 * a, 6) = Phi.at(nodes[a], 0, 6);
  return d;
}

Vec3 centre_offset(const fem::Mat6& M) {
  // M = [m U, -m[c]x; m[c]x, ...] (fem::point_mass_matrix).
  const double m = M(0, 0);
  if (m == 0) return Vec3::Zero();  // a rotary inertia alone (Abaqus ROTARYI): no centre to place
  const Mat3 C = M.block<3, 3>(3, 0) / m;
  return Vec3(C(2, 1), C(0, 2), C(1, 0));
}

// A rod's points (fem/rod_element.hpp): mass rho A + nsm per length on the
// linear translation field; polar inertia rho J e e^T on the axial rotation
// e e^T theta, the fields of fem::rod_mass. (The rotary integrands of M_i,
// Y_ik, P_ik vanish for a rotation along the inertia's only axis; the
// rotation block of the inertia tensor remains.)
void rod_mass_points(const fem::Model& model, const fem::BeamElement& e, const ModeRows& Phi, const Vec3& xq,
                     fem::MassFormulation form, const double (&gx)[4], const double (&gw)[4], MassPoints& pts,
                     RotaryPoints& rot) {
  const auto& set = model.sets[e.set];
  const Vec3& x1 = model.nodes[e.nodes[0]];
  const Vec3& x2 = model.nodes[e.nodes[1]];
  const double L = (x2 - x1).norm();
  const Vec3 ex = fem::rod_axis(x1, x2);
  const double mass = fem::rod_mass_per_length(set.material, set.rod) * L;
  const Mat3 J_len = set.material.rho * set.rod.J * ex * ex.transpose();
  const Eigen::MatrixXd d = element_dofs(Phi, e.nodes.data(), 2);
  if (form == fem::MassFormulation::Lumped) {
    for (int n = 0; n < 2; ++n) {
      pts.add(model.nodes[e.nodes[n]] - xq, 0.5 * mass, Phi.at(e.nodes[n], 0, 3));
      rot.add(0.5 * L * J_len, fem::rod_rotation_shape(x1, x2, n) * d);
    }
    return;
  }
  for (int g = 0; g < 4; ++g) {
    pts.add(x1 + gx[g] * (x2 - x1) - xq, mass * gw[g], fem::rod_translation_shape(gx[g]) * d);
    rot.add((L * gw[g]) * J_len, fem::rod_rotation_shape(x1, x2, gx[g]) * d);
  }
}

// The mass and rotary points of the element items [first, last) (beams,
// shells, concentrated masses: fem::visit_elements' order).
void mass_points(const fem::Model& model, fem::MassFormulation form, const ModeRows& Phi, const Vec3& xq, int first,
                 int last, MassPoints& pts, RotaryPoints& rot) {
  // 4-point Gauss-Legendre on [0, 1]: exact for the degree-7 integrands
  // (position x cubic x cubic) of a two-node beam, and for the degree-4
  // rotary ones (quadratic x quadratic rotations).
  static const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
  static const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
  const int nb = static_cast<int>(model.beams.size()), ns = static_cast<int>(model.shells.size());
  auto in_range = [&](int item) { return item >= first && item < last; };
  for (int b = 0; b < nb; ++b) {
    if (!in_range(b)) continue;
    const auto& e = model.beams[b];
    const auto& set = model.sets[e.set];
    const Vec3& x1 = model.nodes[e.nodes[0]];
    const Vec3& x2 = model.nodes[e.nodes[1]];
    const double L = (x2 - x1).norm();
    if (set.kind == fem::SetKind::Rod) {
      rod_mass_points(model, e, Phi, xq, form, gx, gw, pts, rot);
      continue;
    }
    const double mass = set.material.rho * set.beam.A * L;
    // Section inertia per length, element axes -> model axes.
    const Mat3 Re = fem::beam_axes(x1, x2, set.beam.orientation);
    const Mat3 J_len =
        set.material.rho * Re.transpose() * Vec3(set.beam.Iy + set.beam.Iz, set.beam.Iy, set.beam.Iz).asDiagonal() * Re;
    const Eigen::MatrixXd d = element_dofs(Phi, e.nodes.data(), 2);
    if (form == fem::MassFormulation::Lumped) {
      for (int n = 0; n < 2; ++n) {
        pts.add(model.nodes[e.nodes[n]] - xq, 0.5 * mass, Phi.at(e.nodes[n], 0, 3));
        rot.add(0.5 * L * J_len, Phi.at(e.nodes[n], 3, 3));
      }
      continue;
    }
    for (int g = 0; g < 4; ++g) {
      const auto N = fem::beam_translation_shape(x1, x2, set.material, set.beam, gx[g]);
      pts.add(x1 + gx[g] * (x2 - x1) - xq, mass * gw[g], N * d);
      rot.add((L * gw[g]) * J_len, fem::beam_rotation_shape(x1, x2, set.material, set.beam, gx[g]) * d);
    }
  }
  std::vector<Vec3> xs;
  for (int sh = 0; sh < ns; ++sh) {
    if (!in_range(nb + sh)) continue;
    const auto& e = model.shells[sh];
    const auto& set = model.sets[e.set];
    xs.clear();
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    const double rho_t = set.material.rho * set.shell.thickness;
    // Fibre inertia per area: rho t^3/12 about the in-plane axes, none about
    // the normal (the element's, or the local one of a curved 9-node shell).
    const fem::ShellQuadrature q = fem::shell_mass_quadrature(xs);
    auto J_area = [&](size_t g) -> Mat3 {
      const Vec3& e3 = q.normals[g];
      return rho_t * set.shell.thickness * set.shell.thickness / 12.0 * (Mat3::Identity() - e3 * e3.transpose());
    };
    const Eigen::MatrixXd d = element_dofs(Phi, e.nodes.data(), e.num_nodes);
    if (form == fem::MassFormulation::Lumped) {
      // Row sums of the consistent mass, as the lumped shell mass: rho t int N_a dA.
      Eigen::VectorXd m = Eigen::VectorXd::Zero(e.num_nodes);
      for (size_t g = 0; g < q.weights.size(); ++g) {
        const Eigen::MatrixXd N = fem::shell_translation_shape(xs, q.points[g][0], q.points[g][1]);
        for (int a = 0; a < e.num_nodes; ++a) m(a) += rho_t * q.weights[g] * N(0, 6 * a);
      }
      // Rotary inertia as in the lumped shell mass: m_a t^2/12 about the node's tangent plane.
      const std::vector<Vec3> normals = fem::shell_node_normals(xs);
      for (int a = 0; a < e.num_nodes; ++a) {
        const Mat3 J_node = m(a) * set.shell.thickness * set.shell.thickness / 12.0 *
                            (Mat3::Identity() - normals[a] * normals[a].transpose());
        pts.add(xs[a] - xq, m(a), Phi.at(e.nodes[a], 0, 3));
        rot.add(J_node, Phi.at(e.nodes[a], 3, 3));
      }
      continue;
    }
    for (size_t g = 0; g < q.weights.size(); ++g) {
      const Eigen::MatrixXd N = fem::shell_translation_shape(xs, q.points[g][0], q.points[g][1]);
      // Position by the same bilinear/linear interpolation of the node coordinates;
      // rotations by the same N_a (the identity blocks of N) as in the shell mass.
      Eigen::MatrixXd X(6 * e.num_nodes, 1);
      X.setZero();
      Field th = Field::Zero(3, Phi.cols());
      for (int a = 0; a < e.num_nodes; ++a) {
        X.block<3, 1>(6 * a, 0) = xs[a];
        th += N(0, 6 * a) * Phi.at(e.nodes[a], 3, 3);
      }
      const Vec3 x = N * X;
      pts.add(x - xq, rho_t * q.weights[g], N * d);
      rot.add(q.weights[g] * J_area(g), std::move(th));
    }
  }
  for (size_t k = 0; k < model.masses.size(); ++k) {
    if (!in_range(nb + ns + static_cast<int>(k))) continue;
    const auto& pm = model.masses[k];
    const Vec3 c = centre_offset(pm.M);
    const double m = pm.M(0, 0);
    // Translation of the centre: u + theta x c (a point of the linear field).
    Field u = Phi.at(pm.node, 0, 3);
    const Field th = Phi.at(pm.node, 3, 3);
    for (int i = 0; i < Phi.cols(); ++i) u.col(i) += Vec3(th.col(i)).cross(c);
    pts.add(model.nodes[pm.node] + c - xq, m, u);
    // Inertia about the centre: the rotation block is I_c - m [c]x[c]x.
    const Mat3 C = skew(c);
    rot.add(pm.M.block<3, 3>(3, 3) + m * C * C, th);
  }
}

// Adds the rotary part of the header to M, Y, P. Bilinear forms over points
// as products of stacked (3 np x NM) rotation fields, in blocks of points.
void add_rotary_terms(const RotaryPoints& rot, int nm, ModalData& out) {
  const int np = static_cast<int>(rot.J.size());
  constexpr int kBlock = 2048;
  Eigen::MatrixXd Pab[3][3], Ya[3];
  for (int a = 0; a < 3; ++a) {
    Ya[a] = Eigen::MatrixXd::Zero(nm, nm);
    for (int b = 0; b < 3; ++b) Pab[a][b] = Eigen::MatrixXd::Zero(nm, nm);
  }
  for (int p0 = 0; p0 < np; p0 += kBlock) {
    const int nb = std::min(kBlock, np - p0);
    Eigen::MatrixXd Th(3 * nb, nm);
    for (int p = 0; p < nb; ++p) Th.middleRows(3 * p, 3) = rot.theta[p0 + p];
    // K^{ab}_p(c, d) = rotary_P(J_p, e_c, e_d)(a, b): P^{ab} = sum_p Th_p^T K^{ab}_p Th_p;
    // likewise Y^a with rotary_Y. The unit-vector forms are made once per point.
    std::vector<std::array<Mat3, 9>> F(nb);
    std::vector<std::array<Vec3, 9>> G(nb);
    for (int p = 0; p < nb; ++p)
      for (int c = 0; c < 3; ++c)
        for (int dd = 0; dd < 3; ++dd) {
          F[p][3 * c + dd] = rotary_P(rot.J[p0 + p], Vec3::Unit(c), Vec3::Unit(dd));
          G[p][3 * c + dd] = rotary_Y(rot.J[p0 + p], Vec3::Unit(c), Vec3::Unit(dd));
        }
    Eigen::MatrixXd Z(3 * nb, nm);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b <= 3; ++b) {  // b == 3: Y^a
        for (int p = 0; p < nb; ++p) {
          Mat3 K;
          for (int c = 0; c < 3; ++c)
            for (int dd = 0; dd < 3; ++dd) K(c, dd) = b < 3 ? F[p][3 * c + dd](a, b) : G[p][3 * c + dd](a);
          Z.middleRows(3 * p, 3) = K * Th.middleRows(3 * p, 3);
        }
        (b < 3 ? Pab[a][b] : Ya[a]).noalias() += Th.transpose() * Z;
      }
    for (int p = 0; p < nb; ++p)
      for (int i = 0; i < nm; ++i) out.M[i] += rotary_M(rot.J[p0 + p], Th.block<3, 1>(3 * p, i));
  }
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k) {
      out.Y[i][k] += Vec3(Ya[0](i, k), Ya[1](i, k), Ya[2](i, k));
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) out.P[i][k](a, b) += Pab[a][b](i, k);
    }
}

// /first and /second (out.M, Y, P) of the items [first, last) by quadrature:
// stack sqrt(w)-weighted fields so that every sum over points is one matrix
// product.
void quadrature_integrals(const fem::Model& model, fem::MassFormulation form, const ModeRows& Phi, const Vec3& xq,
                          int first, int last, ModalData& out) {
  const int nm = static_cast<int>(Phi.cols());
  MassPoints pts;
  RotaryPoints rot;
  mass_points(model, form, Phi, xq, first, last, pts, rot);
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
  add_rotary_terms(rot, nm, out);
}

// Rigid modes about xq of an item's nodes (fem::rigid_body_modes' rows).
Eigen::MatrixXd element_rigid_modes(const fem::Model& model, const int* nodes, int n, const Vec3& xq) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(6 * n, 6);
  for (int a = 0; a < n; ++a) {
    R.block<3, 3>(6 * a, 0) = Mat3::Identity();
    R.block<3, 3>(6 * a, 3) = -skew(model.nodes[nodes[a]] - xq);
    R.block<3, 3>(6 * a + 3, 3) = Mat3::Identity();
  }
  return R;
}

}  // namespace

void compute_modal_integrals(const fem::Model& model, const fem::SparseMatrix& K, const fem::SparseMatrix& M,
                             fem::MassFormulation form, const Eigen::MatrixXd& Phi, int q_node, ModalData& out) {
  FMBD_CHECK(Phi.rows() == model.num_dofs());
  const Vec3 xq = model.nodes[q_node];
  // The sums of the whole model at once: zeroth order from M and K, first and
  // second order by quadrature over every item.
  ModalIntegralSums s;
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, xq);
  const Eigen::MatrixXd MR = M * R;
  s.G = R.transpose() * MR;
  s.PhiMR = Phi.transpose() * MR;
  const Eigen::MatrixXd MPhi = M * Phi;
  s.modal_mass = Phi.transpose() * MPhi;
  s.modal_stiffness = Phi.transpose() * (K * Phi);
  quadrature_integrals(model, form, ModeRows{Phi}, xq, 0, fem::num_element_items(model), s.higher);
  finish_modal_integrals(s, out);
}

ModalIntegralSums element_modal_integral_sums(const fem::Model& model, fem::MassFormulation form, const ModeRows& Phi,
                                              int q_node, int first, int last) {
  const int nm = static_cast<int>(Phi.cols());
  const Vec3 xq = model.nodes[q_node];
  ModalIntegralSums s;
  s.G.setZero();
  s.PhiMR = Eigen::MatrixXd::Zero(nm, 6);
  s.modal_mass = Eigen::MatrixXd::Zero(nm, nm);
  s.modal_stiffness = Eigen::MatrixXd::Zero(nm, nm);
  // Zeroth order: M and K element by element, sum_e X_e^T M_e Y_e.
  fem::visit_elements(model, form, first, last,
                      [&](const int* nodes, int n, const Eigen::MatrixXd* Ke, const Eigen::MatrixXd& Me) {
                        const Eigen::MatrixXd Re = element_rigid_modes(model, nodes, n, xq);
                        const Eigen::MatrixXd Pe = element_dofs(Phi, nodes, n);
                        const Eigen::MatrixXd MeRe = Me * Re;
                        s.G += Re.transpose() * MeRe;
                        s.PhiMR += Pe.transpose() * MeRe;
                        s.modal_mass += Pe.transpose() * (Me * Pe);
                        if (Ke) s.modal_stiffness += Pe.transpose() * (*Ke * Pe);
                      });
  quadrature_integrals(model, form, Phi, xq, first, last, s.higher);
  return s;
}

namespace {

std::size_t packed_size(int nm) { return static_cast<std::size_t>(36 + 6 * nm + 2 * nm * nm + 9 * nm + 12 * nm * nm); }

// Calls f(data, count) on every block of the sums in the packed order (pack and unpack).
template <class Sums, class F>
void for_each_block(Sums& s, int nm, F f) {
  f(s.G.data(), 36);
  f(s.PhiMR.data(), 6 * nm);
  f(s.modal_mass.data(), nm * nm);
  f(s.modal_stiffness.data(), nm * nm);
  for (int i = 0; i < nm; ++i) f(s.higher.M[i].data(), 9);
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k) {
      f(s.higher.Y[i][k].data(), 3);
      f(s.higher.P[i][k].data(), 9);
    }
}

}  // namespace

std::vector<double> ModalIntegralSums::pack() const {
  const int nm = static_cast<int>(PhiMR.rows());
  std::vector<double> v;
  v.reserve(packed_size(nm));
  for_each_block(*this, nm, [&](const double* p, int count) { v.insert(v.end(), p, p + count); });
  return v;
}

ModalIntegralSums ModalIntegralSums::unpack(const std::vector<double>& v, int nm) {
  FMBD_CHECK(v.size() == packed_size(nm), "packed sums of ", v.size(), " values for ", nm, " modes");
  ModalIntegralSums s;
  s.PhiMR.resize(nm, 6);
  s.modal_mass.resize(nm, nm);
  s.modal_stiffness.resize(nm, nm);
  s.higher.M.assign(nm, Mat3::Zero());
  s.higher.Y.assign(nm, std::vector<Vec3>(nm, Vec3::Zero()));
  s.higher.P.assign(nm, std::vector<Mat3>(nm, Mat3::Zero()));
  auto at = v.begin();
  for_each_block(s, nm, [&](double* p, int count) {
    std::copy(at, at + count, p);
    at += count;
  });
  return s;
}

void finish_modal_integrals(const ModalIntegralSums& s, ModalData& out) {
  out.mass = s.G(0, 0);
  const Mat3 S = s.G.block<3, 3>(0, 3);  // S = -[m r_qc]x
  out.r_qc = Vec3(S(1, 2), -S(0, 2), -S(1, 0)) / out.mass;
  out.I_q = 0.5 * (s.G.block<3, 3>(3, 3) + s.G.block<3, 3>(3, 3).transpose());
  out.alpha = s.PhiMR.leftCols(3);
  out.h = s.PhiMR.rightCols(3);
  out.modal_mass = 0.5 * (s.modal_mass + s.modal_mass.transpose());
  out.modal_stiffness = 0.5 * (s.modal_stiffness + s.modal_stiffness.transpose());
  out.M = s.higher.M;
  out.Y = s.higher.Y;
  out.P = s.higher.P;
  out.first_includes_rotary = true;
  out.second_includes_rotary = true;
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
  const Mat3 Sx = core::skew(s);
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
