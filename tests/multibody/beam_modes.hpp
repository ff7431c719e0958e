#pragma once
// Test helper: closed-form Euler-Bernoulli beam modes (uniform, line mass
// rho, length L, stiffness EI, axis along body x from the node q at x = 0)
// and every modal integral of modal-file.md computed from them by Gauss
// quadrature. Independent of the engine: the references of the multibody tests.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "modes/modal_file.hpp"

namespace beamtest {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::Matrix3d;

enum class Bc { Cantilever, PinnedFree, FreeFree };

/// Roots of the characteristic equation, by Newton from the asymptotic guesses.
inline double beam_root(Bc bc, int i) {  // i = 1, 2, ...
  double x = bc == Bc::Cantilever ? (i - 0.5) * M_PI : (i + 0.25) * M_PI;
  if (bc == Bc::Cantilever && i == 1) x = 1.8751;
  if (bc == Bc::FreeFree) x = (i + 0.5) * M_PI;
  for (int it = 0; it < 100; ++it) {
    double f, df;
    if (bc == Bc::Cantilever) { f = 1 + std::cos(x) * std::cosh(x); df = -std::sin(x) * std::cosh(x) + std::cos(x) * std::sinh(x); }
    else if (bc == Bc::PinnedFree) { f = std::tan(x) - std::tanh(x); df = 1 / std::pow(std::cos(x), 2) - 1 / std::pow(std::cosh(x), 2); }
    else { f = std::cos(x) * std::cosh(x) - 1; df = -std::sin(x) * std::cosh(x) + std::cos(x) * std::sinh(x); }
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) < 1e-15 * x) break;
  }
  return x;
}

/// Unnormalised shape psi(xi) and slope dpsi/dx on x in [0, L] for root lam.
struct Shape {
  Bc bc;
  double lam, L;
  double value(double x) const { return eval(x, 0); }
  double slope(double x) const { return eval(x, 1); }
  double eval(double x, int d) const {
    const double b = lam / L, z = b * x;
    const double s = std::sin(z), c = std::cos(z), sh = std::sinh(z), ch = std::cosh(z);
    if (bc == Bc::Cantilever) {  // Eqs. 29-30
      const double A = (std::sinh(lam) - std::sin(lam)) / (std::cos(lam) + std::cosh(lam));
      // cosh z - A sinh z = ((1 - A) e^z + (1 + A) e^-z)/2 with 1 - A in closed form: no
      // cancellation of cosh(lambda) ~ 1e26 at high modes (NM = 20, issue 7)
      const double em = std::exp(-lam);
      const double gz = (std::cos(lam) + std::sin(lam) + em) * 2 * std::exp(z - lam) / (1 + 2 * std::cos(lam) * em + em * em);
      const double ez = std::exp(-z);
      return d == 0 ? 0.5 * (gz + (1 + A) * ez) - c + A * s : b * (0.5 * (gz - (1 + A) * ez) + s + A * c);
    }
    if (bc == Bc::PinnedFree) {
      const double R = std::sin(lam) / std::sinh(lam);
      return d == 0 ? s + R * sh : b * (c + R * ch);
    }
    const double sg = (std::cosh(lam) - std::cos(lam)) / (std::sinh(lam) - std::sin(lam));
    return d == 0 ? ch + c - sg * (sh + s) : b * (sh - s - sg * (ch + c));
  }
};

/// Gauss-Legendre nodes/weights on [0, L]: `panels` panels of 8 points.
inline void quadrature(double L, int panels, std::vector<double>& x, std::vector<double>& w) {
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  x.clear(); w.clear();
  const double h = L / panels;
  for (int p = 0; p < panels; ++p)
    for (int k = 0; k < 8; ++k) { x.push_back(h * (p + 0.5 + 0.5 * gx[k])); w.push_back(0.5 * h * gw[k]); }
}

/// A beam mode: shape, bending direction (1 = y, 2 = z), turned about x by
/// `angle` (rad; y -> (0, cos, sin), z -> (0, -sin, cos)): a basis of a repeated pair.
struct BeamMode { Shape shape; int dir; double angle = 0; };

/// 1 / sqrt(int rho psi_i^2 dx) of each mode over the quadrature (x, w).
inline std::vector<double> mass_normalising_scales(const std::vector<BeamMode>& modes, double rho,
                                                   const std::vector<double>& x, const std::vector<double>& w) {
  std::vector<double> scale(modes.size());
  for (size_t i = 0; i < modes.size(); ++i) {
    double s = 0;
    for (size_t k = 0; k < x.size(); ++k) s += w[k] * rho * std::pow(modes[i].shape.value(x[k]), 2);
    scale[i] = 1 / std::sqrt(s);
  }
  return scale;
}

/// The modal data of a uniform beam along x with the given modes, each
/// mass-normalised over the line mass. polar_inertia: rigid I_xx added (a
/// section property; the modes carry no rotary terms). Interfaces: "q" at
/// x = 0 (inboard) and "tip" at x = L (outboard).
inline std::shared_ptr<fmbd::modes::ModalData> beam_data(const std::vector<BeamMode>& modes, double rho, double L,
                                                         double EI, double polar_inertia = 0.0, int panels = 40) {
  auto d = std::make_shared<fmbd::modes::ModalData>();
  const int nm = static_cast<int>(modes.size());
  std::vector<double> x, w;
  quadrature(L, panels, x, w);
  const std::vector<double> scale = mass_normalising_scales(modes, rho, x, w);
  auto dir = [&](int i) {  // unit deflection direction
    Vector3d e = Vector3d::Zero();
    e(modes[i].dir) = 1;
    return Vector3d(Eigen::AngleAxisd(modes[i].angle, Vector3d::UnitX()) * e);
  };
  auto phi = [&](int i, double xx) -> Vector3d { return scale[i] * modes[i].shape.value(xx) * dir(i); };
  auto phir = [&](int i, double xx) -> Vector3d {  // small rotation x cross dir: y-bending about +z, z-bending about -y
    return scale[i] * modes[i].shape.slope(xx) * Vector3d::UnitX().cross(dir(i));
  };
  d->units = "nondimensional";
  d->body = "beam";
  d->mass = rho * L;
  d->r_qc = Vector3d(0.5 * L, 0, 0);
  d->I_q = Matrix3d::Zero();
  d->I_q(0, 0) = polar_inertia;
  d->I_q(1, 1) = d->I_q(2, 2) = rho * L * L * L / 3;
  d->frequency_hz.resize(nm);
  d->modal_mass = MatrixXd::Zero(nm, nm);
  d->modal_stiffness = MatrixXd::Zero(nm, nm);
  d->modal_damping = MatrixXd::Zero(nm, nm);
  d->alpha = MatrixXd::Zero(nm, 3);
  d->h = MatrixXd::Zero(nm, 3);
  d->M.assign(nm, Matrix3d::Zero());
  d->Y.assign(nm, std::vector<Vector3d>(nm, Vector3d::Zero()));
  d->P.assign(nm, std::vector<Matrix3d>(nm, Matrix3d::Zero()));
  for (size_t k = 0; k < x.size(); ++k) {
    const double dm = rho * w[k];
    const Vector3d r(x[k], 0, 0);
    for (int i = 0; i < nm; ++i) {
      const Vector3d pi = phi(i, x[k]);
      d->alpha.row(i) += dm * pi.transpose();                                            // (19)
      d->h.row(i) += dm * r.cross(pi).transpose();                                       // (20)
      d->M[i] += dm * (r.dot(pi) * Matrix3d::Identity() - r * pi.transpose());          // (14)
      for (int j = 0; j < nm; ++j) {
        const Vector3d pj = phi(j, x[k]);
        d->modal_mass(i, j) += dm * pi.dot(pj);                                          // (17)
        d->Y[i][j] += dm * pi.cross(pj);                                                 // (21)
        d->P[i][j] += dm * (pi.dot(pj) * Matrix3d::Identity() - pi * pj.transpose());   // (16)
      }
    }
  }
  for (int i = 0; i < nm; ++i) {
    // Phi^T K Phi = lam^4 EI / (rho L^4) for mass-normalised modes (Eq. 33), exact for modes of one
    // direction and for a pair sharing lam in any basis (an isotropic section)
    const double lam = modes[i].shape.lam;
    d->modal_stiffness(i, i) = std::pow(lam, 4) * EI / (rho * std::pow(L, 4));
    d->frequency_hz(i) = std::sqrt(d->modal_stiffness(i, i)) / (2 * M_PI);
  }
  for (int e = 0; e < 2; ++e) {
    fmbd::modes::Interface itf;
    itf.name = e == 0 ? "q" : "tip";
    itf.role = e == 0 ? "inboard" : "outboard";
    itf.position = Vector3d(e == 0 ? 0.0 : L, 0, 0);
    itf.phi = MatrixXd::Zero(nm, 3);
    itf.phi_rot = MatrixXd::Zero(nm, 3);
    for (int i = 0; i < nm; ++i) {
      itf.phi.row(i) = phi(i, itf.position.x()).transpose();
      itf.phi_rot.row(i) = phir(i, itf.position.x()).transpose();
    }
    d->interfaces.push_back(itf);
  }
  return d;
}

inline std::vector<BeamMode> planar_modes(Bc bc, int nm, double L = 1.0) {
  std::vector<BeamMode> m;
  for (int i = 1; i <= nm; ++i) m.push_back({Shape{bc, beam_root(bc, i), L}, 1});
  return m;
}

}  // namespace beamtest
