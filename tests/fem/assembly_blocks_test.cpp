// The block assembly (fem/assembly.cpp: straight into compressed 6 x 6-block
// matrices) against the triplet route it replaced (visit_elements, scatter,
// setFromTriplets): the same pattern and the same values to the bit, on a
// model with beams, MITC4 quadrilaterals, triangles, MITC9 elements and a
// concentrated mass; and congruence(T, A) against Eigen's product T^T A T for
// a rigid link and an oblique pinned node.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/element_scatter.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

// A curved strip of MITC9 elements, a MITC4 strip and triangles beside it
// sharing no nodes with it but joined by beams, and a concentrated mass.
Model mixed_model() {
  const Material steel{"steel", 2.1e11, 0.3, 7850};
  auto surface = [](double s, double t) { return Vec3(s, 0.3 * std::cos(t), 0.3 * std::sin(t)); };
  Model m = test::grid_model9(test::Grid{3, 2}, surface, steel, 2e-3);
  const Model quads = test::grid_model(test::Grid{2, 2}, [](double s, double t) { return Vec3(s, 1 + t, 0.1 * s * t); },
                                       steel, 3e-3);
  const Model tris = test::grid_model(test::Grid{1, 2}, [](double s, double t) { return Vec3(2 + s, t, 0.0); }, steel,
                                      3e-3, true);
  for (const Model* part : {&quads, &tris}) {
    const int offset = m.num_nodes(), set = static_cast<int>(m.sets.size());
    for (const Vec3& x : part->nodes) m.add_node(x);
    m.sets.push_back(part->sets[0]);
    for (ShellElement e : part->shells) {
      e.set = set;
      for (int a = 0; a < e.num_nodes; ++a) e.nodes[a] += offset;
      e.tag += 1000 * set;
      m.shells.push_back(e);
    }
  }
  ElementSet beams;
  beams.name = "beams";
  beams.kind = SetKind::Beam;
  beams.material = steel;
  beams.beam = BeamSection::circular_tube(0.05, 0.004, 0.3);
  m.sets.push_back(beams);
  const int bset = static_cast<int>(m.sets.size()) - 1;
  const int n = m.num_nodes();
  m.beams.push_back(BeamElement{bset, {0, n - 1}, 1});
  m.beams.push_back(BeamElement{bset, {5, n - 4}, 2});
  PointMass pm;
  pm.name = "tip";
  pm.node = 7;
  pm.M.diagonal() << 2, 2, 2, 0.1, 0.2, 0.3;
  m.masses.push_back(pm);
  return m;
}

// The triplet route: what assemble() did before it wrote the blocks in place.
SystemMatrices triplet_assembly(const Model& model) {
  detail::Triplets tk, tm;
  visit_elements(model, MassFormulation::Consistent, 0, num_element_items(model),
                 [&](const int* nodes, int count, const Eigen::MatrixXd* Ke, const Eigen::MatrixXd& Me) {
                   if (Ke) detail::scatter(tk, *Ke, nodes, count);
                   detail::scatter(tm, Me, nodes, count);
                 });
  SystemMatrices out;
  out.K.resize(model.num_dofs(), model.num_dofs());
  out.M.resize(model.num_dofs(), model.num_dofs());
  out.K.setFromTriplets(tk.begin(), tk.end());
  out.M.setFromTriplets(tm.begin(), tm.end());
  out.K.makeCompressed();
  out.M.makeCompressed();
  return out;
}

void expect_identical(const SparseMatrix& a, const SparseMatrix& b, const char* name) {
  ASSERT_EQ(a.rows(), b.rows()) << name;
  ASSERT_EQ(a.nonZeros(), b.nonZeros()) << name;
  for (Eigen::Index c = 0; c <= a.outerSize(); ++c) ASSERT_EQ(a.outerIndexPtr()[c], b.outerIndexPtr()[c]) << name;
  for (Eigen::Index p = 0; p < a.nonZeros(); ++p) {
    ASSERT_EQ(a.innerIndexPtr()[p], b.innerIndexPtr()[p]) << name << " entry " << p;
    ASSERT_EQ(a.valuePtr()[p], b.valuePtr()[p]) << name << " entry " << p;  // to the bit
  }
}

TEST(AssemblyBlocks, SamePatternAndValuesAsTheTripletRoute) {
  const Model m = mixed_model();
  const SystemMatrices blocks = assemble(m);
  const SystemMatrices triplets = triplet_assembly(m);
  EXPECT_GT(blocks.K.nonZeros(), 0);
  expect_identical(blocks.K, triplets.K, "K");
  expect_identical(blocks.M, triplets.M, "M");
}

TEST(AssemblyBlocks, CongruenceIsTheProductTtAT) {
  const Model m = mixed_model();
  const SystemMatrices sys = assemble(m);
  Model linked = m;
  linked.rigid_links.push_back(RigidLink{"ring", 0, {1, 2, 3, 4}});
  const Reduction red =
      build_reduction(linked, {NodeCondition::pinned(10, {Vec3(1, 1, 0), Vec3(0, 0, 1)}, "oblique pin")});
  for (const SparseMatrix* A : {&sys.K, &sys.M}) {
    const Eigen::MatrixXd expected = Eigen::MatrixXd(SparseMatrix(red.T.transpose() * *A * red.T));
    const SparseMatrix got = congruence(red.T, *A);
    ASSERT_EQ(got.rows(), red.num_reduced);
    ASSERT_EQ(got.cols(), red.num_reduced);
    EXPECT_TRUE(got.isCompressed());
    const double scale = expected.cwiseAbs().maxCoeff();
    EXPECT_LE((Eigen::MatrixXd(got) - expected).cwiseAbs().maxCoeff(), 1e-14 * scale);
    // Rows ascending in each column (CHOLMOD needs sorted columns).
    for (Eigen::Index c = 0; c < got.outerSize(); ++c)
      for (int p = got.outerIndexPtr()[c] + 1; p < got.outerIndexPtr()[c + 1]; ++p)
        ASSERT_LT(got.innerIndexPtr()[p - 1], got.innerIndexPtr()[p]);
  }
}

}  // namespace
}  // namespace fmbd::fem
