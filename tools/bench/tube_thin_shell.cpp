// Thin-shell (Sanders-Koiter) reference for the ovalling modes of the issue-13
// tube (tools/bench/tube_study.cpp): independent of the project's shell
// elements, for judging which converged limit is right (report.md).
//
// A rigid end ring moves only in the harmonics n = 0, 1 (a rigid motion of the
// circle), so for every circumferential wave number n >= 2 both rigid rings
// are exact clamps, u = v = w = w,x = 0, whichever ring is clamped to ground.
// Each n is then a 1-D problem: u = U(x) cos n theta, v = V(x) sin n theta,
// w = W(x) cos n theta (w outward), with Sanders' (1959) strains
//   e_x = u,x            e_th = (v,th + w) / R    g = v,x + u,th / R
//   k_x = -w,xx          k_th = (v,th - w,th th) / R^2
//   2 k_xth = -2 w,x th / R + 3 v,x / (2 R) - u,th / (2 R^2)
// (all zero for rigid motions, checked below), membrane C = E t / (1 - nu^2),
// bending D = E t^3 / (12 (1 - nu^2)), translational inertia rho t. Solved by
// cubic Hermite elements in x (U, V, W and their slopes at the nodes; nodes
// clustered at the ends), 4-point Gauss, converged by doubling; checked
// against the closed-form Navier solution of the same equations for simply
// supported ends (v = w = 0).
// Also in Reissner-Mindlin form (the codes' kinematics): the same Sanders
// shell with independent rotations, transverse shear 5/6 G t and rotary
// inertia, clamped rotations at the rings.
//
//   tube_thin_shell [--elements 200]
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "tools/cli_parse.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLength = 6.4, kWall = 2.3e-3, kRadius = (0.33 - kWall) / 2;
constexpr double kE = 1.1e11, kNu = 0.3, kRho = 1600;

// A theory: F fields (U, V, W[, X, Y]) of harmonic n; q holds each field's
// value, 1st and 2nd x-derivative, q(3 f + d); strain rows B (q -> strains),
// their elasticity S (times the circumferential integral pi R) and the mass
// density of each field (times pi R).
struct Theory {
  int fields = 3;
  Eigen::MatrixXd B, S;
  Eigen::VectorXd mass;
};

// Kirchhoff (Sanders): strains e_x, e_th, g, k_x, k_th, 2 k_xth of
// u = U cos, v = V sin, w = W cos.
Theory kirchhoff(int n) {
  const double R = kRadius, C = kE * kWall / (1 - kNu * kNu), D = C * kWall * kWall / 12;
  Theory T;
  T.B = Eigen::MatrixXd::Zero(6, 9);
  enum { U = 0, V = 3, W = 6 };
  T.B(0, U + 1) = 1;
  T.B(1, V) = n / R, T.B(1, W) = 1 / R;
  T.B(2, V + 1) = 1, T.B(2, U) = -n / R;
  T.B(3, W + 2) = -1;
  T.B(4, V) = n / (R * R), T.B(4, W) = n * n / (R * R);
  T.B(5, W + 1) = 2.0 * n / R, T.B(5, V + 1) = 3 / (2 * R), T.B(5, U) = n / (2 * R * R);
  T.S = Eigen::MatrixXd::Zero(6, 6);
  T.S(0, 0) = T.S(1, 1) = C, T.S(0, 1) = T.S(1, 0) = kNu * C, T.S(2, 2) = (1 - kNu) / 2 * C;
  T.S(3, 3) = T.S(4, 4) = D, T.S(3, 4) = T.S(4, 3) = kNu * D, T.S(5, 5) = (1 - kNu) / 2 * D;
  T.S *= kPi * R;
  T.mass = Eigen::VectorXd::Constant(3, kPi * R * kRho * kWall);
  return T;
}

// Reissner-Mindlin form of the same: rotations beta_x = X cos, beta_th = Y sin
// independent (Kirchhoff: X = -W', Y = (V + n W) / R), k_x = beta_x,x,
// k_th = beta_th,th / R, 2 k_xth = beta_th,x + beta_x,th / R + (v,x - u,th / R) / (2 R),
// transverse shears w,x + beta_x and (w,th - v) / R + beta_th with 5/6 G t,
// rotary inertia rho t^3 / 12.
Theory mindlin(int n) {
  const double R = kRadius, C = kE * kWall / (1 - kNu * kNu), D = C * kWall * kWall / 12;
  const double Gs = 5.0 / 6 * kE / (2 * (1 + kNu)) * kWall;
  Theory T;
  T.fields = 5;
  T.B = Eigen::MatrixXd::Zero(8, 15);
  enum { U = 0, V = 3, W = 6, X = 9, Y = 12 };
  T.B(0, U + 1) = 1;
  T.B(1, V) = n / R, T.B(1, W) = 1 / R;
  T.B(2, V + 1) = 1, T.B(2, U) = -n / R;
  T.B(3, X + 1) = 1;
  T.B(4, Y) = n / R;
  T.B(5, Y + 1) = 1, T.B(5, X) = -n / R, T.B(5, V + 1) = 1 / (2 * R), T.B(5, U) = n / (2 * R * R);
  T.B(6, W + 1) = 1, T.B(6, X) = 1;
  T.B(7, W) = -n / R, T.B(7, V) = -1 / R, T.B(7, Y) = 1;
  T.S = Eigen::MatrixXd::Zero(8, 8);
  T.S(0, 0) = T.S(1, 1) = C, T.S(0, 1) = T.S(1, 0) = kNu * C, T.S(2, 2) = (1 - kNu) / 2 * C;
  T.S(3, 3) = T.S(4, 4) = D, T.S(3, 4) = T.S(4, 3) = kNu * D, T.S(5, 5) = (1 - kNu) / 2 * D;
  T.S(6, 6) = T.S(7, 7) = Gs;
  T.S *= kPi * R;
  T.mass.resize(5);
  T.mass << 1, 1, 1, kWall * kWall / 12, kWall * kWall / 12;
  T.mass *= kPi * R * kRho * kWall;
  return T;
}

// Cubic Hermite shape functions on [0, h] at x: values, 1st, 2nd derivatives
// of (value 0, slope 0, value 1, slope 1).
void hermite(double x, double h, double N[3][4]) {
  const double s = x / h;
  const double v[4] = {1 - 3 * s * s + 2 * s * s * s, h * (s - 2 * s * s + s * s * s), 3 * s * s - 2 * s * s * s,
                       h * (-s * s + s * s * s)};
  const double d1[4] = {(-6 * s + 6 * s * s) / h, 1 - 4 * s + 3 * s * s, (6 * s - 6 * s * s) / h, -2 * s + 3 * s * s};
  const double d2[4] = {(-6 + 12 * s) / (h * h), (-4 + 6 * s) / h, (6 - 12 * s) / (h * h), (-2 + 6 * s) / h};
  for (int k = 0; k < 4; ++k) N[0][k] = v[k], N[1][k] = d1[k], N[2][k] = d2[k];
}

enum class Ends { Clamped, SimplySupported, Free };

// Frequencies (Hz), ascending, of theory T on `elements` Hermite elements.
// DOFs per node: each field's value and slope.
std::vector<double> frequencies(const Theory& T, int elements, Ends ends) {
  const int F = T.fields, dn = 2 * F, nd = dn * (elements + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nd, nd), M = Eigen::MatrixXd::Zero(nd, nd);
  // Nodes clustered at the ends, x_i = L (1 - cos(pi i / N)) / 2: the clamped
  // edge layers decay over about sqrt(R t) = 2 cm.
  auto node_x = [&](int i) { return 0.5 * kLength * (1 - std::cos(kPi * i / elements)); };
  const double gx[4] = {-0.86113631159405257522, -0.33998104358485626480, 0.33998104358485626480,
                        0.86113631159405257522};
  const double gw[4] = {0.34785484513745385737, 0.65214515486254614263, 0.65214515486254614263,
                        0.34785484513745385737};
  for (int e = 0; e < elements; ++e) {
    const double h = node_x(e + 1) - node_x(e);
    for (int g = 0; g < 4; ++g) {
      double N[3][4];
      hermite(0.5 * h * (1 + gx[g]), h, N);
      Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(3 * F, 2 * dn);  // q = Q d_e
      for (int f = 0; f < F; ++f)
        for (int k = 0; k < 4; ++k)  // node k / 2, value or slope k % 2
          for (int d = 0; d < 3; ++d) Q(3 * f + d, dn * (k / 2) + 2 * f + k % 2) = N[d][k];
      const double w = 0.5 * h * gw[g];
      const Eigen::MatrixXd Bq = T.B * Q;
      K.block(dn * e, dn * e, 2 * dn, 2 * dn) += w * Bq.transpose() * T.S * Bq;
      for (int f = 0; f < F; ++f) {
        const Eigen::MatrixXd P = Q.row(3 * f);
        M.block(dn * e, dn * e, 2 * dn, 2 * dn) += w * T.mass(f) * P.transpose() * P;
      }
    }
  }
  // Clamped: every field's value, and W's slope in Kirchhoff theory (the
  // rotations are fields in Reissner-Mindlin). Simply supported: V, W.
  std::vector<int> fixed;
  for (int node : {0, elements}) {
    if (ends == Ends::Clamped) {
      for (int f = 0; f < F; ++f) fixed.push_back(dn * node + 2 * f);
      if (F == 3) fixed.push_back(dn * node + 5);
    }
    if (ends == Ends::SimplySupported) fixed.insert(fixed.end(), {dn * node + 2, dn * node + 4});
  }
  std::vector<int> keep;
  for (int i = 0; i < nd; ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) keep.push_back(i);
  Eigen::MatrixXd Kr(keep.size(), keep.size()), Mr(keep.size(), keep.size());
  for (size_t a = 0; a < keep.size(); ++a)
    for (size_t b = 0; b < keep.size(); ++b) Kr(a, b) = K(keep[a], keep[b]), Mr(a, b) = M(keep[a], keep[b]);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
  std::vector<double> f;
  for (int k = 0; k < es.eigenvalues().size(); ++k)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(k))) / (2 * kPi));
  return f;
}

// Navier solution (simply supported, v = w = 0 and N_x = M_x = 0 at the ends):
// U = A cos(lx), V = B sin(lx), W = C sin(lx), l = m pi / L; lowest root (Hz).
double navier(int n, int m) {
  const double l = m * kPi / kLength;
  Eigen::Matrix<double, 9, 3> q = Eigen::Matrix<double, 9, 3>::Zero();  // q = q (A, B, C), trig factors dropped
  q(0, 0) = 1, q(1, 0) = -l, q(2, 0) = -l * l;
  q(3, 1) = 1, q(4, 1) = l, q(5, 1) = -l * l;
  q(6, 2) = 1, q(7, 2) = l, q(8, 2) = -l * l;
  const Theory T = kirchhoff(n);
  const Eigen::MatrixXd Bq = T.B * q;
  const Eigen::Matrix3d K = Bq.transpose() * T.S * Bq;  // both times L / 2
  const Eigen::Matrix3d M = T.mass.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(K, M);
  return std::sqrt(es.eigenvalues()(0)) / (2 * kPi);
}

}  // namespace

int main(int argc, char** argv) {
  int elements = 200;
  CLI::App app{"tube_thin_shell: Sanders-Koiter reference for the issue-13 tube's ovalling modes"};
  app.add_option("--elements", elements, "cubic Hermite elements along the tube")
      ->check(fmbd::tools::number_in(2, 1000, "a count from 2 to 1000 (the eigen problem is dense)"));
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "tube_thin_shell")) return *status;

  // Rigid motions of harmonic 1 (translation, rotation) cost no energy: two
  // zero frequencies with free ends, in either theory.
  for (const Theory& T : {kirchhoff(1), mindlin(1)}) {
    const std::vector<double> f = frequencies(T, 40, Ends::Free);
    std::printf("check: free ends, n = 1, %s: lowest %.3e %.3e %.3e Hz (two zeros expected)\n",
                T.fields == 3 ? "Kirchhoff" : "Mindlin", f[0], f[1], f[2]);
  }
  // The 1-D solver against the Navier closed form (simply supported).
  double worst = 0;
  for (int n : {2, 3}) {
    const std::vector<double> ss = frequencies(kirchhoff(n), elements, Ends::SimplySupported);
    for (int m = 1; m <= 4; ++m) worst = std::max(worst, std::abs(ss[m - 1] / navier(n, m) - 1));
  }
  std::printf("check: simply supported, n = 2, 3, m = 1..4: largest |FE / Navier - 1| = %.1e\n", worst);

  std::printf("\nclamped-clamped (rigid end rings), Sanders shell, %d and %d Hermite elements:\n", elements / 2,
              elements);
  std::printf("| n | m | Kirchhoff f (Hz) | change on doubling | Reissner-Mindlin f (Hz) | change on doubling | "
              "Mindlin / Kirchhoff - 1 |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int n : {2, 3, 4}) {
    const std::vector<double> kc = frequencies(kirchhoff(n), elements / 2, Ends::Clamped);
    const std::vector<double> kf = frequencies(kirchhoff(n), elements, Ends::Clamped);
    const std::vector<double> mc = frequencies(mindlin(n), elements / 2, Ends::Clamped);
    const std::vector<double> mf = frequencies(mindlin(n), elements, Ends::Clamped);
    for (int m = 1; m <= 4; ++m)
      std::printf("| %d | %d | %.6f | %.1e | %.6f | %.1e | %.1e |\n", n, m, kf[m - 1], kf[m - 1] / kc[m - 1] - 1,
                  mf[m - 1], mf[m - 1] / mc[m - 1] - 1, mf[m - 1] / kf[m - 1] - 1);
  }
  return 0;
}
