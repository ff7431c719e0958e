// Issue-2 acceptance: a small 3D frame (out-of-plane members, torsion, several
// orientation vectors, concentrated masses with offsets, a rigid link) solved by
// the sparse shift-invert Lanczos (solve_eigen) and by Eigen's dense
// GeneralizedSelfAdjointEigenSolver on the same reduced T^T K T, T^T M T:
// a second algorithm as the reference.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {
namespace {

constexpr double kFrequencyTol = 1e-9;    // relative, issue 2
constexpr double kMacMin = 0.999999;      // issue 2
constexpr double kClusterGap = 1e-6;      // relative gap below which frequencies count as repeated
constexpr int kModes = 20;

struct Frame {
  Model model;
  std::vector<int> base;  // column foot nodes
};

// Adds a member of `segments` elements from node a to node b; returns its nodes a..b.
std::vector<int> add_member(Model& m, int set, int a, int b, int segments) {
  std::vector<int> nodes{a};
  for (int s = 1; s < segments; ++s)
    nodes.push_back(m.add_node(m.nodes[a] + (m.nodes[b] - m.nodes[a]) * (double(s) / segments)));
  nodes.push_back(b);
  for (int s = 0; s < segments; ++s)
    m.beams.push_back(BeamElement{set, {nodes[s], nodes[s + 1]}, static_cast<long>(m.beams.size() + 1)});
  return nodes;
}

Frame make_frame() {
  Frame f;
  Model& m = f.model;
  m.source = "frame_dense_test frame";
  const Material steel{"steel", 210e9, 0.3, 7850};
  BeamSection column = BeamSection::circular_tube(0.12, 0.008, steel.nu);
  column.orientation = {1, 0.3, 0};
  BeamSection girder = BeamSection::rectangle(0.08, 0.16, steel.nu);
  girder.orientation = {0, 0, 1};
  girder.theory = BeamTheory::Timoshenko;
  BeamSection brace = BeamSection::circular_tube(0.06, 0.005, steel.nu);
  brace.orientation = {0, 1, 0.2};
  BeamSection arm = BeamSection::rectangle(0.05, 0.1, steel.nu);
  arm.orientation = {0.2, -1, 0.4};
  m.sets = {{"column", SetKind::Beam, steel, column, {}},
            {"girder", SetKind::Beam, steel, girder, {}},
            {"brace", SetKind::Beam, steel, brace, {}},
            {"arm", SetKind::Beam, steel, arm, {}}};

  // Base corners, top corners (one raised: no symmetry), the arm tip.
  const Vec3 B[4] = {{0, 0, 0}, {2, 0, 0}, {2, 1.5, 0}, {0, 1.5, 0}};
  const Vec3 T[4] = {{0, 0, 3}, {2, 0, 3}, {2, 1.5, 3.2}, {0, 1.5, 3}};
  int b[4], t[4];
  for (int i = 0; i < 4; ++i) b[i] = m.add_node(B[i]);
  for (int i = 0; i < 4; ++i) t[i] = m.add_node(T[i]);
  const int tip = m.add_node({3.2, 2.4, 3.9});
  for (int i = 0; i < 4; ++i) add_member(m, 0, b[i], t[i], 3);
  std::vector<int> ring[4];
  for (int i = 0; i < 4; ++i) ring[i] = add_member(m, 1, t[i], t[(i + 1) % 4], 3);
  add_member(m, 2, b[0], t[1], 3);  // braces in two faces
  add_member(m, 2, b[3], t[2], 3);
  add_member(m, 3, t[2], tip, 3);   // arm out of every plane of the frame

  // A concentrated mass with offset and full inertia at the arm tip.
  Mat3 I_tip;
  I_tip << 2.0, 0.3, -0.1, 0.3, 3.0, 0.2, -0.1, 0.2, 1.5;
  m.masses.push_back(PointMass{"tip mass", tip, point_mass_matrix(50.0, I_tip, Vec3(0.3, -0.1, 0.2))});
  // A rigid platform: a reference node above the top, tied to two girder points,
  // carrying a mass; the reference node has no element of its own.
  const int centre = m.add_node({1.0, 0.75, 3.5});
  m.rigid_links.push_back(RigidLink{"platform", centre, {ring[0][1], ring[2][2]}});
  m.masses.push_back(PointMass{"platform mass", centre,
                               point_mass_matrix(80.0, Vec3(5, 6, 8).asDiagonal(), Vec3(0.05, 0, 0.1))});
  f.base = {b[0], b[1], b[2], b[3]};
  return f;
}

// Principal cosines (in the M inner product) between two M-orthonormal bases.
Eigen::VectorXd subspace_cosines(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const Eigen::MatrixXd& M) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(X.transpose() * M * Y).singularValues();
}

// Compares the sparse elastic pairs with the dense ones starting at `first_dense`;
// groups of repeated frequencies are compared as subspaces.
void compare(const EigenSolution& sol, const Eigen::VectorXd& lam, const Eigen::MatrixXd& V, int first_dense,
             const Eigen::MatrixXd& M, const char* name) {
  const int n = static_cast<int>(sol.omega2.size());
  ASSERT_EQ(n, kModes) << name;
  double worst_f = 0, worst_mac = 1;
  for (int k = 0; k < n; ++k) {
    const double f_dense = std::sqrt(lam(first_dense + k)), f_sparse = std::sqrt(sol.omega2(k));
    const double err = std::abs(f_sparse / f_dense - 1);
    EXPECT_LT(err, kFrequencyTol) << name << " mode " << k + 1;
    worst_f = std::max(worst_f, err);
  }
  for (int k = 0; k < n;) {
    int e = k + 1;  // cluster [k, e)
    while (e < n && lam(first_dense + e) - lam(first_dense + e - 1) < kClusterGap * lam(first_dense + e)) ++e;
    // Extend the dense block so a cluster cut by the last requested mode is whole.
    int ed = e;
    while (first_dense + ed < lam.size() &&
           lam(first_dense + ed) - lam(first_dense + ed - 1) < kClusterGap * lam(first_dense + ed))
      ++ed;
    const Eigen::VectorXd c =
        subspace_cosines(sol.modes.middleCols(k, e - k), V.middleCols(first_dense + k, ed - k), M);
    const double mac = c.minCoeff() * c.minCoeff();  // MAC for a single mode
    EXPECT_GT(mac, kMacMin) << name << " modes " << k + 1 << ".." << e;
    worst_mac = std::min(worst_mac, mac);
    k = e;
  }
  std::printf("  %-10s %d modes, %.4g .. %.4g Hz: worst frequency error %.2e, worst MAC %.12f\n", name, n,
              sol.frequency_hz()(0), sol.frequency_hz()(n - 1), worst_f, worst_mac);
}

struct Reduced {
  Reduction red;
  Eigen::MatrixXd K, M;
  SparseMatrix Ks, Ms;
};

Reduced reduce(const Model& model, const std::vector<NodeCondition>& conds) {
  const SystemMatrices sys = assemble(model);
  Reduced r{build_reduction(model, conds), {}, {}, {}, {}};
  r.Ks = SparseMatrix(r.red.T.transpose() * sys.K * r.red.T);
  r.Ms = SparseMatrix(r.red.T.transpose() * sys.M * r.red.T);
  r.K = Eigen::MatrixXd(r.Ks);
  r.M = Eigen::MatrixXd(r.Ms);
  return r;
}

TEST(FrameDense, FixedBaseSparseAgreesWithDense) {
  const Frame frame = make_frame();
  std::vector<NodeCondition> conds;
  for (int n : frame.base) conds.push_back(NodeCondition::fixed(n, "base"));
  const Reduced r = reduce(frame.model, conds);
  EXPECT_EQ(r.red.expected_rigid_modes, 0);
  EXPECT_EQ(r.red.num_reduced, 6 * (frame.model.num_nodes() - 4 - 2));  // base fixed, two dependents

  EigenRequest req;
  req.num_modes = kModes;
  const EigenSolution sol = solve_eigen(r.Ks, r.Ms, req);
  EXPECT_TRUE(sol.warnings.empty());
  EXPECT_EQ(sol.rigid_omega2.size(), 0);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(r.K, r.M);
  ASSERT_EQ(dense.info(), Eigen::Success);
  compare(sol, dense.eigenvalues(), dense.eigenvectors(), 0, r.M, "fixed base");
}

TEST(FrameDense, FreeFreeSparseAgreesWithDenseAndHasSixRigidModes) {
  const Frame frame = make_frame();
  const Reduced r = reduce(frame.model, {});
  EXPECT_EQ(r.red.expected_rigid_modes, 6);

  EigenRequest req;
  req.num_modes = kModes;
  req.expected_rigid = r.red.expected_rigid_modes;
  const EigenSolution sol = solve_eigen(r.Ks, r.Ms, req);
  ASSERT_EQ(sol.rigid_omega2.size(), 6);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(r.K, r.M);
  ASSERT_EQ(dense.info(), Eigen::Success);
  compare(sol, dense.eigenvalues(), dense.eigenvectors(), 6, r.M, "free-free");
  // The rigid modes span the same space as the exact rigid-body motions (reduced by T^+).
  const Eigen::MatrixXd R_full = rigid_body_modes(frame.model, Vec3(1, 0.75, 1.5));
  const Eigen::MatrixXd T = Eigen::MatrixXd(r.red.T);
  const Eigen::MatrixXd R = T.colPivHouseholderQr().solve(R_full);
  EXPECT_LT((T * R - R_full).norm(), 1e-10 * R_full.norm());  // rigid motion is admissible
  // M-orthonormalise R, then compare subspaces.
  const Eigen::MatrixXd G = R.transpose() * r.M * R;
  const Eigen::MatrixXd Rn = R * Eigen::LLT<Eigen::MatrixXd>(G).matrixU().solve(Eigen::MatrixXd::Identity(6, 6));
  const Eigen::VectorXd c = subspace_cosines(sol.rigid_modes, Rn, r.M);
  EXPECT_GT(c.minCoeff() * c.minCoeff(), kMacMin);
}

}  // namespace
}  // namespace fmbd::fem
