#include "scene/outboard_inertia.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <set>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/so3.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"
#include "scene/scene.hpp"

namespace fmbd::multibody {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// x_B = X a: the twist of a body frame (origin p_WB, axes R_WB) in its own
// axes when the world frame moves rigidly with twist a = (v_O, w_O) (W axes).
Mat6 twist_transform(const Mat3& R_WB, const Vec3& p_WB) {
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = R_WB.transpose();
  X.topRightCorner<3, 3>() = -R_WB.transpose() * core::skew(p_WB);
  X.bottomRightCorner<3, 3>() = R_WB.transpose();
  return X;
}

// The scene reduced to the subtree outboard of body.interface, parsed but not
// resolved: the joints at that node go to the inertial frame (W = the node's
// frame, their own `frame` kept; a prescribed one transmits everything, so
// it counts as locked at its configuration at t = 0), flexible bodies keep no
// modes, loads and outputs dropped.
Scene subtree_scene(const Scene& full, const std::string& body, const std::string& iface,
                    std::vector<std::string>& names) {
  const auto& bodies = full.spec.bodies;
  if (std::none_of(bodies.begin(), bodies.end(), [&](const BodySpec& b) { return b.name == body; }))
    throw InputError(msg(full.path, ": no body named '", body, "' (the scene has: ",
                         join_names(bodies, [](const BodySpec& b) { return b.name; }), ")"));
  Scene sub;
  sub.path = full.path;
  sub.units = full.units;
  sub.spec.units = full.spec.units;
  sub.body_line = full.body_line;
  sub.joint_line = full.joint_line;
  // breadth-first over the joints: roots at (body, iface), then their descendants
  std::set<std::string> in_tree;
  for (const JointSpec& j : full.spec.joints)
    if (j.parent_body == body && j.parent_interface == iface) {
      JointSpec r = j;  // a prescribed one stays: it counts as locked where it stands at t = 0
      r.parent_body.clear();
      r.parent_interface.clear();
      sub.spec.joints.push_back(r);
      in_tree.insert(j.child_body);
      names.push_back(j.child_body);
    }
  if (in_tree.empty())
    throw InputError(msg(full.path, ": no joint has parent '", body, "' and interface '", iface,
                         "': nothing is outboard of that node to augment it with"));
  for (bool grew = true; grew;) {
    grew = false;
    for (const JointSpec& j : full.spec.joints)
      if (in_tree.count(j.parent_body) && !in_tree.count(j.child_body)) {
        sub.spec.joints.push_back(j);
        in_tree.insert(j.child_body);
        names.push_back(j.child_body);
        grew = true;
      }
  }
  for (const BodySpec& b : bodies)
    if (in_tree.count(b.name)) {
      BodySpec c = b;
      c.first_order.reset();
      c.second_order.reset();
      sub.spec.bodies.push_back(c);
    }
  for (const FlexibleRequest& r : full.flexible)
    if (in_tree.count(r.body)) {
      FlexibleRequest c;
      c.body = r.body;
      c.modal_file = r.modal_file;
      c.cut = Located<modes::CutRequest>{modes::CutRequest::modes(0), r.modal_file.line0};
      sub.flexible.push_back(c);
    }
  for (const InterfaceUse& u : full.interface_uses)
    if (u.owner_kind == "joint" && in_tree.count(u.body)) sub.interface_uses.push_back(u);
  return sub;
}

}  // namespace

OutboardInertia outboard_inertia(const std::string& scene_path, const std::string& body, const std::string& iface,
                                 const std::string& modal_dir) {
  OutboardInertia out;
  Scene sc = subtree_scene(parse_scene_text(core::read_text_file(scene_path, "scene"), scene_path), body, iface,
                           out.bodies);
  const std::string name = msg(scene_path, " (the bodies outboard of ", body, ".", iface, ")");
  resolve_scene(sc, modal_folder(scene_path, modal_dir));
  const System sys = build_scene_system(sc);

  // M_aa, M_au, M_uu at the initial configuration, bodies rigid.
  const State x0 = initial_state(sys);
  Workspace ws(sys);
  update_kinematics(sys, ws, 0.0, x0.q, VectorXd::Zero(sys.nv()), false);
  const std::vector<int>& free = sys.layout.free_dofs;
  const int nf = static_cast<int>(free.size());
  Mat6 Maa = Mat6::Zero();
  MatrixXd Mau = MatrixXd::Zero(6, nf), Muu = MatrixXd::Zero(nf, nf);
  double mass = 0;
  Vec3 first_moment = Vec3::Zero();
  for (size_t b = 0; b < sys.bodies.size(); ++b) {
    const BodyModel& bm = sys.bodies[b];
    const MatrixXd Mb = body_mass_matrix(bm, VectorXd::Zero(bm.nm)).topLeftCorner(6, 6);
    const Mat6 X = twist_transform(ws.frames[b].R_WB, ws.frames[b].p_WB);
    MatrixXd Jb(6, nf);
    for (int k = 0; k < nf; ++k) Jb.col(k) = ws.J[b].col(free[k]).head(6);
    Maa += X.transpose() * Mb * X;
    Mau += X.transpose() * Mb * Jb;
    Muu += Jb.transpose() * Mb * Jb;
    mass += bm.mass;
    first_moment += bm.mass * (ws.frames[b].p_WB + ws.frames[b].R_WB * bm.r_qc);
    if (!bm.source.empty() && std::filesystem::exists(bm.source)) out.sources.push_back(bm.source);
  }
  out.M = Maa;
  if (nf > 0) {
    // Muu is positive definite for a proper tree of bodies with mass; a
    // massless chain would leave the joint rates undetermined.
    Eigen::LDLT<MatrixXd> ldlt(Muu);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-14 * Muu.diagonal().maxCoeff()))
      throw NumericalError(msg(name, ": the joint-space mass matrix of the outboard bodies is singular; a joint "
                               "carries no inertia (a massless body on a free joint?)"));
    out.M -= Mau * ldlt.solve(Mau.transpose());
  }
  out.M = 0.5 * (out.M + out.M.transpose());
  out.free_dofs = nf;
  out.sources.insert(out.sources.begin(), scene_path);
  const Vec3 c = first_moment / mass;
  out.description = msg("from scene ", scene_path, ": ", nf == 0 ? "composite rigid inertia" : "articulated-body inertia",
                        " of ", join_names(out.bodies), " outboard of ", body, ".", iface, " (", nf, " free joint DOFs eliminated), mass ",
                        mass, ", centre (", c.x(), ", ", c.y(), ", ", c.z(), ") from the node");
  return out;
}

modes::SceneInertia SceneOutboardInertia::outboard(const std::string& scene_path, const std::string& body,
                                                   const std::string& interface) const {
  const OutboardInertia oi = outboard_inertia(scene_path, body, interface, modal_dir_);
  // The scene itself is already a source of the spec that names it.
  return {oi.M, oi.description, std::vector<std::string>(oi.sources.begin() + 1, oi.sources.end())};
}

}  // namespace fmbd::multibody
