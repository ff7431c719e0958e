// Effective modal stiffness by central differences (see effective_stiffness.hpp).
#include "multibody/effective_stiffness.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "multibody/dynamics.hpp"
#include "multibody/linearize.hpp"

namespace fmbd::multibody {
namespace {

double smallest_modal_stiffness(const BodyModel& b) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (b.K + b.K.transpose()), Eigen::EigenvaluesOnly);
  return std::max(es.eigenvalues()(0), 1e-300);
}

}  // namespace

MatrixXd effective_modal_stiffness(const System& sys, Workspace& ws, int b, double t, const VectorXd& q,
                                   const VectorXd& u) {
  const int nm = sys.bodies[b].nm, qe = sys.layout.q_eta[b], ue = sys.layout.u_eta[b];
  MatrixXd K(nm, nm);
  VectorXd qp = q, qm = q;
  for (int k = 0; k < nm; ++k) {
    const double h = kFiniteDifferenceStep * std::max(1.0, std::abs(q(qe + k)));
    qp(qe + k) += h;
    qm(qe + k) -= h;
    const VectorXd fp = free_dof_force(sys, ws, t, qp, u).segment(ue, nm);
    const VectorXd fm = free_dof_force(sys, ws, t, qm, u).segment(ue, nm);
    K.col(k) = -(fp - fm) / (2 * h);
    qp(qe + k) = qm(qe + k) = q(qe + k);
  }
  return 0.5 * (K + K.transpose());
}

StiffnessMargin stiffness_margin(const BodyModel& b, const MatrixXd& K_eff) {
  StiffnessMargin m;
  if (b.nm == 0) return m;
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(K_eff);
  m.ratio = es.eigenvalues()(0) / smallest_modal_stiffness(b);
  es.eigenvectors().col(0).cwiseAbs().maxCoeff(&m.mode);
  return m;
}

double relative_to_first_stiffness(const BodyModel& b, const MatrixXd& A) {
  if (b.nm == 0) return 0;
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly);
  const double n = std::max(std::abs(es.eigenvalues()(0)), std::abs(es.eigenvalues()(b.nm - 1)));
  return n / smallest_modal_stiffness(b);
}

}  // namespace fmbd::multibody
