// Constraint reduction: rigid-body counts implied by interface conditions,
// and exact elimination of rigid links (a rigid motion of the reference node
// moves dependents rigidly).
#include "fem/constraints.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/errors.hpp"

namespace fmbd::fem {
namespace {

constexpr double kExact = 1e-13;

Model line_of_nodes(int n) {
  Model m;
  m.source = "test-line";
  for (int i = 0; i < n; ++i) m.add_node(Vec3(i * 0.5, 0.1 * i * i, -0.2 * i));
  return m;
}

TEST(Constraints, RigidCountsOfTheBoundaryFamilies) {
  const Model m = line_of_nodes(5);
  EXPECT_EQ(build_reduction(m, {}).expected_rigid_modes, 6);
  EXPECT_EQ(build_reduction(m, {NodeCondition::free(0)}).expected_rigid_modes, 6);
  EXPECT_EQ(build_reduction(m, {NodeCondition::fixed(0)}).expected_rigid_modes, 0);
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {Vec3::UnitZ()})}).expected_rigid_modes, 1);
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {Vec3::UnitY(), Vec3::UnitZ()})}).expected_rigid_modes, 2);
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()})})
                .expected_rigid_modes,
            3);
  // Two pins about the same line through both nodes: one hinge rotation is left.
  const Vec3 axis = (m.nodes[4] - m.nodes[0]).normalized();
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {axis}), NodeCondition::pinned(4, {axis})})
                .expected_rigid_modes,
            1);
  // Two pins about parallel axes not on one line: locked.
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {Vec3::UnitZ()}), NodeCondition::pinned(4, {Vec3::UnitZ()})})
                .expected_rigid_modes,
            0);
}

TEST(Constraints, ReducedSizes) {
  const Model m = line_of_nodes(4);
  EXPECT_EQ(build_reduction(m, {NodeCondition::fixed(0)}).num_reduced, 18);
  EXPECT_EQ(build_reduction(m, {NodeCondition::pinned(0, {Vec3::UnitZ()})}).num_reduced, 19);
}

TEST(Constraints, PinnedNodeRotatesOnlyAboutItsAxis) {
  const Model m = line_of_nodes(3);
  const Vec3 axis = Vec3(1, 2, 2).normalized();
  const Reduction r = build_reduction(m, {NodeCondition::pinned(1, {axis})});
  const Eigen::MatrixXd T(r.T);
  // Columns that touch node 1 produce only rotations parallel to the axis.
  for (int c = 0; c < T.cols(); ++c) {
    const Vec3 u = T.block<3, 1>(6, c), th = T.block<3, 1>(9, c);
    EXPECT_LT(u.norm(), kExact);
    EXPECT_LT(th.cross(axis).norm(), kExact);
  }
}

TEST(Constraints, RigidLinkDependentsFollowTheReferenceRigidly) {
  Model m = line_of_nodes(6);
  m.rigid_links.push_back({"bracket", 0, {1, 2}});
  m.rigid_links.push_back({"chain", 2, {3}});  // a chained link resolves to node 0
  const Reduction r = build_reduction(m, {});
  EXPECT_EQ(r.num_reduced, 6 * 3);
  // Any rigid motion of the whole model lies in the range of T exactly.
  const Eigen::MatrixXd R = rigid_body_modes(m, Vec3(0.3, -0.2, 0.1));
  const Eigen::MatrixXd T(r.T);
  const Eigen::MatrixXd coeff = T.colPivHouseholderQr().solve(R);
  EXPECT_LT((T * coeff - R).norm(), 1e-12 * R.norm());
}

TEST(Constraints, BadRigidLinksAreNamed) {
  Model m = line_of_nodes(4);
  m.rigid_links = {{"empty", 0, {}}};
  EXPECT_THAT([&] { build_reduction(m, {}); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("rigid link 'empty' has an empty set")));
  m.rigid_links = {{"self", 1, {1, 2}}};
  EXPECT_THAT([&] { build_reduction(m, {}); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("contains its own reference node")));
  m.rigid_links = {{"a", 0, {1}}, {"b", 1, {0}}};
  EXPECT_THROW(build_reduction(m, {}), InputError);
  m.rigid_links = {{"a", 0, {1}}};
  EXPECT_THAT([&] { build_reduction(m, {NodeCondition::fixed(1, "tip")}); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("dependent node of rigid link 'a'")));
}

}  // namespace
}  // namespace fmbd::fem
