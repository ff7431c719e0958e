// Benchmark (not a test): the cost of one evaluation of the equations of
// motion, u_dot = forward_dynamics(q, u, t) (multibody/dynamics.hpp: the
// right-hand side every integrator calls; by default the order-n
// articulated-body recursion, multibody/articulated_body.hpp), issues 7 and 12:
//   BM_RhsModes/NM/terms    one flexible body on a revolute joint, NM modes kept
//   BM_RhsChain/NB/terms    a chain of NB flexible bodies (5 modes each) on
//                           revolute joints about z, y, z, ... (spatial motion)
// terms: 0 zeroth order only, 1 with the first-order terms (M_i, Y_ik),
// 2 with the first- and second-order terms (also P_ik).
//   BM_AlgorithmModes/NM/algorithm, BM_AlgorithmChain/NB/algorithm
//                           the same models with every term, solved by the
//                           composite formulation (algorithm 0: M = sum J^T M_b J
//                           and its Cholesky factor, the reference) or the
//                           articulated-body recursion (1, the default)
// tools/bench/plot_mb_bench.py draws cost against modes and bodies from
// --benchmark_out=FILE.json (log-log, fitted slopes).
// Counters: nv (velocity DOFs). The state has every modal coordinate 1e-3 and
// joint angles 0.3 rad so that no term is multiplied by zero.
//
//   mb_bench [benchmark flags]
//
// The modal data are synthetic but consistent: a body of 60 lumped masses on
// x in (0, L], mode shapes sine-like in y and z with a small axial part, and
// every integral of modal-file.md summed exactly over the masses (so M(q) is
// the exact, positive definite mass matrix of that lumped body and the cost
// is that of real data of the same size; no file is read).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "multibody/dynamics.hpp"
#include "multibody/state.hpp"
#include "multibody/system.hpp"
#include "multibody/workspace.hpp"

namespace {

namespace mb = fmbd::multibody;
using mb::Mat3;
using mb::Vec3;

constexpr int kPoints = 60;       // lumped masses per body
constexpr int kChainModes = 5;    // modes per body in the chain benchmark
constexpr double kEta = 1e-3;     // modal coordinates of the benchmark state
constexpr double kAngle = 0.3;    // joint angles [rad]

// Shape i (0-based) at x in [0, 1] and its x-derivative: bending in y (even i)
// or z (odd i), clamped at the root, plus 5% axial so no integral vanishes.
Vec3 shape(int i, double x, bool derivative) {
  const double k = (i / 2 + 0.5) * M_PI, a = (i + 1) * M_PI / 2;
  const double b = derivative ? k * std::cos(k * x) : std::sin(k * x);
  const double ax = 0.05 * (derivative ? a * std::cos(a * x) : std::sin(a * x));
  return i % 2 == 0 ? Vec3(ax, b, 0) : Vec3(ax, 0, b);
}

std::shared_ptr<fmbd::modes::ModalData> lumped_body(int nm, const std::string& name) {
  auto d = std::make_shared<fmbd::modes::ModalData>();
  d->units = "SI";
  d->body = name;
  d->mode_set = "synthetic";
  d->generator = "mb_bench";
  const double m_n = 1.0 / kPoints;
  std::vector<Vec3> rho(kPoints);
  std::vector<std::vector<Vec3>> phi(nm, std::vector<Vec3>(kPoints));
  std::vector<double> scale(nm);
  for (int n = 0; n < kPoints; ++n) rho[n] = Vec3((n + 1.0) / kPoints, 0, 0);
  for (int i = 0; i < nm; ++i) {
    double s = 0;
    for (int n = 0; n < kPoints; ++n) {
      phi[i][n] = shape(i, rho[n].x(), false);
      s += m_n * phi[i][n].squaredNorm();
    }
    scale[i] = 1 / std::sqrt(s);  // mu_ii = 1
    for (auto& p : phi[i]) p *= scale[i];
  }
  // rigid (13), (18); the section rotary inertia of a real beam keeps I_q positive definite
  d->mass = 1;
  d->I_q = 1e-6 * Mat3::Identity();
  for (int n = 0; n < kPoints; ++n) {
    d->r_qc += m_n * rho[n];
    d->I_q += m_n * (rho[n].squaredNorm() * Mat3::Identity() - rho[n] * rho[n].transpose());
  }
  d->frequency_hz.resize(nm);
  d->modal_mass.setZero(nm, nm);
  d->modal_stiffness.setZero(nm, nm);
  d->modal_damping.setZero(nm, nm);
  d->alpha.setZero(nm, 3);
  d->h.setZero(nm, 3);
  d->M.assign(nm, Mat3::Zero());
  d->Y.assign(nm, std::vector<Vec3>(nm, Vec3::Zero()));
  d->P.assign(nm, std::vector<Mat3>(nm, Mat3::Zero()));
  for (int i = 0; i < nm; ++i) {
    const double w = 3.5 * (i / 2 + 1) * (i / 2 + 1) * (1 + 0.01 * (i % 2));
    d->frequency_hz(i) = w / (2 * M_PI);
    d->modal_stiffness(i, i) = w * w;
    for (int n = 0; n < kPoints; ++n) {
      const Vec3& p = phi[i][n];
      d->alpha.row(i) += m_n * p.transpose();                                              // (19)
      d->h.row(i) += m_n * rho[n].cross(p).transpose();                                    // (20)
      d->M[i] += m_n * (rho[n].dot(p) * Mat3::Identity() - p * rho[n].transpose());        // (14)
      for (int k = 0; k < nm; ++k) {
        const Vec3& q = phi[k][n];
        d->modal_mass(i, k) += m_n * p.dot(q);                                             // (17)
        d->Y[i][k] += m_n * p.cross(q);                                                    // (21)
        d->P[i][k] += m_n * (p.dot(q) * Mat3::Identity() - p * q.transpose());             // (16)
      }
    }
  }
  d->modal_mass = 0.5 * (d->modal_mass + d->modal_mass.transpose()).eval();
  fmbd::modes::Interface q{"q", "inboard", 1, Vec3::Zero(), Eigen::MatrixXd::Zero(nm, 3), Eigen::MatrixXd::Zero(nm, 3)};
  fmbd::modes::Interface tip{"tip", "outboard", 2, Vec3(1, 0, 0), Eigen::MatrixXd(nm, 3), Eigen::MatrixXd(nm, 3)};
  for (int i = 0; i < nm; ++i) {
    tip.phi.row(i) = phi[i].back().transpose();
    tip.phi_rot.row(i) = (scale[i] * Vec3::UnitX().cross(shape(i, 1.0, true))).transpose();  // small rotation x' x phi'
  }
  d->interfaces = {q, tip};
  return d;
}

mb::TermChoice on(bool b) { return b ? mb::TermChoice::On : mb::TermChoice::Off; }

// A chain of nb bodies with nm modes each; joint k about z (k even) or y (k odd).
mb::System chain(int nb, int nm, int terms,
                 mb::DynamicsAlgorithm algorithm = mb::DynamicsAlgorithm::Articulated) {
  mb::SystemSpec spec;
  spec.dynamics = algorithm;
  spec.units = "SI";
  spec.first_order = on(terms >= 1);
  spec.second_order = on(terms >= 2);
  for (int k = 0; k < nb; ++k) {
    mb::BodySpec b;
    b.name = "b" + std::to_string(k);
    b.data = lumped_body(nm, b.name);
    b.source = "synthetic";
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "j" + std::to_string(k);
    j.type = mb::JointType::Axes;
    j.rotation_axes = {k % 2 == 0 ? Vec3::UnitZ() : Vec3::UnitY()};
    j.child_body = b.name;
    if (k > 0) {
      j.parent_body = "b" + std::to_string(k - 1);
      j.parent_interface = "tip";
    }
    spec.joints.push_back(j);
  }
  return mb::build_system(spec);
}

void run_rhs(benchmark::State& st, const mb::System& sys) {
  mb::Workspace ws(sys);
  mb::State x = mb::initial_state(sys);
  for (size_t b = 0; b < sys.bodies.size(); ++b) {
    const auto& L = sys.layout;
    x.q(L.q_joint[b]) = kAngle;
    x.u(L.u_joint[b]) = 0.5;
    for (int i = 0; i < sys.bodies[b].nm; ++i) {
      x.q(L.q_eta[b] + i) = kEta;
      x.u(L.u_eta[b] + i) = kEta;
    }
  }
  Eigen::VectorXd u_dot(sys.nv());
  for (auto _ : st) {
    mb::forward_dynamics(sys, ws, 0.1, x.q, x.u, u_dot);
    benchmark::DoNotOptimize(u_dot.data());
  }
  st.counters["nv"] = sys.nv();
}

void BM_RhsModes(benchmark::State& st) {
  const mb::System sys = chain(1, static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  run_rhs(st, sys);
}
BENCHMARK(BM_RhsModes)
    ->ArgNames({"NM", "terms"})
    ->ArgsProduct({{1, 2, 5, 10, 20, 50}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

void BM_RhsChain(benchmark::State& st) {
  const mb::System sys = chain(static_cast<int>(st.range(0)), kChainModes, static_cast<int>(st.range(1)));
  run_rhs(st, sys);
}
BENCHMARK(BM_RhsChain)
    ->ArgNames({"NB", "terms"})
    ->ArgsProduct({{1, 2, 4, 8, 16}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

mb::DynamicsAlgorithm algorithm(int64_t a) {
  return a == 0 ? mb::DynamicsAlgorithm::Composite : mb::DynamicsAlgorithm::Articulated;
}

void BM_AlgorithmModes(benchmark::State& st) {
  const mb::System sys = chain(1, static_cast<int>(st.range(0)), 2, algorithm(st.range(1)));
  run_rhs(st, sys);
}
BENCHMARK(BM_AlgorithmModes)
    ->ArgNames({"NM", "algorithm"})
    ->ArgsProduct({{1, 2, 5, 10, 20, 50}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

void BM_AlgorithmChain(benchmark::State& st) {
  const mb::System sys = chain(static_cast<int>(st.range(0)), kChainModes, 2, algorithm(st.range(1)));
  run_rhs(st, sys);
}
BENCHMARK(BM_AlgorithmChain)
    ->ArgNames({"NB", "algorithm"})
    ->ArgsProduct({{1, 2, 4, 8, 16, 32}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
