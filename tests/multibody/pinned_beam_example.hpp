#pragma once
// The paper's Example 1 (Sec. V, Tables 1 and 2), shared by the tests that use
// it: the uniform beam (rho A = L = EI = 1) pinned about z at its root, and the
// continuum reference the tables are checked against.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>

#include "beam_modes.hpp"
#include "multibody/system.hpp"

namespace beamtest {

/// The beam of `data` pinned about z at its root (joint "pin"), the first `nm`
/// modes kept (-1: all), a unit joint torque "tau" on the pin (no profile:
/// an input for linearize()).
inline fmbd::multibody::SystemSpec pinned_beam_spec(std::shared_ptr<const fmbd::modes::ModalData> data, int nm = -1) {
  namespace mb = fmbd::multibody;
  mb::SystemSpec spec;
  spec.units = data->units;
  mb::BodySpec b;
  b.name = "beam";
  b.data = std::move(data);
  b.modes_kept = nm;
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "pin";
  j.type = mb::JointType::Axes;
  j.rotation_axes = {mb::Vec3::UnitZ()};
  j.child_body = "beam";
  spec.joints.push_back(j);
  mb::JointLoadSpec tau;
  tau.name = "tau";
  tau.joint = "pin";
  tau.direction = Eigen::VectorXd::Ones(1);
  spec.joint_loads.push_back(tau);
  return spec;
}

/// Eq. 32 with the closed forms of the cantilever modes (Eqs. 31, 33): the
/// system frequencies as gamma_i = Omega_i^(1/2) (Table 1) and the modal
/// influence coefficients |Phi^T B| of the pin torque (Table 2), NM modes.
inline void example1_continuum(int nm, Eigen::VectorXd& gamma, Eigen::VectorXd& influence) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(nm + 1, nm + 1), K = Eigen::MatrixXd::Zero(nm + 1, nm + 1);
  M(0, 0) = 1.0 / 3.0;
  for (int i = 1; i <= nm; ++i) {
    const double lam = beam_root(Bc::Cantilever, i);
    M(0, i) = M(i, 0) = 2.0 / (lam * lam);  // Eq. 31
    K(i, i) = std::pow(lam, 4);             // Eq. 33
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(K, M);
  gamma = ge.eigenvalues().cwiseMax(0.0).cwiseSqrt().cwiseSqrt();
  influence = ge.eigenvectors().row(0).transpose().cwiseAbs();  // Phi^T B with B = e_0
}

}  // namespace beamtest
