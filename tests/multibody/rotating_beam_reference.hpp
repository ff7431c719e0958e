#pragma once
// Test helper: independent reference models of a uniform rotating cantilever,
// for the geometric (centrifugal) stiffening tests of the multibody engine.
// Depends only on Eigen and the standard library; shares no code with the
// engine, fem/ or modes/ (its own Hermite elements, its own closed-form
// cantilever modes and Gauss quadrature).
//
// ---------------------------------------------------------------- the model
// A uniform Euler-Bernoulli beam (length L, line mass rhoA, bending stiffness
// EI, the same in both planes) lies radially in a hub frame that spins at
// Omega(t) about an axis normal to the beam. Its root is clamped at hub radius
// R (spin axis to root); x in [0, L] is measured from the root along the beam,
// so a section sits at radius R + x. Optional tip body: a point mass m_t on a
// rigid massless link of length e continuing the beam axis beyond the tip
// (e = 0: a point mass at the tip).
//
// Deflections, in the rotating frame: w(x, t) flapwise, out of the plane of
// rotation (along the spin axis); v(x, t) lead-lag, in the plane of rotation,
// positive in the sense of rotation. The beam is inextensible: a section moves
// radially inward only by the foreshortening s(x) = 1/2 int_0^x v'^2 (or w'^2),
// which is second order. With the centrifugal potential -1/2 dm Omega^2 r_perp^2
// expanded to second order, the work of the steady centrifugal load on the
// foreshortening is 1/2 int N v'^2 dx with the exact axial tension
//
//   N(x) = Omega^2 N1(x),
//   N1(x) = rhoA [R (L - x) + (L^2 - x^2)/2] + m_t (R + L + e)   (per unit Omega^2).
//
// The linearised equations about the steady spin (small deflections, Omega(t)
// prescribed) are then
//
//   flap:  rhoA w_tt + (EI w'')'' - (N w')'                 = 0,
//   lag:   rhoA v_tt + (EI v'')'' - (N v')' - rhoA Omega^2 v = -rhoA Omega_dot (R + x),
//
// clamped at x = 0 (w = w' = 0); at x = L the free-end conditions carry the tip
// body. Let u_t = v(L) + e v'(L) be the tip mass's lateral displacement and
// t = (1, e) its row on (v(L), v'(L)). The tip body adds
//   kinetic energy    1/2 m_t u_t_dot^2                           (both planes),
//   rotational spring 1/2 m_t Omega^2 (R + L + e) e v'(L)^2        (both planes:
//                     the link's own foreshortening e v'^2/2 under its tension),
//   lag softening     -1/2 m_t Omega^2 u_t^2                       (lag only),
//   lag Euler load    -m_t Omega_dot (R + L + e) u_t               (lag only).
// The lag softening -rhoA Omega^2 v is the growth of the radius r_perp of a
// section displaced sideways in the plane of rotation; flapwise displacement is
// parallel to the spin axis and does not change r_perp.
//
// What is neglected: the axial (stretching) motion and its coupling with
// bending beyond the centrifugal tension N (axial elasticity, the axial
// vibration modes); the Coriolis forces 2 Omega x (velocity), whose lag
// component needs an axial velocity (here only the second-order foreshortening
// rate, so the term is of third order in the energy); the radial component of
// the Euler force rhoA Omega_dot v, acting on the second-order foreshortening;
// shear deformation and rotary inertia (Euler-Bernoulli); the tip body's
// rotary inertia; gravity; damping. This is the standard linear stiffened
// model (the one Kane, Ryan & Banerjee 1987, J. Guidance, Control, and Dynamics
// 10(2):139-151, showed a modal formulation needs): its potential energy is
// exact to second order in the deflections for a prescribed spin, so its
// linearisation is exact, and it is what a linear modal engine with geometric
// stiffening is meant to reproduce. Dropping K_G (below) gives the
// conventional model that keeps the softening only and diverges once Omega
// exceeds the first lead-lag bending frequency.
//
// In this model the flap and lag operators differ only by -Omega^2 times the
// mass operator (the softening of the beam and of the tip mass is Omega^2 times
// their mass), so omega_lag^2 = omega_flap^2 - Omega^2 exactly, for every mode,
// hub radius and tip body, in the continuum and in both discretisations below.
//
// ---------------------------------------------------------------- discretisations
// frequencies(): Hermite cubic elements of equal length, consistent mass,
// element matrices by 4-point Gauss (exact: the integrands are polynomials of
// degree <= 6), K_e = int EI H''^T H'', K_G,e = int N1 H'^T H', M_e = int rhoA
// H^T H; the generalised symmetric eigenproblem [K + Omega^2 (K_G - S)] x =
// omega^2 M x is solved densely (S = M for lag, 0 for flap, plus the tip terms).
//
// ritz_model() / spin_up(): assumed modes q_i with the clamped-free
// (Omega = 0) cantilever shapes phi_i (roots of 1 + cos(lambda) cosh(lambda) = 0),
// mass-normalised over the beam, v = sum phi_i q_i, and
//
//   mu q'' + [K + Omega(t)^2 (K_G - mu_soft)] q = -Omega_dot(t) b,
//
//   mu_ik   = int rhoA phi_i phi_k dx + m_t t_i t_k    (t_i = phi_i(L) + e phi_i'(L)),
//   K_ik    = EI int phi_i'' phi_k'' dx = delta_ik (lambda_i / L)^4 EI / rhoA,
//   K_G,ik  = int N1 phi_i' phi_k' dx + m_t (R + L + e) e phi_i'(L) phi_k'(L),
//   mu_soft = mu (lag; 0 for flap),
//   b_i     = int rhoA (R + x) phi_i dx + m_t (R + L + e) t_i,
//
// integrals by 8-point Gauss-Legendre on 64 panels. The cantilever shapes
// satisfy the free-end conditions of the stiffened problem when N(L) = 0 (no
// tip mass), and the Ritz frequencies converge from above.
//
// Units: any consistent set (SI in the Kane case: m, kg/m, N m^2, rad/s).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotbeam {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The uniform rotating cantilever (see the header comment for the symbols).
struct RotatingBeam {
  double L = 1.0;           ///< length
  double rhoA = 1.0;        ///< line mass
  double EI = 1.0;          ///< bending stiffness, both planes
  double R = 0.0;           ///< hub radius: spin axis to the clamped root
  double tip_mass = 0.0;    ///< m_t, a point mass
  double tip_offset = 0.0;  ///< e: the point mass sits at x = L + e on a rigid link

  /// sqrt(EI / (rhoA L^4)): omega = lambda * scale, Omega = Omega_bar * scale.
  double frequency_scale() const { return std::sqrt(EI / (rhoA * L * L * L * L)); }
  /// Axial tension per unit Omega^2 at x (exact, the N1 of the header).
  double tension_per_omega2(double x) const {
    return rhoA * (R * (L - x) + 0.5 * (L * L - x * x)) + tip_mass * (R + L + tip_offset);
  }
};

/// Flapwise: out of the plane of rotation; LeadLag: in it.
enum class Plane { Flap, LeadLag };

/// With or without the geometric stiffness K_G (Off: the softening-only model).
enum class Stiffening { On, Off };

// ---------------------------------------------------------------- closed forms and quadrature

/// n-th root (n = 1, 2, ...) of 1 + cos(l) cosh(l) = 0, by bisection of
/// cos(l) + 1/cosh(l) on [(n - 1/2) pi - 0.6, (n - 1/2) pi + 0.6].
inline double cantilever_root(int n) {
  auto f = [](double l) { return std::cos(l) + 1.0 / std::cosh(l); };
  double lo = (n - 0.5) * M_PI - 0.6, hi = (n - 0.5) * M_PI + 0.6;
  const bool f_lo_positive = f(lo) > 0;
  for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == f_lo_positive ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Unnormalised clamped-free shape phi(x) = cosh z - cos z - s (sinh z - sin z),
/// z = lambda x / L, s = (sinh l - sin l) / (cosh l + cos l); d = 0, 1, 2: the
/// value and the first two x-derivatives. cosh z - s sinh z is evaluated as
/// ((1 - s) e^z + (1 + s) e^-z) / 2 with 1 - s in closed form, so high modes
/// (cosh lambda ~ 1e26 at n = 20) lose no digits to cancellation.
inline double cantilever_shape(double lambda, double L, double x, int d) {
  const double beta = lambda / L, z = beta * x;
  const double el = std::exp(-lambda);
  const double s = (std::sinh(lambda) - std::sin(lambda)) / (std::cosh(lambda) + std::cos(lambda));
  // (1 - s) = (cos l + sin l + e^-l) / (cosh l + cos l); times e^z, scaled by e^-l
  const double one_minus_s_ez = (std::cos(lambda) + std::sin(lambda) + el) * 2.0 * std::exp(z - lambda) /
                                (1.0 + 2.0 * std::cos(lambda) * el + el * el);
  const double one_plus_s_emz = (1.0 + s) * std::exp(-z);
  const double c = std::cos(z), sn = std::sin(z);
  const double scale = std::pow(beta, d);
  switch (d) {
    case 0:  // cosh z - s sinh z - cos z + s sin z
      return 0.5 * (one_minus_s_ez + one_plus_s_emz) - c + s * sn;
    case 1:  // sinh z - s cosh z + sin z + s cos z
      return scale * (0.5 * (one_minus_s_ez - one_plus_s_emz) + sn + s * c);
    case 2:  // cosh z - s sinh z + cos z - s sin z
      return scale * (0.5 * (one_minus_s_ez + one_plus_s_emz) + c - s * sn);
    default:
      throw std::invalid_argument("rotbeam::cantilever_shape: derivative order must be 0, 1 or 2, got " +
                                  std::to_string(d));
  }
}

/// Gauss-Legendre nodes and weights on [a, b], `panels` panels of `order` points (4 or 8).
inline void gauss(double a, double b, int panels, int order, std::vector<double>& x, std::vector<double>& w) {
  static const double x4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double w4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  if (order != 4 && order != 8) throw std::invalid_argument("rotbeam::gauss: order must be 4 or 8");
  const double* gx = order == 4 ? x4 : x8;
  const double* gw = order == 4 ? w4 : w8;
  x.clear();
  w.clear();
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p)
    for (int k = 0; k < order; ++k) {
      x.push_back(a + h * (p + 0.5 + 0.5 * gx[k]));
      w.push_back(0.5 * h * gw[k]);
    }
}

// ---------------------------------------------------------------- the linear model, assembled

/// The matrices of M x'' + [K + Omega^2 (K_G - S)] x = -Omega_dot b in some
/// coordinates x (FE nodal values or modal amplitudes), and the row `tip` with
/// v(L) = tip . x. S already holds the plane's softening (0 for flap).
struct LinearModel {
  MatrixXd M, K, KG, S;
  VectorXd b, tip;
  /// K + Omega^2 (K_G - S), or K - Omega^2 S without stiffening.
  MatrixXd effective_stiffness(double Omega, Stiffening st = Stiffening::On) const {
    return K + Omega * Omega * ((st == Stiffening::On ? KG : MatrixXd::Zero(K.rows(), K.cols())) - S);
  }
};

/// Adds the tip body's terms (header: mass, link spring, lag softening and
/// Euler load); v_L and slope_L are the rows of v(L) and v'(L) on the
/// coordinates, so t = v_L + e slope_L is the tip mass's displacement row.
inline void add_tip_body(const RotatingBeam& beam, Plane plane, const VectorXd& v_L, const VectorXd& slope_L,
                         LinearModel& m) {
  if (beam.tip_mass == 0.0) return;
  const double e = beam.tip_offset, radius = beam.R + beam.L + e;
  const VectorXd t = v_L + e * slope_L;
  m.M += beam.tip_mass * t * t.transpose();
  m.KG += beam.tip_mass * radius * e * slope_L * slope_L.transpose();
  if (plane == Plane::LeadLag) {
    m.S += beam.tip_mass * t * t.transpose();
    m.b += beam.tip_mass * radius * t;
  }
}

/// Hermite cubic FE model with n_elements equal elements, clamped root removed:
/// coordinates (v_1, v_1', ..., v_n, v_n') at nodes x_j = j L / n.
inline LinearModel fe_model(const RotatingBeam& beam, Plane plane, int n_elements) {
  if (n_elements < 1) throw std::invalid_argument("rotbeam::fe_model: n_elements must be >= 1");
  const int n = 2 * n_elements, full = n + 2;
  LinearModel m;
  MatrixXd M = MatrixXd::Zero(full, full), K = M, KG = M;
  VectorXd b = VectorXd::Zero(full);
  const double h = beam.L / n_elements;
  for (int el = 0; el < n_elements; ++el) {
    std::vector<double> xs, ws;
    gauss(el * h, (el + 1) * h, 1, 4, xs, ws);
    for (size_t g = 0; g < xs.size(); ++g) {
      const double s = (xs[g] - el * h) / h, s2 = s * s, s3 = s2 * s;
      const Eigen::Vector4d H(1 - 3 * s2 + 2 * s3, h * (s - 2 * s2 + s3), 3 * s2 - 2 * s3, h * (s3 - s2));
      const Eigen::Vector4d dH((6 * s2 - 6 * s) / h, 1 - 4 * s + 3 * s2, (6 * s - 6 * s2) / h, 3 * s2 - 2 * s);
      const Eigen::Vector4d ddH((12 * s - 6) / (h * h), (6 * s - 4) / h, (6 - 12 * s) / (h * h), (6 * s - 2) / h);
      const int i0 = 2 * el;
      M.block<4, 4>(i0, i0) += ws[g] * beam.rhoA * H * H.transpose();
      K.block<4, 4>(i0, i0) += ws[g] * beam.EI * ddH * ddH.transpose();
      KG.block<4, 4>(i0, i0) += ws[g] * beam.tension_per_omega2(xs[g]) * dH * dH.transpose();
      b.segment<4>(i0) += ws[g] * beam.rhoA * (beam.R + xs[g]) * H;
    }
  }
  m.M = M.bottomRightCorner(n, n);
  m.K = K.bottomRightCorner(n, n);
  m.KG = KG.bottomRightCorner(n, n);
  m.b = plane == Plane::LeadLag ? VectorXd(b.tail(n)) : VectorXd::Zero(n);
  m.S = plane == Plane::LeadLag ? m.M : MatrixXd::Zero(n, n);
  m.tip = VectorXd::Zero(n);
  m.tip(n - 2) = 1;
  VectorXd slope = VectorXd::Zero(n);
  slope(n - 1) = 1;
  add_tip_body(beam, plane, m.tip, slope, m);
  return m;
}

/// Assumed-modes model with the first n_modes clamped-free cantilever shapes,
/// mass-normalised over the beam (int rhoA phi_i^2 = 1); see the header.
inline LinearModel ritz_model(const RotatingBeam& beam, Plane plane, int n_modes) {
  if (n_modes < 1) throw std::invalid_argument("rotbeam::ritz_model: n_modes must be >= 1");
  std::vector<double> lam(n_modes), scale(n_modes);
  std::vector<double> xs, ws;
  gauss(0.0, beam.L, 64, 8, xs, ws);
  for (int i = 0; i < n_modes; ++i) {
    lam[i] = cantilever_root(i + 1);
    double s = 0;
    for (size_t g = 0; g < xs.size(); ++g)
      s += ws[g] * beam.rhoA * std::pow(cantilever_shape(lam[i], beam.L, xs[g], 0), 2);
    scale[i] = 1 / std::sqrt(s);
  }
  MatrixXd phi(xs.size(), n_modes), dphi(xs.size(), n_modes);
  for (size_t g = 0; g < xs.size(); ++g)
    for (int i = 0; i < n_modes; ++i) {
      phi(g, i) = scale[i] * cantilever_shape(lam[i], beam.L, xs[g], 0);
      dphi(g, i) = scale[i] * cantilever_shape(lam[i], beam.L, xs[g], 1);
    }
  LinearModel m;
  m.M = MatrixXd::Zero(n_modes, n_modes);
  m.KG = m.M;
  m.K = m.M;
  m.b = VectorXd::Zero(n_modes);
  for (size_t g = 0; g < xs.size(); ++g) {
    m.M += ws[g] * beam.rhoA * phi.row(g).transpose() * phi.row(g);
    m.KG += ws[g] * beam.tension_per_omega2(xs[g]) * dphi.row(g).transpose() * dphi.row(g);
    m.b += ws[g] * beam.rhoA * (beam.R + xs[g]) * phi.row(g).transpose();
  }
  // exact orthogonality of the bending operator (the shapes are its eigenfunctions)
  for (int i = 0; i < n_modes; ++i) m.K(i, i) = std::pow(lam[i] / beam.L, 4) * beam.EI / beam.rhoA;
  if (plane == Plane::Flap) m.b.setZero();
  m.S = plane == Plane::LeadLag ? m.M : MatrixXd::Zero(n_modes, n_modes);
  VectorXd tip(n_modes), slope(n_modes);
  for (int i = 0; i < n_modes; ++i) {
    tip(i) = scale[i] * cantilever_shape(lam[i], beam.L, beam.L, 0);
    slope(i) = scale[i] * cantilever_shape(lam[i], beam.L, beam.L, 1);
  }
  m.tip = tip;
  add_tip_body(beam, plane, tip, slope, m);
  return m;
}

/// Natural frequencies (rad/s, ascending) of M x'' + K_eff x = 0: sqrt of the
/// generalised eigenvalues, a negative eigenvalue returned as -sqrt(-value)
/// (divergence: the softening-only model above its critical speed).
inline VectorXd model_frequencies(const LinearModel& m, double Omega, Stiffening st = Stiffening::On) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(m.effective_stiffness(Omega, st), m.M,
                                                        Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw std::runtime_error("rotbeam: generalised eigensolver failed");
  VectorXd w = es.eigenvalues();
  for (int i = 0; i < w.size(); ++i) w(i) = w(i) >= 0 ? std::sqrt(w(i)) : -std::sqrt(-w(i));
  return w;
}

/// Linearised natural frequencies (rad/s, ascending, all 2 n_elements of them)
/// about the steady spin Omega (rad/s), fine Hermite FE model.
inline VectorXd frequencies(const RotatingBeam& beam, double Omega, Plane plane, int n_elements,
                            Stiffening st = Stiffening::On) {
  return model_frequencies(fe_model(beam, plane, n_elements), Omega, st);
}

/// The same by the assumed-modes model with n_modes cantilever shapes.
inline VectorXd ritz_frequencies(const RotatingBeam& beam, double Omega, Plane plane, int n_modes,
                                 Stiffening st = Stiffening::On) {
  return model_frequencies(ritz_model(beam, plane, n_modes), Omega, st);
}

/// Nondimensional frequencies lambda_i = omega_i sqrt(rhoA L^4 / EI) against
/// Omega_bar = Omega sqrt(rhoA L^4 / EI), for hub ratio R/L and tip-mass ratio
/// m_t / (rhoA L) (tip mass at the tip, e = 0): the unit beam L = rhoA = EI = 1.
inline VectorXd nondimensional_frequencies(double Omega_bar, Plane plane, int n_elements, double hub_ratio = 0.0,
                                           double tip_mass_ratio = 0.0) {
  RotatingBeam unit;
  unit.R = hub_ratio;
  unit.tip_mass = tip_mass_ratio;
  return frequencies(unit, Omega_bar, plane, n_elements);
}

// ---------------------------------------------------------------- the spin-up

/// The Kane-Ryan-Banerjee hub rate: Omega(t) = (Os/T)[t - (T/2pi) sin(2pi t/T)]
/// for t < T, Os after; Omega_dot = (Os/T)[1 - cos(2pi t/T)], 0 after.
struct SpinUpProfile {
  double Os = 6.0;  ///< final rate, rad/s
  double T = 15.0;  ///< spin-up time, s
  double rate(double t) const { return t < T ? Os / T * (t - T / (2 * M_PI) * std::sin(2 * M_PI * t / T)) : Os; }
  double acceleration(double t) const { return t < T ? Os / T * (1 - std::cos(2 * M_PI * t / T)) : 0.0; }
};

/// Kane, Ryan & Banerjee (1987) beam: L = 10 m, rhoA = 1.2 kg/m, EI = 14000 N m^2, root on the axis.
inline RotatingBeam kane_beam() {
  RotatingBeam b;
  b.L = 10.0;
  b.rhoA = 1.2;
  b.EI = 14000.0;
  return b;
}

struct SpinUpResult {
  std::vector<double> t, v_tip;   ///< the lead-lag tip deflection v(L) history, every step
  double peak = 0;                ///< max |v_tip| over the whole run
  double residual_amplitude = 0;  ///< max |v_tip| over T <= t <= t_end (free vibration at Os)
  /// Exact amplitude of the free vibration after T, sum over modes of
  /// |tip . x_j| sqrt(eta_j^2 + (eta_dot_j/omega_j)^2) from the state at t = T
  /// (independent of the window; NaN without stiffening above the critical speed, or if t_end < T).
  double residual_bound = 0;
  double first_mode_residual = 0;  ///< the first mode's term of residual_bound
};

/// Lead-lag spin-up of the assumed-modes model (n_modes cantilever shapes):
/// mu q'' + [K + Omega(t)^2 (K_G - mu_soft)] q = -Omega_dot(t) b from rest,
/// classical RK4 with the fixed step dt (s) to t_end (s). dt must resolve the
/// highest mode: omega_max dt < 2.5 at Os (RK4's stability limit is 2.83) or it throws.
inline SpinUpResult spin_up(const RotatingBeam& beam, const SpinUpProfile& profile, int n_modes, double dt,
                            double t_end, Stiffening st = Stiffening::On) {
  const LinearModel m = ritz_model(beam, Plane::LeadLag, n_modes);
  const Eigen::LLT<MatrixXd> mu(m.M);
  const MatrixXd Minv_K = mu.solve(m.K),
                 Minv_G = mu.solve(st == Stiffening::On ? m.KG : MatrixXd::Zero(n_modes, n_modes));
  const MatrixXd Minv_S = mu.solve(m.S);
  const VectorXd Minv_b = mu.solve(m.b);
  const double w_max = model_frequencies(m, profile.Os, st).cwiseAbs().maxCoeff();
  if (!(dt > 0) || w_max * dt > 2.5)
    throw std::invalid_argument("rotbeam::spin_up: dt = " + std::to_string(dt) +
                                " s does not resolve the highest mode (" + std::to_string(w_max) +
                                " rad/s): need omega_max dt < 2.5");
  auto accel = [&](double t, const VectorXd& q) -> VectorXd {
    const double W = profile.rate(t);
    return -(Minv_K + W * W * (Minv_G - Minv_S)) * q - profile.acceleration(t) * Minv_b;
  };
  SpinUpResult r;
  VectorXd q = VectorXd::Zero(n_modes), p = q;
  const long steps = std::lround(t_end / dt);
  r.t.reserve(steps + 1);
  r.v_tip.reserve(steps + 1);
  r.t.push_back(0.0);
  r.v_tip.push_back(0.0);
  r.residual_bound = std::numeric_limits<double>::quiet_NaN();
  r.first_mode_residual = r.residual_bound;
  const long step_T = std::lround(profile.T / dt);  // the state at t = T (exact if dt divides T)
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt;
    const VectorXd k1q = p, k1p = accel(t, q);
    const VectorXd k2q = p + 0.5 * dt * k1p, k2p = accel(t + 0.5 * dt, q + 0.5 * dt * k1q);
    const VectorXd k3q = p + 0.5 * dt * k2p, k3p = accel(t + 0.5 * dt, q + 0.5 * dt * k2q);
    const VectorXd k4q = p + dt * k3p, k4p = accel(t + dt, q + dt * k3q);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    p += dt / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    const double tn = (k + 1) * dt, v = m.tip.dot(q);
    r.t.push_back(tn);
    r.v_tip.push_back(v);
    r.peak = std::max(r.peak, std::abs(v));
    if (k + 1 >= step_T) r.residual_amplitude = std::max(r.residual_amplitude, std::abs(v));
    if (k + 1 == step_T) {
      Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(m.effective_stiffness(profile.Os, st), m.M);
      if (es.eigenvalues().minCoeff() > 0) {
        // eta = X^T M q with X^T M X = I
        const VectorXd eta = es.eigenvectors().transpose() * m.M * q, etad = es.eigenvectors().transpose() * m.M * p;
        r.residual_bound = 0;
        for (int j = 0; j < n_modes; ++j) {
          const double w = std::sqrt(es.eigenvalues()(j));
          const double a = std::abs(m.tip.dot(es.eigenvectors().col(j))) * std::hypot(eta(j), etad(j) / w);
          r.residual_bound += a;
          if (j == 0) r.first_mode_residual = a;
        }
      }
    }
  }
  return r;
}

/// Quasi-static lead-lag tip deflection at t: [K + Omega^2 (K_G - mu_soft)] q = -Omega_dot b
/// (the inertia of the deflection, mu q'', dropped), assumed-modes model.
inline double quasi_static_tip(const RotatingBeam& beam, const SpinUpProfile& profile, int n_modes, double t,
                               Stiffening st = Stiffening::On) {
  const LinearModel m = ritz_model(beam, Plane::LeadLag, n_modes);
  const VectorXd q = m.effective_stiffness(profile.rate(t), st).ldlt().solve(-profile.acceleration(t) * m.b);
  return m.tip.dot(q);
}

}  // namespace rotbeam
