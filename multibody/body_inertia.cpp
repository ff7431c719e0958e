// The eta-dependent inertia of a flexible body (see body_inertia.hpp). The
// integrals are stacked once (prepare_inertia_terms) so that every sum over
// modes below is one matrix-vector product.
#include "multibody/body_inertia.hpp"

#include "core/errors.hpp"

namespace fmbd::multibody {
namespace {

// (a, b) of KG_omega[c]: xx, yy, zz, xy, yz, xz.
constexpr int kPairA[6] = {0, 1, 2, 0, 1, 0};
constexpr int kPairB[6] = {0, 1, 2, 1, 2, 2};
// Row blocks of KG_stack: KG_omega 0-5, KG_angular 6-8, KG_linear 9-11.
constexpr int kAngular = 6, kLinear = 9;

using Vec9 = Eigen::Matrix<double, 9, 1>;
Mat3 unvec(const Vec9& v) { return Eigen::Map<const Mat3>(v.data()); }

bool has_first(const BodyModel& b) { return b.first_order && b.M_stack.cols() == b.nm && b.nm > 0; }
bool has_second(const BodyModel& b) { return b.second_order && b.P_stack.cols() == b.nm && b.nm > 0; }
bool has_stiffening(const BodyModel& b) { return b.geometric_stiffness && b.KG_stack.cols() == b.nm && b.nm > 0; }

// Rows [c NM, (c+1) NM) of a stacked product.
Eigen::Map<const VectorXd> block(const VectorXd& v, int c, int nm) { return {v.data() + c * nm, nm}; }

// dI of the angular-velocity cases: 1/2 w.dI w = -1/2 sum_c w_a w_b eta^T K_c eta,
// from the bilinear values q_c = e1^T K_c e2.
Mat3 omega_dyadic(const double* qc) {
  Mat3 D = Mat3::Zero();
  for (int c = 0; c < 6; ++c) {
    const int a = kPairA[c], d = kPairB[c];
    if (a == d) {
      D(a, a) -= qc[c];
    } else {
      D(a, d) -= 0.5 * qc[c];
      D(d, a) -= 0.5 * qc[c];
    }
  }
  return D;
}

void size_like(const BodyModel& b, BodyInertia& r) {
  r.A.resize(3, b.nm);
  r.H.resize(3, b.nm);
}
void size_like(const BodyModel& b, BodyInertiaRate& r) {
  r.A.resize(3, b.nm);
  r.H.resize(3, b.nm);
}

// P_stack e and P_stack ed, KG_stack e and KG_stack ed (ed may be null).
void stack_products(const BodyModel& b, const ConstVecRef& e, const VectorXd* ed, InertiaScratch& s) {
  if (has_second(b)) {
    s.Pe.noalias() = b.P_stack * e;
    if (ed) s.Ped.noalias() = b.P_stack * *ed;
  }
  if (has_stiffening(b)) {
    s.KGe.noalias() = b.KG_stack * e;
    if (ed) s.KGed.noalias() = b.KG_stack * *ed;
  }
}

void inertia_from(const BodyModel& b, const ConstVecRef& e, const InertiaScratch& s, BodyInertia& r) {
  const int nm = b.nm;
  r.s = b.mass * b.r_qc;
  r.I = b.I_qR;
  r.A = b.alpha.transpose();
  r.H = b.h.transpose();
  if (nm == 0) return;
  r.s.noalias() += b.alpha.transpose() * e;
  if (has_first(b)) {
    r.I += unvec(b.M_stack * e);  // sum (M_i + M_i^T) eta_i
    for (int a = 0; a < 3; ++a) r.H.row(a).noalias() += (b.Y_axis[a].transpose() * e).transpose();
  }
  if (has_second(b)) r.I += unvec(Eigen::Map<const MatrixXd>(s.Pe.data(), 9, nm) * e);  // sum P_ik eta_i eta_k
  if (has_stiffening(b)) {
    double qc[6];
    for (int c = 0; c < 6; ++c) qc[c] = e.dot(block(s.KGe, c, nm));
    for (int a = 0; a < 3; ++a) {
      const auto Ke = block(s.KGe, kLinear + a, nm);
      r.s(a) += 0.5 * e.dot(Ke);
      r.A.row(a) += Ke.transpose();
      r.H.row(a) += block(s.KGe, kAngular + a, nm).transpose();
    }
    r.I += omega_dyadic(qc);
  }
  r.I = 0.5 * (r.I + r.I.transpose()).eval();
}

void rate_from(const BodyModel& b, const ConstVecRef& e, const VectorXd& ed, const InertiaScratch& s,
               BodyInertiaRate& r) {
  const int nm = b.nm;
  r.I.setZero();
  r.A.setZero();
  r.H.setZero();
  r.s.setZero();
  if (nm == 0) return;
  r.s.noalias() = b.alpha.transpose() * ed;  // s_dot = A(eta) eta_dot
  if (has_first(b)) {
    r.I += unvec(b.M_stack * ed);
    for (int a = 0; a < 3; ++a) r.H.row(a).noalias() += (b.Y_axis[a].transpose() * ed).transpose();
  }
  if (has_second(b)) {
    const Eigen::Map<const MatrixXd> Pe(s.Pe.data(), 9, nm), Ped(s.Ped.data(), 9, nm);
    Vec9 Id = Pe * ed;  // sum P_ik (eta_dot_i eta_k + eta_i eta_dot_k)
    Id.noalias() += Ped * e;
    r.I += unvec(Id);
  }
  if (has_stiffening(b)) {
    double qc[6];
    for (int c = 0; c < 6; ++c) qc[c] = 2.0 * e.dot(block(s.KGed, c, nm));  // K_c symmetric
    for (int a = 0; a < 3; ++a) {
      const auto Ked = block(s.KGed, kLinear + a, nm);
      r.A.row(a) = Ked.transpose();
      r.H.row(a) += block(s.KGed, kAngular + a, nm).transpose();
      r.s(a) += e.dot(Ked);
    }
    r.I += omega_dyadic(qc);
  }
  r.I = 0.5 * (r.I + r.I.transpose()).eval();
}

// dT/deta with A = the translational coupling at eta (inertia_from's r.A).
void gradient_from(const BodyModel& b, const Vec3& v, const Vec3& w, const VectorXd& ed,
                   const MatrixXd& A, const InertiaScratch& s, Eigen::Ref<VectorXd> dT) {
  const int nm = b.nm;
  if (nm == 0) return;
  dT.noalias() = A.transpose() * v.cross(w);  // d/deta_k of v.(w x s) = A_k . (v x w)
  Vec9 ww;
  Eigen::Map<Mat3>(ww.data()) = w * w.transpose();
  if (has_first(b)) {
    dT.noalias() += 0.5 * (b.M_stack.transpose() * ww);  // w.M_k w = 1/2 w.(M_k + M_k^T) w
    for (int a = 0; a < 3; ++a) dT.noalias() += w(a) * (b.Y_axis[a] * ed);  // sum_l w.Y_kl eta_dot_l
  }
  if (has_second(b))  // sum_l 1/2 w.(P_kl + P_lk) w eta_l = vec(w w^T) . (P_stack eta)_k
    dT.noalias() += Eigen::Map<const MatrixXd>(s.Pe.data(), 9, nm).transpose() * ww;
  if (has_stiffening(b)) {
    for (int a = 0; a < 3; ++a) {
      dT += v(a) * block(s.KGed, kLinear + a, nm);   // v.(dA/deta_k eta_dot)
      dT += w(a) * block(s.KGed, kAngular + a, nm);  // w.(dH/deta_k eta_dot)
    }
    for (int c = 0; c < 6; ++c) dT -= (w(kPairA[c]) * w(kPairB[c])) * block(s.KGe, c, nm);
  }
}

}  // namespace

int omega_pair_index(int a, int b) {
  if (a > b) std::swap(a, b);
  for (int c = 0; c < 6; ++c)
    if (kPairA[c] == a && kPairB[c] == b) return c;
  return -1;
}

void prepare_inertia_terms(BodyModel& b) {
  const int nm = b.nm;
  b.M_stack.resize(0, 0);
  b.Y_axis.clear();
  b.P_stack.resize(0, 0);
  b.KG_stack.resize(0, 0);
  if (nm == 0) return;
  if (static_cast<int>(b.M.size()) == nm && static_cast<int>(b.Y.size()) == nm) {
    b.M_stack.resize(9, nm);
    for (int i = 0; i < nm; ++i) Eigen::Map<Mat3>(b.M_stack.col(i).data()) = b.M[i] + b.M[i].transpose();
    b.Y_axis.assign(3, MatrixXd(nm, nm));
    for (int i = 0; i < nm; ++i)
      for (int k = 0; k < nm; ++k)
        for (int a = 0; a < 3; ++a) b.Y_axis[a](i, k) = b.Y[i][k](a);
  }
  if (static_cast<int>(b.P.size()) == nm) {
    b.P_stack.resize(9 * nm, nm);
    for (int i = 0; i < nm; ++i)
      for (int k = 0; k < nm; ++k) {
        const Mat3 S = 0.25 * (b.P[i][k] + b.P[i][k].transpose() + b.P[k][i] + b.P[k][i].transpose());
        Eigen::Map<Mat3>(b.P_stack.col(k).data() + 9 * i) = S;
      }
  }
  if (b.has_geometric_data()) {
    b.KG_stack.resize(12 * nm, nm);
    for (int c = 0; c < 6; ++c) b.KG_stack.middleRows(c * nm, nm) = b.KG_omega[c];
    for (int a = 0; a < 3; ++a) {
      b.KG_stack.middleRows((kAngular + a) * nm, nm) = b.KG_angular[a];
      b.KG_stack.middleRows((kLinear + a) * nm, nm) = b.KG_linear[a];
    }
  }
}

void InertiaScratch::resize(int nm) {
  Pe.resize(9 * nm);
  Ped.resize(9 * nm);
  KGe.resize(12 * nm);
  KGed.resize(12 * nm);
  t.resize(nm);
}

BodyInertia body_inertia(const BodyModel& b, const VectorXd& e) {
  InertiaScratch s;
  s.resize(b.nm);
  stack_products(b, e, nullptr, s);
  BodyInertia r;
  size_like(b, r);
  inertia_from(b, e, s, r);
  return r;
}

void body_inertia_terms(const BodyModel& b, const ConstVecRef& e, const ConstVecRef& ed_ref, const Vec3& v,
                        const Vec3& w, BodyInertia& out, BodyInertiaRate& rate, Eigen::Ref<VectorXd> dT,
                        InertiaScratch& s) {
  if (out.A.cols() != b.nm || out.A.rows() != 3) size_like(b, out);
  if (rate.A.cols() != b.nm || rate.A.rows() != 3) size_like(b, rate);
  if (s.t.size() != b.nm) s.resize(b.nm);
  s.t = ed_ref;  // a plain vector for the products
  stack_products(b, e, &s.t, s);
  inertia_from(b, e, s, out);
  rate_from(b, e, s.t, s, rate);
  gradient_from(b, v, w, s.t, out.A, s, dT);
}

}  // namespace fmbd::multibody
