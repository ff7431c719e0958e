#include "multibody/outboard_inertia.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/scene.hpp"

namespace fmbd::multibody {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

std::string text_of(const YAML::Node& n) { return n && n.IsScalar() ? n.Scalar() : std::string(); }

Mat3 cross_matrix(const Vec3& r) {
  Mat3 c;
  c << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return c;
}

// x_B = X a: the twist of a body frame (origin p_WB, axes R_WB) in its own
// axes when the world frame moves rigidly with twist a = (v_O, w_O) (W axes).
Mat6 twist_transform(const Mat3& R_WB, const Vec3& p_WB) {
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = R_WB.transpose();
  X.topRightCorner<3, 3>() = -R_WB.transpose() * cross_matrix(p_WB);
  X.bottomRightCorner<3, 3>() = R_WB.transpose();
  return X;
}

// The scene reduced to the subtree outboard of body.interface: the joints at
// that node go to the inertial frame (W = the node's frame, their own `frame`
// kept), flexible bodies keep no modes, loads and outputs dropped.
YAML::Node subtree_scene(const YAML::Node& root, const std::string& path, const std::string& body,
                         const std::string& iface, std::vector<std::string>& names) {
  const YAML::Node bodies = root["bodies"], joints = root["joints"];
  if (!bodies || !bodies.IsSequence() || !joints || !joints.IsSequence())
    throw InputError(msg(path, ": expected 'bodies' and 'joints' lists"));
  bool found = false;
  for (const auto& b : bodies) found = found || text_of(b["name"]) == body;
  if (!found) {
    std::string list;
    for (const auto& b : bodies) list += (list.empty() ? "" : ", ") + text_of(b["name"]);
    throw InputError(msg(path, ": no body named '", body, "' (the scene has: ", list, ")"));
  }
  // breadth-first over the joints: roots at (body, iface), then their descendants
  std::set<std::string> in_tree;
  YAML::Node out_joints(YAML::NodeType::Sequence);
  for (const auto& j : joints)
    if (text_of(j["parent"]) == body && text_of(j["interface"]) == iface) {
      YAML::Node r = YAML::Clone(j);
      r.remove("parent");
      r.remove("interface");
      r.remove("prescribed");  // a prescribed root joint transmits everything: keep it locked below
      if (j["prescribed"]) {
        YAML::Node locked;
        locked["name"] = j["name"];
        locked["type"] = "locked";
        locked["child"] = j["child"];
        if (j["frame"]) locked["frame"] = j["frame"];
        if (j["child_frame"]) locked["child_frame"] = j["child_frame"];
        r = locked;
      }
      out_joints.push_back(r);
      in_tree.insert(text_of(j["child"]));
      names.push_back(text_of(j["child"]));
    }
  if (in_tree.empty())
    throw InputError(msg(path, ": no joint has parent '", body, "' and interface '", iface,
                         "': nothing is outboard of that node to augment it with"));
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& j : joints) {
      const std::string parent = text_of(j["parent"]), child = text_of(j["child"]);
      if (in_tree.count(parent) && !in_tree.count(child)) {
        out_joints.push_back(YAML::Clone(j));
        in_tree.insert(child);
        names.push_back(child);
        grew = true;
      }
    }
  }
  YAML::Node out_bodies(YAML::NodeType::Sequence);
  for (const auto& b : bodies)
    if (in_tree.count(text_of(b["name"]))) {
      YAML::Node c = YAML::Clone(b);
      if (text_of(b["type"]) == "flexible") {
        for (const char* k : {"modes", "cutoff_hz", "damping", "eta0", "eta_dot0", "first_order", "second_order"})
          c.remove(k);
        c["modes"] = 0;
      }
      out_bodies.push_back(c);
    }
  YAML::Node sub;
  sub["units"] = root["units"];
  sub["bodies"] = out_bodies;
  sub["joints"] = out_joints;
  return sub;
}

}  // namespace

OutboardInertia outboard_inertia(const std::string& scene_path, const std::string& body, const std::string& iface,
                                 const std::string& modal_dir) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(scene_path);
  } catch (const YAML::BadFile&) {
    throw InputError(msg("scene '", scene_path, "' cannot be read (augmentation of ", body, ".", iface, ")"));
  } catch (const YAML::Exception& e) {
    throw InputError(msg(scene_path, ":", e.mark.line + 1, ": not valid YAML: ", e.msg));
  }
  OutboardInertia out;
  const YAML::Node sub = subtree_scene(root, scene_path, body, iface, out.bodies);
  YAML::Emitter em;
  em << sub;
  const std::string dir = std::filesystem::path(scene_path).parent_path().string();
  const std::string name = msg(scene_path, " (the bodies outboard of ", body, ".", iface, ")");
  const Scene sc = parse_scene(em.c_str(), name, !modal_dir.empty() ? modal_dir : dir.empty() ? "." : dir);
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
  std::string list;
  for (const auto& b : out.bodies) list += (list.empty() ? "" : ", ") + b;
  const Vec3 c = first_moment / mass;
  out.description = msg("from scene ", scene_path, ": ", nf == 0 ? "composite rigid inertia" : "articulated-body inertia",
                        " of ", list, " outboard of ", body, ".", iface, " (", nf, " free joint DOFs eliminated), mass ",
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
