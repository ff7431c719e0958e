#pragma once
// Test helper (tests/modes only): a uniform straight beam along model x as a
// fem::Model, a component spec for it built in code (interfaces "root" at
// x = 0, inboard, and "tip" at x = L), and the closed-form Euler-Bernoulli
// cantilever modes of the paper's Eqs. 29-31 that the tests compare with.
// Independent of modes/: only fem:: types and the spec structs are used.
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace uniform_beam {

using fmbd::fem::Vec3;

// ---------------------------------------------------------------- closed forms

/// n-th root (n = 1, 2, ...) of 1 + cos(l) cosh(l) = 0, bracketed in
/// ((n - 1) pi, n pi) and bisected to machine precision.
inline double cantilever_lambda(int n) {
  auto f = [](double l) { return (1 + std::cos(l) * std::cosh(l)) / std::cosh(l); };
  double lo = (n - 1) * M_PI + 1e-9, hi = n * M_PI;
  if (n == 1) lo = 1.0, hi = 3.0;
  double flo = f(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// Mass-normalised cantilever mode psi_n (paper Eqs. 29-30) of a beam of unit
/// line mass and unit length, at x in [0, 1]; d = 0 value, 1 slope.
inline double cantilever_psi(int n, double x, int d = 0) {
  const double l = cantilever_lambda(n);
  const double A = (std::sinh(l) - std::sin(l)) / (std::cos(l) + std::cosh(l));
  const double z = l * x;
  if (d == 0) return std::cosh(z) - std::cos(z) + A * (std::sin(z) - std::sinh(z));
  return l * (std::sinh(z) + std::sin(z) + A * (std::cos(z) - std::cosh(z)));
}

/// int_0^1 f(x) dx by 8-point Gauss-Legendre on `panels` panels.
inline double integrate(const std::function<double(double)>& f, int panels = 64) {
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double h = 1.0 / panels;
  double s = 0;
  for (int p = 0; p < panels; ++p)
    for (int k = 0; k < 8; ++k) s += 0.5 * h * gw[k] * f(h * (p + 0.5 + 0.5 * gx[k]));
  return s;
}

// ---------------------------------------------------------------- the model

/// Unit beam (rho A = 1, L = 1) whose x-y bending stiffness E Iz is 1 and whose
/// x-z stiffness E Iy = iy_over_iz (different, so the two planes' modes are not
/// degenerate). r2 = Iz / A sets the slenderness: rotary inertia, which the
/// FE mass holds and Euler-Bernoulli theory does not, changes mode n by about
/// r2 lambda_n^2. j_over_ip = J / (Iy + Iz) places the torsion modes.
struct BeamProperties {
  double r2 = 1e-8;
  double iy_over_iz = 4.0;
  double j_over_ip = 1.0;
  double nu = 0.3;
};

inline fmbd::fem::Model straight_beam(int elements, const BeamProperties& p = {}) {
  fmbd::fem::Model m;
  m.source = "uniform beam";
  for (int i = 0; i <= elements; ++i) m.add_node(Vec3(double(i) / elements, 0, 0));
  fmbd::fem::Material mat{"unit", 1.0 / p.r2, p.nu, 1.0};  // E Iz = 1 with A = 1, Iz = r2
  fmbd::fem::BeamSection s;
  s.A = 1.0;
  s.Iz = p.r2;
  s.Iy = p.iy_over_iz * p.r2;
  s.J = p.j_over_ip * (s.Iy + s.Iz);
  s.orientation = Vec3(0, 1, 0);  // element y = model y: Iz resists bending in model x-y
  m.sets.push_back(fmbd::fem::ElementSet{"beam", fmbd::fem::SetKind::Beam, mat, s, {}});
  for (int i = 0; i < elements; ++i) m.beams.push_back(fmbd::fem::BeamElement{0, {i, i + 1}, i + 1});
  return m;
}

/// Spec with interfaces "root" (node id 1, inboard, on `joint`) and "tip"
/// (node id `tip_id`, outboard).
inline fmbd::modes::ComponentSpec beam_spec(long tip_id, const fmbd::modes::JointSpec& joint,
                                            fmbd::fem::MassFormulation form = fmbd::fem::MassFormulation::Consistent) {
  fmbd::modes::ComponentSpec spec;
  spec.path = "uniform-beam.yaml";
  spec.body = "beam";
  spec.units = "SI";
  spec.mass = form;
  fmbd::modes::InterfaceSpec root, tip;
  root.name = "root";
  root.node.node_id = 1;
  root.role = "inboard";
  root.joint = joint;
  tip.name = "tip";
  tip.node.node_id = tip_id;
  tip.role = "outboard";
  spec.interfaces = {root, tip};
  return spec;
}

inline fmbd::modes::JointSpec revolute_z() {
  fmbd::modes::JointSpec j;
  j.type = "revolute";
  j.axes = {Vec3::UnitZ()};
  return j;
}

inline fmbd::modes::BoundarySpec fixed() {
  fmbd::modes::BoundarySpec b;
  b.condition = "fixed";
  return b;
}

inline fmbd::modes::BoundarySpec pinned_z() {
  fmbd::modes::BoundarySpec b;
  b.condition = "pinned";
  b.free_rotations = {Vec3::UnitZ()};
  return b;
}

inline fmbd::modes::ModeSetSpec mode_set(const std::string& name, int modes,
                                         std::vector<std::pair<std::string, fmbd::modes::BoundarySpec>> boundary) {
  fmbd::modes::ModeSetSpec s;
  s.name = name;
  s.num_modes = modes;
  s.boundary = std::move(boundary);
  return s;
}

// ---------------------------------------------------------------- mode types

/// What a mode of the straight beam along x does.
enum class Kind { BendXY, BendXZ, Axial, Torsion, Mixed };

/// Kind of mode i from its tip record (phi, phi_rot), which a cantilever
/// moves for every mode: the DOFs of one kind carry all but 1e-6 of it.
inline Kind tip_kind(const fmbd::modes::ModalData& d, int i) {
  const auto* tip = &d.interfaces[0];
  for (const auto& f : d.interfaces)
    if (f.name == "tip") tip = &f;
  Eigen::Matrix<double, 6, 1> v;
  v << tip->phi.row(i).transpose(), tip->phi_rot.row(i).transpose();
  const double n = v.norm();
  constexpr double kPure = 1e-6;
  auto only = [&](std::initializer_list<int> keep) {
    double rest = 0;
    for (int a = 0; a < 6; ++a) {
      bool k = false;
      for (int b : keep) k = k || a == b;
      if (!k) rest = std::max(rest, std::abs(v(a)));
    }
    return rest < kPure * n;
  };
  if (only({1, 5})) return Kind::BendXY;
  if (only({2, 4})) return Kind::BendXZ;
  if (only({0})) return Kind::Axial;
  if (only({3})) return Kind::Torsion;
  return Kind::Mixed;
}

}  // namespace uniform_beam
