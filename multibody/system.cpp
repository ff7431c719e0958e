// build_system: checks a SystemSpec and resolves names, tree order, kept
// modes, kept terms and the coordinate layout.
#include "multibody/system.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/errors.hpp"
#include "multibody/body_inertia.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/effective_stiffness.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/workspace.hpp"

namespace fmbd::multibody {
namespace {

void require_finite(const MatrixXd& a, const std::string& where) {
  if (!a.allFinite()) throw InputError(msg(where, ": expected finite numbers, found NaN or Inf"));
}

// The coordinates and velocities of a joint (nt translation and nr rotation
// axes for Axes).
struct JointSize {
  int nq = 0, nv = 0;
};
JointSize joint_size(JointType type, int nt, int nr) {
  switch (type) {
    case JointType::Locked: return {0, 0};
    case JointType::Axes: return {nt + nr, nt + nr};
    case JointType::Spherical: return {4, 3};
    case JointType::Free: return {7, 6};
  }
  return {};
}

// The file's /geometric_stiffness cases for the kept modes (body_inertia.hpp).
// Inertial cases the file lacks are zero; interface cases go to their interface.
void load_geometric_stiffness(const modes::ModalData& d, BodyModel& b) {
  const int nm = b.nm;
  if (nm == 0 || d.geometric_stiffness.empty()) return;
  b.KG_omega.assign(6, MatrixXd::Zero(nm, nm));
  b.KG_angular.assign(3, MatrixXd::Zero(nm, nm));
  b.KG_linear.assign(3, MatrixXd::Zero(nm, nm));
  using Kind = modes::GeometricStiffnessCase::Kind;
  for (const auto& c : d.geometric_stiffness) {
    const MatrixXd K = c.K.topLeftCorner(nm, nm);
    const MatrixXd Ks = 0.5 * (K + K.transpose());
    switch (c.kind) {
      case Kind::AngularVelocityProduct: b.KG_omega[omega_pair_index(c.a, c.b)] = Ks; break;
      case Kind::AngularAcceleration: b.KG_angular[c.a] = Ks; break;
      case Kind::LinearAcceleration: b.KG_linear[c.a] = Ks; break;
      case Kind::InterfaceForce:
      case Kind::InterfaceMoment: {
        const int k = b.interface_index(c.interface);
        FMBD_CHECK(k >= 0, c.name, " names an interface of the data");
        InterfaceModel& itf = b.interfaces[k];
        if (itf.KG_force.empty()) {
          itf.KG_force.assign(3, MatrixXd::Zero(nm, nm));
          itf.KG_moment.assign(3, MatrixXd::Zero(nm, nm));
        }
        (c.kind == Kind::InterfaceForce ? itf.KG_force : itf.KG_moment)[c.a] = Ks;
        break;
      }
    }
  }
}

// Keeps the first nm modes of the body's data: as read_modal_file validates them
// (modes/modal_validate.cpp: shapes, finite, symmetric, one inboard interface,
// geometric stiffness cases naming interfaces of the file) or rigid (NM = 0).
BodyModel make_body(const BodySpec& s, const std::string& units) {
  // build_system names the body (InputError::about); this names the file.
  const std::string where = s.source.empty() ? std::string("its data") : s.source;
  if (!s.data) throw InputError(msg(where, ": no modal or rigid data given"));
  const modes::ModalData& d = *s.data;
  if (!units.empty() && !d.units.empty() && d.units != units)
    throw InputError(msg(where, ": units '", d.units, "' differ from the scene's '", units,
                         "'; convert the file or the scene"));
  const int avail = d.num_modes();
  const int nm = s.modes_kept < 0 ? avail : s.modes_kept;
  if (nm > avail)
    throw InputError(msg(where, ": modes_kept = ", nm, " but the data hold only ", avail, " modes"));
  BodyModel b;
  b.name = s.name;
  b.source = s.source;
  b.mass = d.mass;
  b.r_qc = d.r_qc;
  b.I_qR = d.I_q;
  if (!(d.mass > 0) || !std::isfinite(d.mass))
    throw InputError(msg(where, ": /rigid/mass: expected a positive finite mass, found ", d.mass));
  require_finite(d.r_qc, where + ": /rigid/r_qc");
  require_finite(d.I_q, where + ": /rigid/I_q");
  b.nm = nm;
  auto rows = [&](const MatrixXd& a, int cols) -> MatrixXd {
    return nm == 0 ? MatrixXd::Zero(0, cols) : MatrixXd(a.topRows(nm));
  };
  auto square = [&](const MatrixXd& a) -> MatrixXd {
    return a.size() == 0 ? MatrixXd::Zero(nm, nm) : MatrixXd(a.topLeftCorner(nm, nm));
  };
  b.alpha = rows(d.alpha, 3);
  b.h = rows(d.h, 3);
  b.mu = square(d.modal_mass);
  b.K = square(d.modal_stiffness);
  b.D = square(d.modal_damping);
  if (s.damping_ratio) {
    if (s.damping_ratio->size() != nm)
      throw InputError(msg(where, ": damping_ratio: expected ", nm, " values (modes kept), found ",
                           s.damping_ratio->size()));
    require_finite(*s.damping_ratio, where + ": damping_ratio");
    // One ratio per shape means a ratio per eigenmode only when the shapes are
    // eigenvectors: a raw Craig-Bampton or residual-flexibility basis (full
    // modal stiffness) takes its damping from genmodes (/modes/modal_damping).
    const double k_scale = b.K.cwiseAbs().maxCoeff();
    const double off = (b.K - MatrixXd(b.K.diagonal().asDiagonal())).cwiseAbs().maxCoeff();
    if (off > 1e-9 * k_scale)
      throw InputError(msg(where, ": damping_ratio: expected a modal file whose /modes/modal_stiffness is diagonal ",
                           "(orthogonal modes), found off-diagonal entries up to ", off / k_scale,
                           " of the largest (a raw basis); give the damping in the component spec, which genmodes ",
                           "writes as /modes/modal_damping, or generate the set with basis: orthogonal"));
    b.D.setZero(nm, nm);
    // 2 zeta_i omega_i in the modes' own normalisation (Phi^T M_aug Phi = I, the
    // frequencies as generated), as genmodes writes /modes/modal_damping: for
    // augmented sets mu_ii < 1 (the outboard bodies carry the rest of the modal
    // mass), and 2 zeta sqrt(k_ii mu_ii) would give a ratio of about zeta sqrt(mu_ii).
    for (int i = 0; i < nm; ++i) {
      const double w = d.frequency_hz.size() > i && d.frequency_hz(i) > 0 ? 2 * M_PI * d.frequency_hz(i)
                                                                          : std::sqrt(std::max(0.0, b.K(i, i) / b.mu(i, i)));
      b.D(i, i) = 2.0 * (*s.damping_ratio)(i) * w;
    }
  }
  if (nm > 0 && static_cast<int>(d.M.size()) >= nm) b.M.assign(d.M.begin(), d.M.begin() + nm);
  // Y_ik and P_ik (i, k < nm) of the kept modes.
  auto pairs = [&](const auto& from, auto& to) {
    if (nm == 0 || static_cast<int>(from.size()) < nm) return;
    to.resize(nm);
    for (int i = 0; i < nm; ++i) to[i].assign(from[i].begin(), from[i].begin() + nm);
  };
  pairs(d.Y, b.Y);
  pairs(d.P, b.P);
  for (const auto& itf : d.interfaces) {
    InterfaceModel m;
    m.name = itf.name;
    m.position = itf.position;
    m.phi = rows(itf.phi, 3);
    m.phi_rot = rows(itf.phi_rot, 3);
    if (itf.role == "inboard") b.inboard = static_cast<int>(b.interfaces.size());
    b.interfaces.push_back(m);
  }
  b.rotary_first = d.first_includes_rotary;
  b.rotary_second = d.second_includes_rotary;
  load_geometric_stiffness(d, b);
  prepare_inertia_terms(b);
  for (InterfaceModel& itf : b.interfaces)
    itf.moves = b.nm > 0 && (!itf.phi.isZero(0) || !itf.phi_rot.isZero(0) || itf.has_stiffening());
  double Lc = b.r_qc.norm();
  for (const auto& itf : b.interfaces) Lc = std::max(Lc, itf.position.norm());
  b.characteristic_length = Lc;
  return b;
}

// Unit rotation axes of the joints from W to body i, in body i's axes at the
// initial configuration (rigid part of the kinematics).
std::vector<Vec3> chain_rotation_axes(const System& sys, int i) {
  // Rotations W->F of each joint and along its sequence, composed without deformation.
  std::vector<Mat3> R_WB(sys.bodies.size());
  std::vector<std::vector<Vec3>> axes_W(sys.bodies.size());
  for (int b = 0; b <= i; ++b) {
    const JointModel& j = sys.joints[b];
    const Mat3 R_WP = j.parent < 0 ? Mat3::Identity() : R_WB[j.parent];
    Mat3 R = R_WP * j.R_PF;
    const VectorXd q = sys.initial_q.segment(sys.layout.q_joint[b], j.nq);
    if (j.parent >= 0) axes_W[b] = axes_W[j.parent];
    switch (j.type) {
      case JointType::Locked: break;
      case JointType::Axes: {
        const int nt = static_cast<int>(j.translation_axes.size());
        for (size_t k = 0; k < j.rotation_axes.size(); ++k) {
          axes_W[b].push_back(R * j.rotation_axes[k]);
          R = R * rotation_exp(j.rotation_axes[k] * q(nt + static_cast<int>(k)));
        }
        break;
      }
      case JointType::Spherical:
      case JointType::Free: {
        for (int k = 0; k < 3; ++k) axes_W[b].push_back(R.col(k));
        R = R * quaternion_to_rotation(q.segment<4>(j.type == JointType::Free ? 3 : 0));
        break;
      }
    }
    R_WB[b] = R * j.R_BM.transpose();
  }
  std::vector<Vec3> out;
  for (const Vec3& a : axes_W[i]) out.push_back(R_WB[i].transpose() * a);
  return out;
}

// Orthonormal basis of the span of the axes (columns), rank by 1e-6.
MatrixXd span_basis(const std::vector<Vec3>& axes) {
  if (axes.empty()) return MatrixXd::Zero(3, 0);
  MatrixXd A(3, axes.size());
  for (size_t k = 0; k < axes.size(); ++k) A.col(k) = axes[k].normalized();
  Eigen::JacobiSVD<MatrixXd> svd(A, Eigen::ComputeFullU);
  int r = 0;
  for (int k = 0; k < svd.singularValues().size(); ++k)
    if (svd.singularValues()(k) > 1e-6 * svd.singularValues()(0)) ++r;
  return svd.matrixU().leftCols(r);
}

// Largest normalised first-order coupling over the angular velocities in span(A):
// |A^T (M_i + M_i^T) A| / sqrt(|I_qR| mu_ii) and |A^T Y_ik| / sqrt(mu_ii mu_kk).
double first_order_measure(const BodyModel& b, const MatrixXd& A) {
  double m = 0;
  const double I = b.I_qR.norm();
  for (int i = 0; i < static_cast<int>(b.M.size()); ++i) {
    const Mat3 S = b.M[i] + b.M[i].transpose();
    const double s = (A.transpose() * S * A).norm() / std::sqrt(std::max(I * b.mu(i, i), 1e-300));
    m = std::max(m, s);
  }
  for (int i = 0; i < static_cast<int>(b.Y.size()); ++i)
    for (int k = 0; k < static_cast<int>(b.Y[i].size()); ++k) {
      const double s = (A.transpose() * b.Y[i][k]).norm() /
                       std::sqrt(std::max(b.mu(i, i) * b.mu(k, k), 1e-300));
      m = std::max(m, s);
    }
  return m;
}

// The state at which the auto rules weigh the rates (kFirstOrderRateThreshold):
// the initial state, or the sample of [0, horizon] where the prescribed joint
// rates are largest. `known` is false when every rate is zero there.
State rate_state(const System& sys, double horizon, bool& known) {
  State x{0.0, sys.initial_q, sys.initial_u};
  apply_prescribed(sys, x.t, x.q, x.u);
  auto prescribed_rate = [&](const State& s) {
    double r = 0;
    for (size_t j = 0; j < sys.joints.size(); ++j)
      if (sys.joints[j].prescribed) r += s.u.segment(sys.layout.u_joint[j], sys.joints[j].nv).cwiseAbs().sum();
    return r;
  };
  double best = prescribed_rate(x);
  if (horizon > 0)
    for (int k = 1; k <= 200; ++k) {
      State y{horizon * k / 200.0, sys.initial_q, sys.initial_u};
      apply_prescribed(sys, y.t, y.q, y.u);
      const double r = prescribed_rate(y);
      if (r > best) best = r, x = y;
    }
  known = x.u.size() > 0 && x.u.cwiseAbs().maxCoeff() > 0;
  return x;
}

double first_modal_frequency(const BodyModel& b) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(0.5 * (b.K + b.K.transpose()), 0.5 * (b.mu + b.mu.transpose()),
                                                        Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(es.eigenvalues()(0), 0.0));
}

std::string children_of(const System& sys, int i) {
  std::vector<std::string> names;
  for (const JointModel& j : sys.joints)
    if (j.parent == i) names.push_back(sys.bodies[j.child].name);
  return join_names(names);
}

// Term selection (issue 11): first order by geometry and rates (guideline 3),
// second order kept with first order or with stiffening (the softening of P
// and the stiffening pair; first order alone leaves I_q(eta) linear in eta,
// indefinite for slender bodies), geometric stiffening when the softening or
// stiffening at the largest known rates is not negligible.
void resolve_terms(System& sys, const SystemSpec& spec, const std::vector<int>& spec_of) {
  const int nb = static_cast<int>(sys.bodies.size());
  bool rates_known = false;
  const State xr = rate_state(sys, spec.horizon, rates_known);
  Workspace ws(sys);
  update_kinematics(sys, ws, xr.t, xr.q, xr.u, false);
  std::vector<std::string> why(nb), why_stiff(nb);
  std::vector<TermChoice> sc(nb), gc(nb);
  std::vector<bool> has_second(nb);
  std::vector<double> w1(nb, 0.0);
  for (int i = 0; i < nb; ++i) {
    BodyModel& b = sys.bodies[i];
    const BodySpec& s = spec.bodies[spec_of[i]];
    const TermChoice fc = s.first_order.value_or(spec.first_order);
    sc[i] = s.second_order.value_or(spec.second_order);
    gc[i] = s.geometric_stiffness.value_or(spec.geometric_stiffness);
    const bool has_first = b.nm > 0 && !b.M.empty() && !b.Y.empty();
    has_second[i] = b.nm > 0 && !b.P.empty();
    if (b.nm == 0) {
      why[i] = "rigid (no modes)";
      continue;
    }
    w1[i] = first_modal_frequency(b);
    const double w_max = std::max(ws.frames[i].w_WB_B.norm(), 0.0);
    const double rate_ratio = w1[i] > 0 ? std::pow(w_max / w1[i], 2) : 0.0;
    if (fc == TermChoice::On) {
      if (!has_first) throw InputError::about("body", b.name, msg("first-order terms asked for, but the data have no /first/M and /first/Y"));
      b.first_order = true;
      why[i] += "first order on (asked)";
    } else if (fc == TermChoice::Off) {
      why[i] += "first order off (asked)";
    } else if (!has_first) {
      why[i] += "first order off (auto: the data have none)";
    } else {
      const MatrixXd A = span_basis(chain_rotation_axes(sys, i));
      const double meas = first_order_measure(b, A);
      if (A.cols() < 2) {
        why[i] += msg("first order off (auto: the chain to ground rotates about ", A.cols() == 0 ? "no axis" : "one axis",
                      ", planar motion, Eqs. 37-38");
        if (meas > kFirstOrderAutoThreshold) why[i] += msg("; note: coupling about that axis is ", meas, ", set on to keep it");
        why[i] += ")";
      } else if (meas <= kFirstOrderAutoThreshold) {
        why[i] += msg("first order off (auto: nonplanar rotation but planar modes, coupling ", meas, " <= ",
                      kFirstOrderAutoThreshold, ")");
      } else if (!rates_known) {
        b.first_order = true;
        why[i] += msg("first order on (auto: rotation about non-parallel axes and nonplanar modes, coupling ", meas, " > ",
                      kFirstOrderAutoThreshold, "; the rates are not known ahead, the run starts at rest with no "
                      "prescribed motion, so the geometric rule alone decides)");
      } else if (rate_ratio <= kFirstOrderRateThreshold) {
        why[i] += msg("first order off (auto: nonplanar rotation and modes, coupling ", meas, ", but slow: (w_max/w_1)^2 = ",
                      rate_ratio, " <= ", kFirstOrderRateThreshold, ", guideline 3)");
      } else {
        b.first_order = true;
        why[i] += msg("first order on (auto: rotation about non-parallel axes, nonplanar modes, coupling ", meas, " > ",
                      kFirstOrderAutoThreshold, ", and (w_max/w_1)^2 = ", rate_ratio, " > ", kFirstOrderRateThreshold, ")");
      }
    }
    if (gc[i] == TermChoice::On && !b.has_geometric_data())
      throw InputError::about("body", b.name, msg("geometric stiffness asked for, but ",
                           b.source.empty() ? "the data have" : b.source + " has",
                           " no /geometric_stiffness; regenerate it with genmodes (mode set option geometric_stiffness: true)"));
  }
  // Geometric stiffening: explicit choices, then the auto candidates measured
  // at the rate state with their second-order terms on (the softening is real).
  std::vector<int> candidates;
  for (int i = 0; i < nb; ++i) {
    BodyModel& b = sys.bodies[i];
    if (b.nm == 0) continue;
    if (gc[i] == TermChoice::On) {
      b.geometric_stiffness = true;
      why_stiff[i] = "geometric stiffening on (asked)";
    } else if (gc[i] == TermChoice::Off) {
      why_stiff[i] = "geometric stiffening off (asked)";
    } else if (!b.has_geometric_data()) {
      why_stiff[i] = "geometric stiffening off (auto: the data have no /geometric_stiffness)";
    } else if (!rates_known && sys.gravity_W.squaredNorm() == 0) {
      why_stiff[i] = "geometric stiffening off (auto: at rest, no prescribed motion, no gravity: no inertial load at the "
                     "start; the validity monitor checks the stiffness margin during the run)";
    } else {
      candidates.push_back(i);
    }
  }
  if (!candidates.empty()) {
    System off = sys, on = sys;
    for (int i : candidates) {
      off.bodies[i].second_order = on.bodies[i].second_order = has_second[i];
      on.bodies[i].geometric_stiffness = true;
    }
    Workspace w_off(off), w_on(on);
    for (int i : candidates) {
      const MatrixXd K_off = effective_modal_stiffness(off, w_off, i, xr.t, xr.q, xr.u);
      const MatrixXd K_on = effective_modal_stiffness(on, w_on, i, xr.t, xr.q, xr.u);
      const BodyModel& b = sys.bodies[i];
      const double soft = relative_to_first_stiffness(b, K_off - b.K);
      const double stiff = relative_to_first_stiffness(b, K_on - K_off);
      const std::string at = rates_known ? msg("at t = ", xr.t, ", the largest known rates") : "at the initial state (gravity)";
      if (std::max(soft, stiff) > kStiffeningAutoFraction) {
        sys.bodies[i].geometric_stiffness = true;
        why_stiff[i] = msg("geometric stiffening on (auto: ", at, ", softening ", soft, " and stiffening ", stiff,
                           " of the first modal stiffness, > ", kStiffeningAutoFraction, ")");
      } else {
        why_stiff[i] = msg("geometric stiffening off (auto: ", at, ", softening ", soft, " and stiffening ", stiff,
                           " of the first modal stiffness, <= ", kStiffeningAutoFraction, ")");
      }
    }
  }
  for (int i = 0; i < nb; ++i) {
    BodyModel& b = sys.bodies[i];
    TermReport::Entry e;
    e.body = b.name;
    if (b.nm > 0) {
      if (sc[i] == TermChoice::On) {
        if (!has_second[i]) throw InputError::about("body", b.name, msg("second-order terms asked for, but the data have no /second/P"));
        b.second_order = true;
        why[i] += "; second order on (asked)";
      } else if (sc[i] == TermChoice::Off) {
        why[i] += "; second order off (asked)";
      } else if (!has_second[i]) {
        why[i] += "; second order off (auto: the data have none)";
      } else if (b.geometric_stiffness) {
        b.second_order = true;
        why[i] += "; second order on (auto: paired with the geometric stiffening, softening and stiffening together, Sec. IV.C)";
      } else if (b.first_order) {
        b.second_order = true;
        why[i] += "; second order on (auto: kept with the first-order terms, without which I_q(eta) is linear in eta and "
                  "turns indefinite for slender bodies)";
      } else {
        why[i] += "; second order off (auto: the body's own softening terms left out until geometric stiffening is "
                  "paired with them, Sec. IV.B-C)";
      }
      why[i] += "; " + why_stiff[i];
      if (b.first_order && !b.second_order)
        sys.terms.warnings.push_back(msg(
            "WARNING: body '", b.name, "': first-order terms without second-order ones: I_q(eta) = I_qR + sum (M_i + "
            "M_i^T) eta_i is then linear in eta, and for a slender body its smallest eigenvalue (about the long axis) "
            "turns negative at modest deflections, making the mass matrix indefinite; keep second order on"));
      if (b.geometric_stiffness && !b.second_order)
        sys.terms.warnings.push_back(msg("WARNING: body '", b.name, "': geometric stiffening without the second-order "
                                         "(softening) terms overestimates the stiffness of rotating bodies"));
      const std::string kids = children_of(sys, i);
      if (!kids.empty() && !chain_rotation_axes(sys, i).empty())
        why[i] += msg("; softening from the outboard bodies (", kids, ") is present whatever the second-order setting: ",
                      "they ride the deformed nodes, so their inertial loads soften the modes",
                      b.geometric_stiffness ? ", and the stiffening they cause is kept" : ", with no stiffening to balance it");
      why[i] += msg("; rotary terms in first/second-order integrals: ", b.rotary_first ? "yes" : "no", "/",
                    b.rotary_second ? "yes" : "no", " (the file's includes_rotary_terms)");
    }
    if (!b.first_order) { b.M.clear(); b.Y.clear(); }
    if (!b.second_order) b.P.clear();
    prepare_inertia_terms(b);
    e.first_order = b.first_order;
    e.second_order = b.second_order;
    e.geometric_stiffness = b.geometric_stiffness;
    e.reason = why[i];
    sys.terms.entries.push_back(e);
  }
}

template <class Named>
int index_by_name(const std::vector<Named>& items, const std::string& n) {
  for (size_t k = 0; k < items.size(); ++k)
    if (items[k].name == n) return static_cast<int>(k);
  return -1;
}

}  // namespace

int BodyModel::interface_index(const std::string& n) const { return index_by_name(interfaces, n); }
int System::body_index(const std::string& n) const { return index_by_name(bodies, n); }
int System::joint_index(const std::string& n) const { return index_by_name(joints, n); }

std::string TermReport::text() const {
  std::string s;
  for (const auto& e : entries) s += e.body + ": " + e.reason + "\n";
  for (const auto& w : warnings) s += w + "\n";
  return s;
}

std::shared_ptr<modes::ModalData> rigid_body_data(const std::string& name, double mass, const Vec3& r_qc,
                                                  const Mat3& I_q,
                                                  const std::vector<std::pair<std::string, Vec3>>& outboard) {
  auto d = std::make_shared<modes::ModalData>();
  d->body = name;
  d->mode_set = "rigid";
  d->mass = mass;
  d->r_qc = r_qc;
  d->I_q = I_q;
  auto add = [&](const std::string& name, const char* role, const Vec3& position) {
    modes::Interface f;
    f.name = name;
    f.role = role;
    f.position = position;
    f.phi = MatrixXd::Zero(0, 3);
    f.phi_rot = MatrixXd::Zero(0, 3);
    d->interfaces.push_back(f);
  };
  add("q", "inboard", Vec3::Zero());
  for (const auto& [n, p] : outboard) add(n, "outboard", p);
  return d;
}

System build_system(const SystemSpec& spec) {
  const int nb = static_cast<int>(spec.bodies.size());
  if (nb == 0) throw InputError("scene: expected at least one body, found none");
  std::map<std::string, int> body_of;
  for (int i = 0; i < nb; ++i) {
    const auto& n = spec.bodies[i].name;
    if (n.empty()) throw InputError(msg("bodies[", i, "]: expected a name"));
    if (body_of.count(n)) throw InputError::about("body", n, "defined twice");
    body_of[n] = i;
  }
  // One inboard joint per body.
  std::vector<int> joint_of(nb, -1);
  for (int k = 0; k < static_cast<int>(spec.joints.size()); ++k) {
    const JointSpec& j = spec.joints[k];
    auto it = body_of.find(j.child_body);
    if (it == body_of.end())
      throw InputError::about("joint", j.name, msg("child body '", j.child_body, "' is not a body of the scene"));
    if (joint_of[it->second] >= 0)
      throw InputError::about("joint", j.name, msg("body '", j.child_body, "' already has inboard joint '",
                           spec.joints[joint_of[it->second]].name, "' (a tree has one per body)"));
    joint_of[it->second] = k;
    if (!j.parent_body.empty() && !body_of.count(j.parent_body))
      throw InputError::about("joint", j.name, msg("parent body '", j.parent_body, "' is not a body of the scene"));
  }
  for (int i = 0; i < nb; ++i)
    if (joint_of[i] < 0) throw InputError::about("body", spec.bodies[i].name, msg("no joint has it as child"));
  // Tree order: repeatedly take bodies whose parent is placed (W first).
  std::vector<int> order, placed(nb, -1);
  for (bool progress = true; progress && static_cast<int>(order.size()) < nb;) {
    progress = false;
    for (int i = 0; i < nb; ++i) {
      if (placed[i] >= 0) continue;
      const std::string& p = spec.joints[joint_of[i]].parent_body;
      if (p.empty() || placed[body_of[p]] >= 0) {
        placed[i] = static_cast<int>(order.size());
        order.push_back(i);
        progress = true;
      }
    }
  }
  if (static_cast<int>(order.size()) < nb) {
    std::vector<std::string> names;
    for (int i = 0; i < nb; ++i)
      if (placed[i] < 0) names.push_back(spec.bodies[i].name);
    throw InputError(
        msg("joints: loop in the tree: bodies ", join_names(names), " never connect to the inertial frame"));
  }
  System sys;
  sys.units = spec.units;
  sys.gravity_W = spec.gravity_W;
  sys.dynamics = spec.dynamics;
  require_finite(spec.gravity_W, "gravity");
  for (int i : order) {
    try {
      sys.bodies.push_back(make_body(spec.bodies[i], spec.units));
    } catch (const InputError& e) {
      if (!e.subject().kind.empty()) throw;
      throw InputError::about("body", spec.bodies[i].name, e.what());
    }
  }
  // Joints in tree order.
  Layout& L = sys.layout;
  for (int n = 0; n < nb; ++n) {
    const JointSpec& s = spec.joints[joint_of[order[n]]];
    JointModel j;
    j.name = s.name;
    j.type = s.type;
    j.child = n;
    j.parent = s.parent_body.empty() ? -1 : placed[body_of[s.parent_body]];
    if (j.parent >= 0) {
      j.parent_interface = sys.bodies[j.parent].interface_index(s.parent_interface);
      if (j.parent_interface < 0) {
        const std::string known = join_names(sys.bodies[j.parent].interfaces, [](const auto& itf) { return itf.name; });
        throw InputError::about("joint", s.name, msg("body '", s.parent_body, "' has no interface '", s.parent_interface,
                             "' (it has: ", known, ")"));
      }
    }
    auto unit = [&](const std::vector<Vec3>& ax, const char* field) {
      std::vector<Vec3> out;
      for (const Vec3& a : ax) {
        require_finite(a, msg("joint '", s.name, "': ", field));
        if (a.norm() < 1e-12) throw InputError::about("joint", s.name, msg(field, ": expected nonzero axes"));
        out.push_back(a.normalized());
      }
      return out;
    };
    if (s.type == JointType::Axes) {
      j.translation_axes = unit(s.translation_axes, "translation_axes");
      j.rotation_axes = unit(s.rotation_axes, "rotation_axes");
    } else if (!s.translation_axes.empty() || !s.rotation_axes.empty()) {
      throw InputError::about("joint", s.name, msg("axes are only for revolute/Euler/translation joints"));
    }
    const int nt = static_cast<int>(j.translation_axes.size()), nr = static_cast<int>(j.rotation_axes.size());
    const JointSize size = joint_size(j.type, nt, nr);
    j.nq = size.nq;
    j.nv = size.nv;
    require_finite(s.p_WF, msg("joint '", s.name, "': position"));
    require_finite(s.R_PF, msg("joint '", s.name, "': R_PF"));
    require_finite(s.R_BM, msg("joint '", s.name, "': R_BM"));
    for (const Mat3* R : {&s.R_PF, &s.R_BM})
      if ((R->transpose() * *R - Mat3::Identity()).norm() > 1e-9 || R->determinant() < 0)
        throw InputError::about("joint", s.name, msg("expected a proper rotation matrix for the joint frame"));
    j.p_WF = s.p_WF;
    j.R_PF = s.R_PF;
    j.R_BM = s.R_BM;
    if (s.prescribed && j.nq != j.nv)
      throw InputError::about("joint", s.name, msg("prescribed motion is for locked/revolute/Euler/translation joints"));
    j.prescribed = s.prescribed;
    sys.joints.push_back(j);
  }
  // Layout and initial values.
  L.q_joint.resize(nb); L.u_joint.resize(nb); L.q_eta.resize(nb); L.u_eta.resize(nb);
  for (int n = 0; n < nb; ++n) {
    L.q_joint[n] = L.nq; L.nq += sys.joints[n].nq;
    L.u_joint[n] = L.nv; L.nv += sys.joints[n].nv;
    L.q_eta[n] = L.nq; L.nq += sys.bodies[n].nm;
    L.u_eta[n] = L.nv; L.nv += sys.bodies[n].nm;
  }
  sys.initial_q = VectorXd::Zero(L.nq);
  sys.initial_u = VectorXd::Zero(L.nv);
  // A given initial value (q0, u0, eta0, eta_dot0) replaces the default in `to`.
  auto initial = [](const VectorXd& given, auto&& to, const char* kind, const std::string& name, const char* field) {
    if (given.size() == 0) return;
    if (given.size() != to.size())
      throw InputError::about(kind, name, msg(field, ": expected ", to.size(), " values, found ", given.size()));
    require_finite(given, msg(kind, " '", name, "': ", field));
    to = given;
  };
  for (int n = 0; n < nb; ++n) {
    const JointSpec& s = spec.joints[joint_of[order[n]]];
    const BodySpec& bs = spec.bodies[order[n]];
    const JointModel& j = sys.joints[n];
    auto q = sys.initial_q.segment(L.q_joint[n], j.nq);
    if (j.type == JointType::Spherical) q(0) = 1;
    if (j.type == JointType::Free) q(3) = 1;
    initial(s.q0, q, "joint", s.name, "q0");
    initial(s.u0, sys.initial_u.segment(L.u_joint[n], j.nv), "joint", s.name, "u0");
    const int nm = sys.bodies[n].nm;
    initial(bs.eta0, sys.initial_q.segment(L.q_eta[n], nm), "body", bs.name, "eta0");
    initial(bs.eta_dot0, sys.initial_u.segment(L.u_eta[n], nm), "body", bs.name, "eta_dot0");
  }
  normalize_quaternions(sys, sys.initial_q);
  for (int n = 0; n < nb; ++n) {
    const JointModel& j = sys.joints[n];
    for (int k = 0; k < j.nv; ++k)
      if (!j.prescribed) L.free_dofs.push_back(L.u_joint[n] + k);
    for (int k = 0; k < sys.bodies[n].nm; ++k) L.free_dofs.push_back(L.u_eta[n] + k);
  }
  std::sort(L.free_dofs.begin(), L.free_dofs.end());
  // Loads.
  for (const auto& l : spec.joint_loads) {
    JointLoadModel m;
    m.name = l.name;
    m.joint = sys.joint_index(l.joint);
    if (m.joint < 0) throw InputError::about("load", l.name, msg("joint '", l.joint, "' is not a joint of the scene"));
    if (l.direction.size() != sys.joints[m.joint].nv)
      throw InputError::about("load", l.name, msg("direction: expected ", sys.joints[m.joint].nv,
                           " values (the joint's DOFs), found ", l.direction.size()));
    require_finite(l.direction, msg("load '", l.name, "': direction"));
    m.direction = l.direction;
    m.profile = l.profile ? l.profile : Profile([](double) { return 1.0; });
    sys.joint_loads.push_back(m);
  }
  for (const auto& l : spec.node_loads) {
    NodeLoadModel m;
    m.name = l.name;
    m.body = sys.body_index(l.body);
    if (m.body < 0) throw InputError::about("load", l.name, msg("body '", l.body, "' is not a body of the scene"));
    m.interface = sys.bodies[m.body].interface_index(l.interface);
    if (m.interface < 0)
      throw InputError::about("load", l.name, msg("body '", l.body, "' has no interface '", l.interface, "'"));
    require_finite(l.force, msg("load '", l.name, "': force"));
    require_finite(l.torque, msg("load '", l.name, "': torque"));
    m.force = l.force;
    m.torque = l.torque;
    m.frame = l.frame;
    m.profile = l.profile ? l.profile : Profile([](double) { return 1.0; });
    sys.node_loads.push_back(m);
  }
  resolve_terms(sys, spec, order);
  return sys;
}

}  // namespace fmbd::multibody
