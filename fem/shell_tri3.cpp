// 3-node flat shell: DKT bending (Batoz, Bathe & Ho 1980), Allman (1984) membrane with drilling rotations and the Hughes-Brezzi (1989)
// drilling term. Element-local; see fem/shell_element.hpp for the contract.
#include <Eigen/Dense>

#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem::shell {

namespace {

struct Triangle {
  std::array<Vec2, 3> grad;  // grad of the area coordinates lambda_i
  double area = 0;
};

Triangle triangle(const ShellFrame& f) {
  Triangle T;
  T.area = f.area;
  for (int i = 0; i < 3; ++i) {
    const Vec2& pj = f.p[(i + 1) % 3];
    const Vec2& pk = f.p[(i + 2) % 3];
    T.grad[i] = Vec2(pj.y() - pk.y(), pk.x() - pj.x()) / (2.0 * f.area);
  }
  return T;
}

// Interior 3-point rule, degree 2 (area coordinates; weights area / 3).
constexpr double kTri3[3][3] = {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};

// Allman membrane over (u, v, rz) of the 3 nodes: the 6-node quadratic field
// whose mid-edge displacements are (u_i + u_j)/2 + L_ij/8 (rz_j - rz_i) n_ij
// (n_ij the outward edge normal), plus the drilling term.
// Membrane strain [exx, eyy, 2exy] (B) and rz - omega(u) (g) over the 9
// membrane DOFs at area coordinates lam.
struct AllmanPoint {
  Eigen::Matrix<double, 3, 9> B;
  Eigen::Matrix<double, 1, 9> g;
};

AllmanPoint allman_point(const ShellFrame& f, const Triangle& T, const double (&lam)[3]) {
  // dU[d] (2 x 9): derivative along x (d = 0) or y (d = 1) of (u, v).
  std::array<Eigen::Matrix<double, 2, 9>, 2> dU;
  dU[0].setZero();
  dU[1].setZero();
  for (int i = 0; i < 3; ++i) {
    const Vec2 gN = (4 * lam[i] - 1) * T.grad[i];  // corner N_i = lambda_i (2 lambda_i - 1)
    for (int d = 0; d < 2; ++d) {
      dU[d](0, 3 * i) += gN(d);
      dU[d](1, 3 * i + 1) += gN(d);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec2 edge = f.p[j] - f.p[i];
    const double L = edge.norm();
    const Vec2 n(edge.y() / L, -edge.x() / L);                      // outward for counter-clockwise nodes
    const Vec2 gN = 4 * (lam[j] * T.grad[i] + lam[i] * T.grad[j]);  // mid-edge N = 4 l_i l_j
    for (int d = 0; d < 2; ++d)
      for (int c = 0; c < 2; ++c) {
        dU[d](c, 3 * i + c) += 0.5 * gN(d);
        dU[d](c, 3 * j + c) += 0.5 * gN(d);
        dU[d](c, 3 * j + 2) += L / 8 * n(c) * gN(d);
        dU[d](c, 3 * i + 2) -= L / 8 * n(c) * gN(d);
      }
  }
  AllmanPoint p;
  p.B.row(0) = dU[0].row(0);
  p.B.row(1) = dU[1].row(1);
  p.B.row(2) = dU[1].row(0) + dU[0].row(1);
  p.g = -0.5 * (dU[0].row(1) - dU[1].row(0));  // rz - omega(u)
  for (int i = 0; i < 3; ++i) p.g(3 * i + 2) += lam[i];
  return p;
}

// Allman membrane over (u, v, rz) of the 3 nodes: the 6-node quadratic field
// whose mid-edge displacements are (u_i + u_j)/2 + L_ij/8 (rz_j - rz_i) n_ij
// (n_ij the outward edge normal), plus the drilling term.
Eigen::Matrix<double, 9, 9> membrane_drilling(const ShellFrame& f, const Material& mat, double t) {
  const Triangle T = triangle(f);
  const Eigen::Matrix3d C = plane_stress(mat) * t;
  const double gamma_t = kShellDrillingRatio * mat.G() * t;
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& lam : kTri3) {
    const AllmanPoint p = allman_point(f, T, lam);
    K += (T.area / 3) * (p.B.transpose() * C * p.B + gamma_t * p.g.transpose() * p.g);
  }
  return K;
}

// DKT bending (Batoz, Bathe & Ho 1980) over (w, rx, ry): the slope field
// beta = (ry, -rx) (= -grad w in the Kirchhoff limit) is quadratic on the
// 6-node triangle; at the corners beta is nodal, at each mid-edge its normal
// component is the mean of the corners' and its tangential component follows
// from the cubic w along the edge (Kirchhoff imposed there):
//   beta_s(mid) = -3/(2L) (w_j - w_i) - (beta_i + beta_j).s / 4.
// Transverse shear energy is neglected (thin shells; use the quadrilateral
// for thick ones). The constant curvature patch test is passed exactly.
Eigen::Matrix<double, 9, 9> bending(const ShellFrame& f, const Material& mat, double t) {
  const Triangle T = triangle(f);
  const Eigen::Matrix3d Db = plane_stress(mat) * (t * t * t / 12.0);
  using Slope = Eigen::Matrix<double, 2, 9>;  // beta at a node of the 6-node triangle
  std::array<Slope, 6> beta;
  for (int i = 0; i < 3; ++i) {
    beta[i].setZero();
    beta[i](0, 3 * i + 2) = 1;   // beta_x = ry
    beta[i](1, 3 * i + 1) = -1;  // beta_y = -rx
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec2 edge = f.p[j] - f.p[i];
    const double L = edge.norm();
    const Vec2 s = edge / L, n(s.y(), -s.x());
    const Slope sum = beta[i] + beta[j];
    Eigen::Matrix<double, 1, 9> bs = -0.25 * s.transpose() * sum;
    bs(3 * j) -= 1.5 / L;
    bs(3 * i) += 1.5 / L;
    beta[3 + i] = 0.5 * n * (n.transpose() * sum) + s * bs;
  }
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& lam : kTri3) {
    std::array<Vec2, 6> gN;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      gN[i] = (4 * lam[i] - 1) * T.grad[i];
      gN[3 + i] = 4 * (lam[j] * T.grad[i] + lam[i] * T.grad[j]);
    }
    Eigen::Matrix<double, 3, 9> Bk = Eigen::Matrix<double, 3, 9>::Zero();
    for (int a = 0; a < 6; ++a) {
      Bk.row(0) += gN[a].x() * beta[a].row(0);
      Bk.row(1) += gN[a].y() * beta[a].row(1);
      Bk.row(2) += gN[a].y() * beta[a].row(0) + gN[a].x() * beta[a].row(1);
    }
    K += (T.area / 3) * Bk.transpose() * Db * Bk;
  }
  return K;
}

}  // namespace

Eigen::MatrixXd tri3_local_stiffness(const ShellFrame& f, const Material& mat, double thickness) {
  return membrane_plus_bending(membrane_drilling(f, mat, thickness), bending(f, mat, thickness));
}

std::vector<Eigen::Vector3d> tri3_membrane_strains(const ShellFrame& f, const Eigen::VectorXd& d_local,
                                                   const std::vector<std::array<double, 2>>& points) {
  const Eigen::Matrix<double, 9, 1> d = membrane_dofs(d_local);
  const Triangle T = triangle(f);
  std::vector<Eigen::Vector3d> strains;
  strains.reserve(points.size());
  for (const auto& pt : points) {
    const double lam[3] = {1 - pt[0] - pt[1], pt[0], pt[1]};
    strains.push_back(allman_point(f, T, lam).B * d);
  }
  return strains;
}

}  // namespace fmbd::fem::shell
