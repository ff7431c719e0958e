// The element-subset entry point of the modal integrals (issue 18: each rank
// of a distributed genmodes run sums its own elements' share, rank 0 adds
// them): on the SRMS-like beam and shell links of tests/tools/data/slepc,
// with consistent and lumped mass, the sums over a partition of the element
// items into three "ranks", each computed from only the mode rows of its own
// nodes, finished by finish_modal_integrals, equal compute_modal_integrals
// over the assembled K and M (a second algorithm for the zeroth order: the
// assembled matrices against element-by-element products) to kSumTol
// relative to each dataset's largest entry, on modes T x of random reduced
// coordinates x. The same for the geometric-stiffness load cases' per-rank
// parts (the distributed backend, modes/geometric_stiffness_cases.hpp): the
// mass products of linear fields (fem::element_mass_times_fields) against the
// assembled M times their DOF vectors, the K_G projections
// (fem::geometric_stiffness_projection_sums) against Phi^T K_G(u) Phi of the
// assembled fem::assemble_geometric_stiffness, and the rigid modes written as
// linear fields against fem::rigid_body_modes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/geometric_stiffness.hpp"
#include "fem/linear_field.hpp"
#include "core/so3.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/modal_integrals.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

constexpr double kSumTol = 1e-12;  // issue 18: rank-partial sums against the serial integrals
constexpr int kRanks = 3;
constexpr int kModes = 7;

double largest(const Eigen::MatrixXd& A) { return std::max(A.cwiseAbs().maxCoeff(), 1e-300); }
void expect_close(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, const std::string& what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), kSumTol * largest(want)) << what;
}
template <class Table>
Eigen::MatrixXd flat(const Table& t, int comps) {  // [NM][NM] of vectors or 3x3s as NM x (NM comps)
  const int nm = static_cast<int>(t.size());
  Eigen::MatrixXd A(nm, nm * comps);
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k)
      for (int c = 0; c < comps; ++c) A(i, k * comps + c) = t[i][k].data()[c];
  return A;
}

// The rows of Phi that the items [first, last) touch, as a rank holds them.
struct LocalRows {
  Eigen::MatrixXd Phi;
  std::vector<int> node_row;
};
LocalRows local_rows(const fem::Model& model, fem::MassFormulation form, const Eigen::MatrixXd& Phi, int first,
                     int last) {
  LocalRows out;
  out.node_row.assign(model.num_nodes(), -1);
  std::vector<int> nodes;
  fem::visit_elements(model, form, first, last, [&](const int* ns, int n, const Eigen::MatrixXd*, const Eigen::MatrixXd&) {
    for (int a = 0; a < n; ++a)
      if (out.node_row[ns[a]] < 0) {
        out.node_row[ns[a]] = 6 * static_cast<int>(nodes.size());
        nodes.push_back(ns[a]);
      }
  });
  out.Phi.resize(6 * nodes.size(), Phi.cols());
  for (size_t j = 0; j < nodes.size(); ++j) out.Phi.middleRows(6 * j, 6) = Phi.middleRows(6 * nodes[j], 6);
  return out;
}

void check(const std::string& spec_file, fem::MassFormulation form) {
  SCOPED_TRACE(spec_file + (form == fem::MassFormulation::Lumped ? " lumped" : " consistent"));
  const ComponentSpec spec = read_component_spec(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/slepc/" + spec_file);
  const fem::Model model = build_component_model(spec);
  const fem::SystemMatrices KM = fem::assemble(model, form);
  const fem::Reduction red = fem::build_reduction(model, {});
  std::srand(18);
  const Eigen::MatrixXd Phi = red.T * Eigen::MatrixXd::Random(red.num_reduced, kModes);
  const int q = interface_node(model, spec.inboard());

  ModalData serial;
  compute_modal_integrals(model, KM.K, KM.M, form, Phi, q, serial);

  const int items = fem::num_element_items(model);
  ModalIntegralSums total;
  std::vector<double> sum;
  for (int r = 0; r < kRanks; ++r) {
    const int first = items * r / kRanks, last = items * (r + 1) / kRanks;
    const LocalRows rows = local_rows(model, form, Phi, first, last);
    const std::vector<double> part =
        element_modal_integral_sums(model, form, ModeRows{rows.Phi, &rows.node_row}, q, first, last).pack();
    if (sum.empty()) sum.assign(part.size(), 0.0);
    ASSERT_EQ(part.size(), sum.size());
    for (size_t k = 0; k < sum.size(); ++k) sum[k] += part[k];
  }
  ModalData parts;
  finish_modal_integrals(ModalIntegralSums::unpack(sum, kModes), parts);

  EXPECT_NEAR(parts.mass, serial.mass, kSumTol * serial.mass);
  expect_close(parts.r_qc, serial.r_qc, "r_qc");
  expect_close(parts.I_q, serial.I_q, "I_q");
  expect_close(parts.alpha, serial.alpha, "alpha");
  expect_close(parts.h, serial.h, "h");
  expect_close(parts.modal_mass, serial.modal_mass, "modal_mass");
  expect_close(parts.modal_stiffness, serial.modal_stiffness, "modal_stiffness");
  Eigen::MatrixXd Ms(kModes, 9), Mp(kModes, 9);
  for (int i = 0; i < kModes; ++i) {
    Ms.row(i) = Eigen::Map<const Eigen::RowVectorXd>(serial.M[i].data(), 9);
    Mp.row(i) = Eigen::Map<const Eigen::RowVectorXd>(parts.M[i].data(), 9);
  }
  expect_close(Mp, Ms, "M_i");
  expect_close(flat(parts.Y, 3), flat(serial.Y, 3), "Y_ik");
  expect_close(flat(parts.P, 9), flat(serial.P, 9), "P_ik");
}

TEST(ModalIntegralSums, RankPartsAddUpToTheSerialIntegrals) {
  for (const char* spec : {"beam_link.yaml", "shell_link.yaml"})
    for (const auto form : {fem::MassFormulation::Consistent, fem::MassFormulation::Lumped}) check(spec, form);
}

void check_load_case_parts(const std::string& spec_file, fem::MassFormulation form) {
  SCOPED_TRACE(spec_file + (form == fem::MassFormulation::Lumped ? " lumped" : " consistent"));
  const ComponentSpec spec = read_component_spec(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/slepc/" + spec_file);
  const fem::Model model = build_component_model(spec);
  const fem::SystemMatrices KM = fem::assemble(model, form);
  const fem::Reduction red = fem::build_reduction(model, {});
  const Vec3 x_q = model.nodes[interface_node(model, spec.inboard())];
  std::srand(1818);
  const int nc = 3;
  const Eigen::MatrixXd Phi = red.T * Eigen::MatrixXd::Random(red.num_reduced, kModes);
  const Eigen::MatrixXd U = red.T * Eigen::MatrixXd::Random(red.num_reduced, nc);
  std::vector<fem::LinearField> fields = {{Vec3::Random(), Mat3::Random()}, {Vec3::Zero(), core::skew(Vec3::UnitY())}};

  // The rigid modes about q as linear fields, as the load cases' relief uses them.
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, x_q);
  for (int a = 0; a < 6; ++a) {
    const fem::LinearField f = a < 3 ? fem::LinearField{Vec3::Unit(a), Mat3::Zero()}
                                     : fem::LinearField{Vec3::Zero(), core::skew(Vec3::Unit(a - 3))};
    EXPECT_LE((fem::linear_field_dofs(model, x_q, f) - R.col(a)).cwiseAbs().maxCoeff(), 1e-15 * largest(R.col(a)))
        << "rigid mode " << a;
  }

  const int items = fem::num_element_items(model);
  Eigen::MatrixXd mass_sum = Eigen::MatrixXd::Zero(model.num_dofs(), fields.size());
  std::vector<double> kg_sum(static_cast<size_t>(nc) * kModes * kModes, 0.0);
  for (int r = 0; r < kRanks; ++r) {
    const int first = items * r / kRanks, last = items * (r + 1) / kRanks;
    mass_sum += fem::element_mass_times_fields(model, form, x_q, fields, first, last);
    Eigen::MatrixXd PU(Phi.rows(), kModes + nc);
    PU << Phi, U;
    const LocalRows rows = local_rows(model, form, PU, first, last);
    const std::vector<double> part =
        fem::geometric_stiffness_projection_sums(model, rows.Phi, rows.node_row, kModes, first, last);
    ASSERT_EQ(part.size(), kg_sum.size());
    for (size_t k = 0; k < kg_sum.size(); ++k) kg_sum[k] += part[k];
  }
  for (size_t f = 0; f < fields.size(); ++f)
    expect_close(mass_sum.col(f), KM.M * fem::linear_field_dofs(model, x_q, fields[f]), "M d_f, field " + std::to_string(f));
  for (int c = 0; c < nc; ++c) {
    const Eigen::MatrixXd serial = Phi.transpose() * (fem::assemble_geometric_stiffness(model, U.col(c)) * Phi);
    const Eigen::Map<const Eigen::MatrixXd> parts(kg_sum.data() + static_cast<size_t>(c) * kModes * kModes, kModes, kModes);
    expect_close(parts, serial, "Phi^T K_G Phi, case " + std::to_string(c));
  }
}

TEST(LoadCaseSums, RankPartsAddUpToTheAssembledProducts) {
  for (const char* spec : {"beam_link.yaml", "shell_link.yaml"})
    for (const auto form : {fem::MassFormulation::Consistent, fem::MassFormulation::Lumped})
      check_load_case_parts(spec, form);
}

}  // namespace
}  // namespace fmbd::modes
