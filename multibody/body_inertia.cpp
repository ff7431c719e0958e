// The eta-dependent inertia of a flexible body (see body_inertia.hpp).
#include "multibody/body_inertia.hpp"

namespace fmbd::multibody {
namespace {

// (a, b) of KG_omega[c]: xx, yy, zz, xy, yz, xz.
constexpr int kPairA[6] = {0, 1, 2, 0, 1, 0};
constexpr int kPairB[6] = {0, 1, 2, 1, 2, 2};

// dI of the angular-velocity cases: 1/2 w.dI w = -1/2 sum_c w_a w_b eta^T K_c eta.
// With q_c = eta^T K_c eta1 (bilinear), the symmetric matrix of coefficients.
Mat3 omega_dyadic(const BodyModel& b, const VectorXd& e1, const VectorXd& e2) {
  Mat3 D = Mat3::Zero();
  for (int c = 0; c < 6; ++c) {
    const double qc = e1.dot(b.KG_omega[c] * e2);
    const int a = kPairA[c], d = kPairB[c];
    if (a == d) {
      D(a, a) -= qc;
    } else {
      D(a, d) -= 0.5 * qc;
      D(d, a) -= 0.5 * qc;
    }
  }
  return D;
}

// A(eta) = ds/deta [3, NM]: alpha^T, plus the frame-acceleration cases' K_a eta rows.
MatrixXd translational_coupling(const BodyModel& b, const VectorXd& e) {
  MatrixXd A = b.alpha.transpose();
  if (b.geometric_stiffness)
    for (int a = 0; a < 3; ++a) A.row(a) += (b.KG_linear[a] * e).transpose();
  return A;
}

}  // namespace

int omega_pair_index(int a, int b) {
  if (a > b) std::swap(a, b);
  for (int c = 0; c < 6; ++c)
    if (kPairA[c] == a && kPairB[c] == b) return c;
  return -1;
}

BodyInertia body_inertia(const BodyModel& b, const VectorXd& e) {
  BodyInertia r;
  const int nm = b.nm;
  r.s = b.mass * b.r_qc;
  r.I = b.I_qR;
  r.A = b.alpha.transpose();
  r.H = b.h.transpose();
  if (nm == 0) return r;
  r.s += b.alpha.transpose() * e;
  if (b.first_order)
    for (int i = 0; i < nm; ++i) {
      r.I += (b.M[i] + b.M[i].transpose()) * e(i);
      for (int k = 0; k < nm; ++k) r.H.col(k) += b.Y[i][k] * e(i);
    }
  if (b.second_order)
    for (int i = 0; i < nm; ++i)
      for (int k = 0; k < nm; ++k) r.I += b.P[i][k] * (e(i) * e(k));
  if (b.geometric_stiffness) {
    for (int a = 0; a < 3; ++a) {
      const VectorXd Ke = b.KG_linear[a] * e;
      r.s(a) += 0.5 * e.dot(Ke);
      r.A.row(a) += Ke.transpose();
      r.H.row(a) += (b.KG_angular[a] * e).transpose();
    }
    r.I += omega_dyadic(b, e, e);
  }
  r.I = 0.5 * (r.I + r.I.transpose());
  return r;
}

BodyInertiaRate body_inertia_rate(const BodyModel& b, const VectorXd& e, const VectorXd& ed) {
  BodyInertiaRate r;
  const int nm = b.nm;
  r.A = MatrixXd::Zero(3, nm);
  r.H = MatrixXd::Zero(3, nm);
  if (nm == 0) return r;
  if (b.first_order)
    for (int k = 0; k < nm; ++k) {
      r.I += (b.M[k] + b.M[k].transpose()) * ed(k);
      for (int l = 0; l < nm; ++l) r.H.col(l) += b.Y[k][l] * ed(k);
    }
  if (b.second_order)
    for (int k = 0; k < nm; ++k)
      for (int l = 0; l < nm; ++l) r.I += b.P[k][l] * (ed(k) * e(l) + e(k) * ed(l));
  if (b.geometric_stiffness) {
    for (int a = 0; a < 3; ++a) {
      r.A.row(a) = (b.KG_linear[a] * ed).transpose();
      r.H.row(a) += (b.KG_angular[a] * ed).transpose();
    }
    r.I += 2.0 * omega_dyadic(b, e, ed);  // K_c symmetric: d/dt eta^T K eta = 2 eta^T K eta_dot
  }
  r.I = 0.5 * (r.I + r.I.transpose());
  r.s = b.alpha.transpose() * ed;  // s_dot = A(eta) eta_dot
  if (b.geometric_stiffness)
    for (int a = 0; a < 3; ++a) r.s(a) += e.dot(b.KG_linear[a] * ed);
  return r;
}

VectorXd kinetic_energy_gradient(const BodyModel& b, const VectorXd& e, const Vec3& v, const Vec3& w,
                                 const VectorXd& ed) {
  const int nm = b.nm;
  if (nm == 0) return VectorXd();
  // d/deta_k of v.(w x s) = A_k . (v x w); the other terms per kept order.
  VectorXd dT = translational_coupling(b, e).transpose() * v.cross(w);
  if (b.first_order)
    for (int k = 0; k < nm; ++k) {
      dT(k) += w.dot(b.M[k] * w);  // 1/2 w.(M_k + M_k^T) w
      for (int l = 0; l < nm; ++l) dT(k) += w.dot(b.Y[k][l]) * ed(l);
    }
  if (b.second_order)
    for (int k = 0; k < nm; ++k)
      for (int l = 0; l < nm; ++l) dT(k) += 0.5 * w.dot((b.P[k][l] + b.P[l][k]) * w) * e(l);
  if (b.geometric_stiffness) {
    for (int a = 0; a < 3; ++a) {
      dT += v(a) * (b.KG_linear[a] * ed);   // v.(dA/deta_k eta_dot)
      dT += w(a) * (b.KG_angular[a] * ed);  // w.(dH/deta_k eta_dot)
    }
    for (int c = 0; c < 6; ++c) dT -= (w(kPairA[c]) * w(kPairB[c])) * (b.KG_omega[c] * e);
  }
  return dT;
}

}  // namespace fmbd::multibody
