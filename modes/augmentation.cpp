#include "modes/augmentation.hpp"

#include <Eigen/Eigenvalues>
#include <filesystem>

#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

// The specs being resolved, outermost first: a spec whose rigid_of reaches
// itself again is refused instead of recursing forever.
using Chain = std::vector<std::string>;

std::string canonical(const std::string& p) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(p, ec);
  return ec ? p : c.string();
}

std::string vec_text(const fem::Vec3& v) { return msg("(", v.x(), ", ", v.y(), ", ", v.z(), ")"); }

}  // namespace

fem::Mat6 rigid_mass_about(const fem::Model& model, const fem::SparseMatrix& M, const fem::Vec3& point) {
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, point);
  const Eigen::MatrixXd MR = M * R;
  fem::Mat6 out = R.transpose() * MR;
  return 0.5 * (out + out.transpose());  // exact symmetry for the file's check
}

RigidProperties rigid_properties(const fem::Mat6& M) {
  RigidProperties p;
  p.mass = M.topLeftCorner<3, 3>().trace() / 3.0;
  FMBD_CHECK(p.mass > 0, "rigid mass matrix with zero mass");
  const fem::Mat3 C = M.bottomLeftCorner<3, 3>() / p.mass;  // m [c]x
  p.centre = fem::Vec3(C(2, 1), C(0, 2), C(1, 0));
  p.inertia_centre = M.bottomRightCorner<3, 3>() + p.mass * C * C;  // I_P = I_c - m [c]x [c]x
  return p;
}

namespace {

void resolve_in(ComponentSpec& spec, const SceneInertiaSource* scene, const std::string& set_name, Chain& chain);

RigidMass rigid_mass_in(const RigidSource& src, const std::string& interface_name, const SceneInertiaSource* scene,
                        Chain& chain) {
  const std::string key = canonical(src.spec_path);
  for (const auto& s : chain)
    if (s == key) {
      std::string cycle;
      for (const auto& t : chain) cycle += t + " -> ";
      throw InputError(msg(src.spec_path, ": rigid_of forms a cycle (", cycle, key,
                           "): a component cannot be augmented with its own rigid mass"));
    }
  chain.push_back(key);
  struct Pop {
    Chain& c;
    ~Pop() { c.pop_back(); }
  } pop{chain};

  ComponentSpec spec = read_component_spec(src.spec_path);
  if (!src.mode_set.empty()) {
    (void)spec.mode_set(src.mode_set);  // throws listing the sets
    resolve_in(spec, scene, src.mode_set, chain);
  }
  const fem::Model model = build_component_model(spec);
  fem::SparseMatrix M = fem::assemble(model, spec.mass).M;

  RigidMass out;
  out.sources = {spec.path, spec.mesh_path};
  out.sources.insert(out.sources.end(), spec.sources.begin(), spec.sources.end());

  // The interface to take the 6x6 about.
  const InterfaceSpec* at = nullptr;
  const std::string want = src.about.empty() ? interface_name : src.about;
  for (const auto& i : spec.interfaces)
    if (i.name == want) at = &i;
  if (!at && !src.about.empty()) {
    throw InputError(msg(spec.path, ": rigid_of: no interface named '", src.about, "' (interfaces: ",
                         join_names(spec.interfaces, [](const InterfaceSpec& i) { return i.name; }), ")"));
  }
  if (!at) at = &spec.inboard();
  out.interface = at->name;
  out.point = model.nodes[interface_node(model, *at)];

  std::string extra;
  if (!src.mode_set.empty()) {
    const ModeSetSpec& set = spec.mode_set(src.mode_set);  // throws listing the sets
    std::vector<fem::PointMass> aug;
    for (const auto& a : set.augmentation) {
      aug.push_back({"augmentation at " + a.interface, interface_node(model, spec, a.interface), a.M});
      extra += msg("; plus its mode set '", set.name, "' augmentation at ", a.interface, " (", a.description, ")");
    }
    if (!aug.empty()) M = M + fem::assemble_point_masses(model, aug);
  }
  out.M = rigid_mass_about(model, M, out.point);
  const RigidProperties p = rigid_properties(out.M);
  out.description = msg("rigid mass of ", spec.path, " (body '", spec.body, "') about its interface '", at->name,
                        "' at ", vec_text(out.point), ": mass ", p.mass, ", centre at ", vec_text(p.centre),
                        " from it", extra);
  return out;
}

void resolve_in(ComponentSpec& spec, const SceneInertiaSource* scene, const std::string& set_name, Chain& chain) {
  for (auto& set : spec.mode_sets) {
    if (!set_name.empty() && set.name != set_name) continue;
    for (auto& a : set.augmentation) {
      if (a.resolved) continue;
      const std::string where = msg(a.at, ": mode set '", set.name, "': augmentation at ", a.interface);
      if (!a.scene_path.empty()) {
        if (!scene)
          throw InputError(msg(where, " comes from scene ", a.scene_path,
                               ", which only the scene layer can read (genmodes resolves it)"));
        SceneInertia r;
        try {
          r = scene->outboard(a.scene_path, a.scene_body, a.interface);
        } catch (const InputError& e) {
          throw InputError(msg(where, ": ", e.what()));
        }
        a.M = r.M;
        a.description = r.description;
        spec.sources.insert(spec.sources.end(), r.sources.begin(), r.sources.end());
      } else {
        // rigid_of: the other components' rigid masses, then the masses given here.
        Mat6 M = Mat6::Zero();
        std::string desc;
        for (const auto& src : a.rigid_of) {
          RigidMass r;
          try {
            r = rigid_mass_in(src, a.interface, scene, chain);
          } catch (const InputError& e) {
            throw InputError(msg(src.at, ": mode set '", set.name, "': augmentation at ",
                                 a.interface, ": rigid_of: ", e.what()));
          }
          M += r.M;
          // r.sources[0] is that spec, a source of this one since parsing.
          spec.sources.insert(spec.sources.end(), r.sources.begin() + 1, r.sources.end());
          desc += (desc.empty() ? "" : "; ") + r.description;
        }
        M += a.M;  // the masses given in the spec
        a.M = 0.5 * (M + M.transpose());  // (M, not a.M, on the right: no aliasing)
        if (!a.description.empty()) desc += (desc.empty() ? "" : "; ") + a.description;
        a.description = desc;
        Eigen::SelfAdjointEigenSolver<Mat6> es(a.M);
        if (!(es.eigenvalues().minCoeff() > 0))
          throw InputError(msg(where, ": the summed augmentation is not positive definite (eigenvalues ",
                               es.eigenvalues().transpose(), "); add a body with rotary inertia"));
      }
      a.resolved = true;
    }
  }
}

}  // namespace

RigidMass rigid_mass_of(const RigidSource& src, const std::string& interface_name, const SceneInertiaSource* scene) {
  Chain chain;
  return rigid_mass_in(src, interface_name, scene, chain);
}

void resolve_augmentations(ComponentSpec& spec, const SceneInertiaSource* scene, const std::string& set_name) {
  Chain chain{canonical(spec.path)};
  resolve_in(spec, scene, set_name, chain);
}

}  // namespace fmbd::modes
