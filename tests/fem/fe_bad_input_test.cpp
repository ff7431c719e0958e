// Issue-2 and issue-3 bad input at the model level (mesh -> build_model ->
// assemble -> reduce -> solve), where the element-level tests
// (beam_element_test, shell_element_test) cannot see the file, group and
// element: every message must name them.
//  - a zero-length beam, non-positive E / density / area / second moment, an
//    orientation vector parallel to the element, a warped shell;
//  - a fixed set with a mechanism (an unconnected part): the eigensolver and
//    the static solve refuse it naming the DOFs of that part;
//  - a node no element touches: the factorisation fails at that node.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <regex>
#include <set>
#include <string>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "fem/static_solve.hpp"

namespace fmbd::fem {
namespace {

using ::testing::HasSubstr;

const Material kSteel{"steel", 210e9, 0.3, 7850};

BeamSection section() {
  BeamSection s;
  s.A = 1e-3;
  s.Iy = 2e-7;
  s.Iz = 1e-7;
  s.J = 3e-7;
  s.orientation = Vec3(0, 1, 0);
  return s;
}

// Hand-made mesh "hand.msh": a beam group of `positions.size() - 1` line
// elements (tags 101, 102, ...), node ids 1, 2, ...; a point group "root".
Mesh beam_mesh(const std::vector<Vec3>& positions) {
  Mesh mesh;
  mesh.source = "hand.msh";
  MeshGroup beam{"beam", 1, {}, {}};
  for (size_t i = 0; i < positions.size(); ++i) {
    mesh.nodes.push_back(positions[i]);
    mesh.node_tags.push_back(static_cast<long>(i + 1));
    beam.nodes.push_back(static_cast<int>(i));
    if (i > 0) beam.elements.push_back({2, {int(i) - 1, int(i), 0, 0}, static_cast<long>(100 + i)});
  }
  mesh.groups["beam"] = beam;
  mesh.groups["root"] = {"root", 0, {{1, {0, 0, 0, 0}, 1}}, {0}};
  return mesh;
}

std::vector<Vec3> straight(int n) {
  std::vector<Vec3> x;
  for (int i = 0; i <= n; ++i) x.push_back(Vec3(0.25 * i, 0, 0));
  return x;
}

// The message of the InputError that building and assembling throws ("" if none).
std::string assemble_error(const Mesh& mesh, const Material& mat, const BeamSection& sec) {
  try {
    ModelRecipe r;
    r.beams.push_back({"beam", mat, sec});
    assemble(build_model(mesh, r));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FeBadInput, ZeroLengthBeamNamesFileSetAndElement) {
  std::vector<Vec3> x = straight(4);
  x[3] = x[2];  // element 103 from node 3 to node 4 has zero length
  const std::string e = assemble_error(beam_mesh(x), kSteel, section());
  EXPECT_THAT(e, HasSubstr("hand.msh"));
  EXPECT_THAT(e, HasSubstr("beam element 103"));
  EXPECT_THAT(e, HasSubstr("set 'beam'"));
  EXPECT_THAT(e, HasSubstr("zero length"));
}

TEST(FeBadInput, NonPositivePropertiesNameFileSetAndValue) {
  const Mesh mesh = beam_mesh(straight(3));
  struct Case {
    std::function<void(Material&, BeamSection&)> change;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](Material& m, BeamSection&) { m.E = -1; }, "E > 0, got -1"},
      {[](Material& m, BeamSection&) { m.rho = 0; }, "density rho > 0, got 0"},
      {[](Material&, BeamSection& s) { s.A = 0; }, "area A > 0, got 0"},
      {[](Material&, BeamSection& s) { s.Iy = -3; }, "second moment Iy > 0, got -3"},
      {[](Material&, BeamSection& s) { s.Iz = 0; }, "second moment Iz > 0, got 0"},
  };
  for (const auto& c : cases) {
    Material m = kSteel;
    BeamSection s = section();
    c.change(m, s);
    const std::string e = assemble_error(mesh, m, s);
    EXPECT_THAT(e, HasSubstr("hand.msh")) << c.expected;
    EXPECT_THAT(e, HasSubstr("'beam'")) << c.expected;
    EXPECT_THAT(e, HasSubstr(c.expected));
  }
}

TEST(FeBadInput, OrientationParallelToAnElementNamesIt) {
  // A bent line: elements 101, 102 along x, element 103 along y; v = (0, 1, 0) is parallel to 103.
  std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1, 0, 0), Vec3(1, 0.5, 0)};
  const std::string e = assemble_error(beam_mesh(x), kSteel, section());
  EXPECT_THAT(e, HasSubstr("hand.msh"));
  EXPECT_THAT(e, HasSubstr("beam element 103"));
  EXPECT_THAT(e, HasSubstr("parallel to the element axis"));
}

TEST(FeBadInput, WarpedShellNamesFileGroupAndElement) {
  Mesh mesh;
  mesh.source = "panel.msh";
  mesh.nodes = {Vec3(0, 0, 0.1), Vec3(1, 0, -0.1), Vec3(1, 1, 0.1), Vec3(0, 1, -0.1)};
  mesh.node_tags = {1, 2, 3, 4};
  mesh.groups["panel"] = {"panel", 2, {{4, {0, 1, 2, 3}, 77}}, {0, 1, 2, 3}};
  ModelRecipe r;
  r.shells.push_back({"panel", kSteel, 0.01});
  std::string e;
  try {
    assemble(build_model(mesh, r));
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_THAT(e, HasSubstr("panel.msh"));
  EXPECT_THAT(e, HasSubstr("shell element 77"));
  EXPECT_THAT(e, HasSubstr("'panel'"));
  EXPECT_THAT(e, HasSubstr("warped beyond the limit"));
}

// A cantilever (nodes 1..5, node 1 fixed) and an unconnected beam (nodes 6..9):
// the fixed set implies no rigid mode, the loose part has six.
struct Mechanism {
  Model model;
  Reduction red;
  SystemMatrices sys;
};

Mechanism mechanism() {
  Mechanism m;
  m.model.source = "two-part model";
  for (int i = 0; i < 5; ++i) m.model.add_node(Vec3(0.25 * i, 0, 0));
  for (int i = 0; i < 4; ++i) m.model.add_node(Vec3(0.25 * i, 1.0, 0.3));
  m.model.sets.push_back(ElementSet{"beam", SetKind::Beam, kSteel, section(), {}});
  for (int i = 0; i < 4; ++i) m.model.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  for (int i = 5; i < 8; ++i) m.model.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  m.red = build_reduction(m.model, {NodeCondition::fixed(0, "root")});
  m.sys = assemble(m.model);
  return m;
}

// Node ids named as "node id N" in a message.
std::set<long> named_nodes(const std::string& text) {
  std::set<long> out;
  const std::regex re("node id ([0-9]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.insert(std::stol((*it)[1]));
  return out;
}

TEST(FeBadInput, FixedSetWithMechanismIsRefusedNamingItsDofs) {
  const Mechanism m = mechanism();
  EXPECT_EQ(m.red.expected_rigid_modes, 0);
  EigenRequest req;
  req.num_modes = 4;
  req.expected_rigid = m.red.expected_rigid_modes;
  req.dof_label = [&](int i) { return dof_label(m.model, m.red.reduced_to_full[i]); };
  std::string e;
  try {
    solve_eigen(SparseMatrix(m.red.T.transpose() * m.sys.K * m.red.T),
                SparseMatrix(m.red.T.transpose() * m.sys.M * m.red.T), req);
  } catch (const NumericalError& x) {
    e = x.what();
  }
  EXPECT_THAT(e, HasSubstr("found 6 near-zero"));
  EXPECT_THAT(e, HasSubstr("constraints imply 0"));
  EXPECT_THAT(e, HasSubstr("mechanism"));
  const std::set<long> nodes = named_nodes(e);
  EXPECT_FALSE(nodes.empty()) << e;
  for (long n : nodes) EXPECT_GE(n, 6) << "node id " << n << " is on the clamped part, not the mechanism:\n" << e;
}

TEST(FeBadInput, StaticSolveOfAMechanismIsRefused) {
  const Mechanism m = mechanism();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.model.num_dofs());
  f(6 * 4 + 2) = 1.0;
  std::string e;
  try {
    solve_static(m.model, m.sys.K, m.red, f);
  } catch (const NumericalError& x) {
    e = x.what();
  }
  EXPECT_THAT(e, HasSubstr("static solve"));
  EXPECT_THAT(e, HasSubstr("singular"));
  EXPECT_THAT(e, HasSubstr("mechanism"));
}

TEST(FeBadInput, NodeWithoutElementsFailsTheFactorisationAtThatNode) {
  Model model;
  model.source = "orphan";
  for (int i = 0; i < 5; ++i) model.add_node(Vec3(0.25 * i, 0, 0));
  const int orphan = model.add_node(Vec3(0, 2, 0), 42);
  model.sets.push_back(ElementSet{"beam", SetKind::Beam, kSteel, section(), {}});
  for (int i = 0; i < 4; ++i) model.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  ASSERT_EQ(orphan, 5);
  const Reduction red = build_reduction(model, {NodeCondition::fixed(0, "root")});
  const SystemMatrices sys = assemble(model);
  EigenRequest req;
  req.num_modes = 3;
  req.dof_label = [&](int i) { return dof_label(model, red.reduced_to_full[i]); };
  std::string e;
  try {
    solve_eigen(SparseMatrix(red.T.transpose() * sys.K * red.T), SparseMatrix(red.T.transpose() * sys.M * red.T),
                req);
  } catch (const NumericalError& x) {
    e = x.what();
  }
  EXPECT_THAT(e, HasSubstr("not positive definite"));
  EXPECT_THAT(e, HasSubstr("node id 42"));
}

}  // namespace
}  // namespace fmbd::fem
