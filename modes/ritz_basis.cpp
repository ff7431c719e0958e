// The reduced eigenproblem of a Ritz basis; the math is in modes/ritz_basis.hpp.
#include "modes/ritz_basis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.hpp"

namespace fmbd::modes {
namespace {

struct Scaled {
  Eigen::MatrixXd B, Kr, Mr;
};

// Columns scaled to unit modal mass over M_aug; the reduced matrices symmetrised.
// One product with each matrix: K B and M_aug B of the scaled columns are
// those of B0 scaled alike.
Scaled scale_basis(fem::MatrixProducts& KM, const Eigen::MatrixXd& B0, const std::string& where) {
  Scaled s;
  s.B = B0;
  Eigen::MatrixXd MB = KM.M_times(B0), KB = KM.K_times(B0);
  for (int j = 0; j < B0.cols(); ++j) {
    const double m = B0.col(j).dot(MB.col(j));
    if (!(m > 0))
      throw NumericalError(msg(where, ": basis shape ", j + 1, " has modal mass ", m,
                               " (expected > 0: a shape that moves no mass)"));
    s.B.col(j) /= std::sqrt(m);
    MB.col(j) /= std::sqrt(m);
    KB.col(j) /= std::sqrt(m);
  }
  s.Mr = s.B.transpose() * MB;
  s.Kr = s.B.transpose() * KB;
  s.Mr = (0.5 * (s.Mr + s.Mr.transpose())).eval();
  s.Kr = (0.5 * (s.Kr + s.Kr.transpose())).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(s.Mr, Eigen::EigenvaluesOnly);
  if (!(es.eigenvalues()(0) > kRitzDependence))
    throw NumericalError(msg(where, ": the basis of normal and static shapes is (nearly) dependent (smallest ",
                             "eigenvalue of its unit-diagonal mass ", es.eigenvalues()(0), ", accepted > ",
                             kRitzDependence, "). Likely cause: the kept modes already span the static shapes "
                             "(nearly every mode of the model kept); keep fewer modes"));
  return s;
}

}  // namespace

RitzModes orthogonalise_basis(fem::MatrixProducts& KM, const Eigen::MatrixXd& B, int rigid, const std::string& where) {
  const Scaled s = scale_basis(KM, B, where);
  const int n = static_cast<int>(B.cols());
  FMBD_CHECK(rigid >= 0 && rigid < n, "rigid = ", rigid, ", basis of ", n);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(s.Kr, s.Mr);
  if (es.info() != Eigen::Success) throw NumericalError(msg(where, ": the reduced eigenproblem failed"));
  const Eigen::VectorXd lambda = es.eigenvalues();  // ascending
  for (int j = 0; j < rigid; ++j)
    if (!(std::abs(lambda(j)) <= kRitzRigidTolerance * lambda(rigid)))
      throw NumericalError(msg(where, ": expected ", rigid, " rigid motions (omega^2 ~ 0) in the basis, found ",
                               "omega^2 = ", lambda(j), " against ", lambda(rigid),
                               " for the first elastic shape. Likely cause: the boundary DOFs do not fix every "
                               "rigid motion the set leaves free"));
  RitzModes r;
  r.omega2 = lambda.tail(n - rigid);
  r.Phi = s.B * es.eigenvectors().rightCols(n - rigid);  // V^T M_r V = I: unit modal mass
  r.Mr = Eigen::MatrixXd::Identity(n - rigid, n - rigid);
  r.Kr = r.omega2.asDiagonal();
  return r;
}

RitzModes raw_basis(fem::MatrixProducts& KM, const Eigen::MatrixXd& B, const std::string& where) {
  const Scaled s = scale_basis(KM, B, where);
  const int n = static_cast<int>(B.cols());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return s.Kr(a, a) < s.Kr(b, b); });
  RitzModes r;
  r.column = order;
  r.Phi = s.B(Eigen::all, order);
  r.Kr = s.Kr(order, order);
  r.Mr = s.Mr(order, order);
  r.omega2 = r.Kr.diagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.Kr, Eigen::EigenvaluesOnly);
  if (!(es.eigenvalues()(0) > kRitzRigidTolerance * r.omega2(0)))
    throw NumericalError(msg(where, ": the raw basis spans a rigid motion (smallest eigenvalue of its stiffness ",
                             es.eigenvalues()(0), "); use the orthogonal basis, which drops it"));
  return r;
}

Eigen::MatrixXd ritz_damping(const RitzModes& r, const std::vector<double>& zeta) {
  const int nm = static_cast<int>(r.omega2.size());
  FMBD_CHECK(zeta.size() == 1 || static_cast<int>(zeta.size()) == nm);
  auto z = [&](int j) { return zeta[zeta.size() == 1 ? 0 : j]; };
  if (r.column.empty()) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(nm, nm);
    for (int j = 0; j < nm; ++j) D(j, j) = 2 * z(j) * std::sqrt(std::max(0.0, r.omega2(j)));
    return D;
  }
  // Raw: the ratios belong to the eigenmodes of the reduced model, in ascending order.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(r.Kr, r.Mr);
  Eigen::VectorXd d(nm);
  for (int j = 0; j < nm; ++j) d(j) = 2 * z(j) * std::sqrt(std::max(0.0, es.eigenvalues()(j)));
  const Eigen::MatrixXd MW = r.Mr * es.eigenvectors();
  return MW * d.asDiagonal() * MW.transpose();
}

}  // namespace fmbd::modes
