// 3-node flat shell: MITC3 bending and transverse shear (Lee & Bathe 2004),
// Allman (1984) membrane with drilling rotations and the Hughes-Brezzi (1989)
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
Eigen::Matrix<double, 9, 9> membrane_drilling(const ShellFrame& f, const Material& mat, double t) {
  const Triangle T = triangle(f);
  const Eigen::Matrix3d C = plane_stress(mat) * t;
  const double gamma_t = kShellDrillingRatio * mat.G() * t;
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& lam : kTri3) {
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
      const Vec2 n(edge.y() / L, -edge.x() / L);  // outward for counter-clockwise nodes
      const Vec2 gN = 4 * (lam[j] * T.grad[i] + lam[i] * T.grad[j]);  // mid-edge N = 4 l_i l_j
      for (int d = 0; d < 2; ++d)
        for (int c = 0; c < 2; ++c) {
          dU[d](c, 3 * i + c) += 0.5 * gN(d);
          dU[d](c, 3 * j + c) += 0.5 * gN(d);
          dU[d](c, 3 * j + 2) += L / 8 * n(c) * gN(d);
          dU[d](c, 3 * i + 2) -= L / 8 * n(c) * gN(d);
        }
    }
    Eigen::Matrix<double, 3, 9> B;
    B.row(0) = dU[0].row(0);
    B.row(1) = dU[1].row(1);
    B.row(2) = dU[1].row(0) + dU[0].row(1);
    Eigen::Matrix<double, 1, 9> g = -0.5 * (dU[0].row(1) - dU[1].row(0));  // rz - omega(u)
    for (int i = 0; i < 3; ++i) g(3 * i + 2) += lam[i];
    K += (T.area / 3) * (B.transpose() * C * B + gamma_t * g.transpose() * g);
  }
  return K;
}

// Bending (constant curvature of the linear rotations) and MITC3 shear over
// (w, rx, ry): the tangential shear on each edge is tied at its midpoint and
// interpolated by the lowest-order edge functions phi_e = l_i grad l_j - l_j grad l_i
// (tangential component 1/L_e on edge e, 0 on the others).
Eigen::Matrix<double, 9, 9> bending_shear(const ShellFrame& f, const Material& mat, double t) {
  const Triangle T = triangle(f);
  const Eigen::Matrix3d Db = plane_stress(mat) * (t * t * t / 12.0);
  const double Ds = kShellShearFactor * mat.G() * t;
  Eigen::Matrix<double, 3, 9> Bb = Eigen::Matrix<double, 3, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    const int rx = 3 * i + 1, ry = 3 * i + 2;
    Bb(0, ry) = T.grad[i].x();
    Bb(1, rx) = -T.grad[i].y();
    Bb(2, ry) = T.grad[i].y();
    Bb(2, rx) = -T.grad[i].x();
  }
  // Tied tangential shear g_e = dw/ds + t_x ry - t_y rx at each edge midpoint.
  std::array<Eigen::Matrix<double, 1, 9>, 3> g;
  std::array<double, 3> L;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec2 edge = f.p[j] - f.p[i];
    L[i] = edge.norm();
    const Vec2 tng = edge / L[i];
    g[i].setZero();
    g[i](3 * i) = -1 / L[i];
    g[i](3 * j) = 1 / L[i];
    for (int k : {i, j}) {
      g[i](3 * k + 1) = -0.5 * tng.y();
      g[i](3 * k + 2) = 0.5 * tng.x();
    }
  }
  Eigen::Matrix<double, 9, 9> K = T.area * Bb.transpose() * Db * Bb;
  for (const auto& lam : kTri3) {
    Eigen::Matrix<double, 2, 9> Bs = Eigen::Matrix<double, 2, 9>::Zero();
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const Vec2 phi = lam[i] * T.grad[j] - lam[j] * T.grad[i];
      Bs += L[i] * phi * g[i];
    }
    K += (T.area / 3) * Ds * Bs.transpose() * Bs;
  }
  return K;
}

}  // namespace

Eigen::MatrixXd tri3_local_stiffness(const ShellFrame& f, const Material& mat, double thickness) {
  const Eigen::Matrix<double, 9, 9> Km = membrane_drilling(f, mat, thickness);
  const Eigen::Matrix<double, 9, 9> Kb = bending_shear(f, mat, thickness);
  static constexpr int kMembrane[3] = {0, 1, 5};  // u, v, rz within a node's 6
  static constexpr int kBending[3] = {2, 3, 4};   // w, rx, ry
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(18, 18);
  for (int a = 0; a < 9; ++a)
    for (int b = 0; b < 9; ++b) {
      K(6 * (a / 3) + kMembrane[a % 3], 6 * (b / 3) + kMembrane[b % 3]) += Km(a, b);
      K(6 * (a / 3) + kBending[a % 3], 6 * (b / 3) + kBending[b % 3]) += Kb(a, b);
    }
  return K;
}

}  // namespace fmbd::fem::shell
