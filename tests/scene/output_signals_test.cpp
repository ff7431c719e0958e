// The values of the output signals of issue 5 item 6 for a flexible body:
// the paper's pinned beam (rho = L = EI = 1) with three cantilever modes,
// zeroth-order terms only, no loads, moving. At every sample the signals are
// checked against what the test computes itself from the sampled joint and
// modal coordinates and the closed-form modal data (beam_modes.hpp):
//   tip deflection  d = sum_i phi_i(L) eta_i, rotation sum_i phi_rot_i(L) eta_i
//   tip position    Rz(theta) ((L, 0, 0) + d); body quaternion/Euler of Rz(theta)
//   strain energy   1/2 sum_i lambda_i^4 eta_i^2 (Eq. 33)
//   kinetic energy  1/2 (I_zz theta'^2 + 2 theta' h_z . eta' + eta' . eta') (Eq. 22, zeroth order)
//   momentum        angular I_zz theta' + h_z . eta' about the pin;
//                   linear Rz(theta) (theta' e_z x (m r_c + alpha^T eta) + alpha^T eta')
// and read back from the HDF5 file (CSV header: the signal columns).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "tests/multibody/beam_modes.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using namespace beamtest;
using testing::HasSubstr;

namespace {

constexpr double kSignalTolerance = 1e-12;  // relative to the signal's scale: the same numbers, computed twice
constexpr int kModes = 3;

const char* kScene = R"(units: nondimensional
terms: {first_order: off, second_order: off}
bodies:
  - {name: beam, type: flexible, modal_file: beam.h5, eta0: [0.01, -0.003, 0.001], eta_dot0: [0.05, 0.1, -0.2]}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1], q0: [30], u0: [20]}
integrator: {method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-12}
t_end: 0.5
output: {interval: 0.05, euler: "321", signals: [joints, modal, energy, momentum, bodies, nodes]}
)";

const std::vector<double>& values(const mb::TimeHistory& h, const std::string& name) {
  for (size_t s = 0; s < h.signals.size(); ++s)
    if (h.signals[s].name == name) return h.values[s];
  throw std::runtime_error("no signal " + name);
}

Eigen::VectorXd row(const std::vector<double>& v, size_t r, int k) {
  return Eigen::Map<const Eigen::VectorXd>(v.data() + r * k, k);
}

void expect_close(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double scale, const std::string& what) {
  EXPECT_LT((a - b).norm(), kSignalTolerance * scale) << what << ": " << a.transpose() << " vs " << b.transpose();
}

}  // namespace

TEST(OutputSignals, FlexibleBeamSignalsAgreeWithTheModalData) {
  const fs::path dir = fs::temp_directory_path() / ("output_signals_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto d = beam_data(planar_modes(Bc::Cantilever, kModes), 1.0, 1.0, 1.0, 1e-3);
  fmbd::modes::write_modal_file((dir / "beam.h5").string(), *d);
  const mb::Scene sc = mb::parse_scene(kScene, "signals.yaml", dir.string());
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  ASSERT_TRUE(rep.result.complete) << rep.result.message;
  const mb::TimeHistory& h = rep.history;
  ASSERT_EQ(h.samples(), 11);
  const fmbd::modes::Interface& tip = d->interface("tip");
  const double Izz = d->I_q(2, 2);
  double E0 = 0;
  for (size_t r = 0; r < h.time.size(); ++r) {
    const double th = values(h, "pin.q")[r], thd = values(h, "pin.u")[r];
    const Eigen::VectorXd e = row(values(h, "beam.eta"), r, kModes), ed = row(values(h, "beam.eta_dot"), r, kModes);
    if (r == 0) {
      EXPECT_NEAR(th, 30 * M_PI / 180, 1e-15);
      EXPECT_NEAR(thd, 20 * M_PI / 180, 1e-15);
      expect_close(e, Eigen::Vector3d(0.01, -0.003, 0.001), 1, "eta0");
      expect_close(ed, Eigen::Vector3d(0.05, 0.1, -0.2), 1, "eta_dot0");
    }
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d defl = tip.phi.transpose() * e, rot = tip.phi_rot.transpose() * e;
    const std::string at = "t = " + std::to_string(h.time[r]);
    expect_close(row(values(h, "beam.tip.deflection"), r, 3), defl, defl.norm(), "tip deflection, " + at);
    expect_close(row(values(h, "beam.tip.rotation"), r, 3), rot, rot.norm(), "tip rotation, " + at);
    expect_close(row(values(h, "beam.tip.position"), r, 3), Rz * (tip.position + defl), 1, "tip position, " + at);
    expect_close(row(values(h, "beam.position"), r, 3), Eigen::Vector3d::Zero(), 1, "body origin, " + at);
    const Eigen::Vector4d qz(std::cos(th / 2), 0, 0, std::sin(th / 2));  // (w, x, y, z)
    const Eigen::VectorXd qb = row(values(h, "beam.quaternion"), r, 4);
    EXPECT_LT(std::min((qb - qz).norm(), (qb + qz).norm()), kSignalTolerance) << "body quaternion, " << at;
    expect_close(row(values(h, "beam.euler321"), r, 3), Eigen::Vector3d(th * 180 / M_PI, 0, 0), 180,
                 "Euler 321 (yaw first), " + at);
    // energies (Eqs. 22, 33) and momenta
    double strain = 0;
    for (int i = 0; i < kModes; ++i) strain += 0.5 * std::pow(beam_root(Bc::Cantilever, i + 1), 4) * e(i) * e(i);
    const double kinetic = 0.5 * (Izz * thd * thd + 2 * thd * d->h.col(2).dot(ed) + ed.squaredNorm());
    const Eigen::VectorXd en = row(values(h, "energy"), r, 4);
    EXPECT_NEAR(en(1), strain, 1e-8 * strain) << at;  // the closed-form lambda^4 against the quadrature's K
    EXPECT_NEAR(en(0), kinetic, kSignalTolerance * kinetic) << at;
    EXPECT_NEAR(en(2), 0.0, kSignalTolerance) << at;
    EXPECT_NEAR(en(3), en(0) + en(1) + en(2), kSignalTolerance * en(3)) << at;
    if (r == 0) E0 = en(3);
    EXPECT_NEAR(en(3), E0, 1e-7 * E0) << "conserved, " << at;
    const Eigen::Vector3d Hw(0, 0, Izz * thd + d->h.col(2).dot(ed));
    expect_close(row(values(h, "momentum.angular"), r, 3), Hw, Hw.norm(), "angular momentum, " + at);
    const Eigen::Vector3d s = d->mass * d->r_qc + d->alpha.transpose() * e;
    const Eigen::Vector3d Lw = Rz * (Eigen::Vector3d(0, 0, thd).cross(s) + d->alpha.transpose() * ed);
    expect_close(row(values(h, "momentum.linear"), r, 3), Lw, Lw.norm(), "linear momentum, " + at);
  }
  // the files carry them
  const std::string path = (dir / "out.h5").string();
  mb::write_history_hdf5(path, h, sc.units, true, "", mb::resolved_options(sc, path));
  EXPECT_EQ(mb::read_history_signal(path, "beam.tip.deflection"), values(h, "beam.tip.deflection"));
  EXPECT_EQ(mb::read_history_signal(path, "beam.eta"), values(h, "beam.eta"));
  const auto info = mb::read_history_info(path);
  for (const char* name : {"pin.q", "pin.u", "beam.eta", "beam.eta_dot", "energy", "momentum.linear",
                           "momentum.angular", "beam.position", "beam.quaternion", "beam.euler321", "beam.q.position",
                           "beam.tip.position", "beam.tip.quaternion", "beam.tip.euler321", "beam.tip.deflection",
                           "beam.tip.rotation"})
    EXPECT_TRUE(info.shapes.count(name)) << name;
  mb::write_history_csv((dir / "out.csv").string(), h, true);
  std::ifstream csv(dir / "out.csv");
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  EXPECT_THAT(line, HasSubstr("beam.eta[eta_1]"));
  EXPECT_THAT(line, HasSubstr("beam.tip.deflection[y]"));
  EXPECT_THAT(line, HasSubstr("energy[strain]"));
  EXPECT_THAT(line, HasSubstr("momentum.angular[z]"));
}
