// Scene file parsing (the text only; scene_resolve.cpp reads the modal
// files): every field checked against the known ones, every error
// "SCENE:LINE: where: what was expected, what was found".
#include "scene/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/so3.hpp"
#include "core/yaml_fields.hpp"
#include "core/validate.hpp"
#include "core/errors.hpp"
#include "multibody/generalized_alpha.hpp"

namespace fmbd::multibody {
namespace {

constexpr double kDeg = M_PI / 180.0;

using Keys = std::initializer_list<const char*>;

// The scene's field reader: core::YamlFields and the scene's own value kinds.
struct Reader : core::YamlFields {
  using YamlFields::YamlFields;

  TermChoice term(const YAML::Node& n, const std::string& what) const {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "on" || s == "true" || s == "yes") return TermChoice::On;
    if (s == "off" || s == "false" || s == "no") return TermChoice::Off;
    if (s == "auto") return TermChoice::Auto;
    fail(n, msg(what, ": expected on, off or auto, found ", found(n)));
  }
  // {sequence: "321", angles: [deg, deg, deg]}
  Mat3 orientation(const YAML::Node& n, const std::string& what) const {
    only(n, what, {"sequence", "angles"});
    const std::string seq = n["sequence"] ? text(n["sequence"], what + ": sequence") : "123";
    core::euler_sequence_axes(seq, at(n) + ": " + what + ": sequence");
    const Vec3 a = vec3(required(n, "angles", what), what + ": angles") * kDeg;
    return core::euler_to_rotation(seq, a);
  }
};

std::string quoted(const std::string& kind, const std::string& name) { return msg(kind, " '", name, "'"); }

// ------------------------------------------------------------------ profiles

TimeProfile parse_profile(const Reader& rd, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {  // a bare number: constant
    TimeProfile p;
    p.amplitude = rd.number(n, what);
    return p;
  }
  if (!n.IsMap()) rd.fail(n, msg(what, ": expected a profile map {type: ..., ...} or a number, found ", Reader::found(n)));
  const std::string type = rd.text(rd.required(n, "type", what), what + ": type");
  TimeProfile p;
  try {
    p.shape = profile_shape_from_name(type);
  } catch (const InputError& e) {
    rd.fail(n["type"], msg(what, ": ", e.what()));
  }
  const std::string w = msg(what, " (", type, ")");
  switch (p.shape) {
    case ProfileShape::Constant: rd.only(n, w, {"type", "amplitude", "value"}); break;
    case ProfileShape::Step: rd.only(n, w, {"type", "amplitude", "start"}); break;
    case ProfileShape::PiecewiseLinear: rd.only(n, w, {"type", "points"}); break;
    case ProfileShape::Sine: rd.only(n, w, {"type", "amplitude", "frequency_hz", "phase", "offset"}); break;
    default: rd.only(n, w, {"type", "amplitude", "start", "duration"}); break;
  }
  if (n["amplitude"]) p.amplitude = rd.number(n["amplitude"], w + ": amplitude");
  if (n["value"]) p.amplitude = rd.number(n["value"], w + ": value");
  if (n["start"]) p.start = rd.number(n["start"], w + ": start");
  if (n["duration"]) p.duration = rd.number(n["duration"], w + ": duration");
  if (n["frequency_hz"]) p.frequency_hz = rd.number(n["frequency_hz"], w + ": frequency_hz");
  if (n["phase"]) p.phase = rd.number(n["phase"], w + ": phase") * kDeg;
  if (n["offset"]) p.offset = rd.number(n["offset"], w + ": offset");
  if (p.shape == ProfileShape::PiecewiseLinear) {
    const YAML::Node pts = rd.required(n, "points", w);
    if (!pts.IsSequence()) rd.fail(pts, w + ": points: expected a list of [t, value] pairs");
    for (size_t k = 0; k < pts.size(); ++k) {
      const auto v = rd.numbers(pts[k], msg(w, ": points[", k, "]"), 2);
      p.points.emplace_back(v[0], v[1]);
    }
  }
  if (p.shape == ProfileShape::Pulse || p.shape == ProfileShape::Ramp || p.shape == ProfileShape::HalfSine ||
      p.shape == ProfileShape::Versine || p.shape == ProfileShape::SpinUp)
    rd.required(n, "duration", w);
  if (p.shape == ProfileShape::Sine) rd.required(n, "frequency_hz", w);
  rd.check(n, [&] { validate_profile(p, w); });
  return p;
}

Profile as_function(const TimeProfile& p) {
  return [p](double t) { return p.value(t); };
}

// -------------------------------------------------------------------- bodies

struct BodyInfo {
  int line = 0;
  bool flexible = false;
};

BodySpec parse_rigid(const Reader& rd, const YAML::Node& n, const std::string& name) {
  const std::string w = quoted("body", name);
  rd.only(n, w, {"name", "type", "mass", "centre", "inertia", "inertia_q", "interfaces"});
  const double m = rd.positive(rd.required(n, "mass", w), w + ": mass");
  const Vec3 c = n["centre"] ? rd.vec3(n["centre"], w + ": centre") : Vec3::Zero();
  if (n["inertia"] && n["inertia_q"]) rd.fail(n, w + ": give either 'inertia' (about the centre) or 'inertia_q' (about q), not both");
  if (!n["inertia"] && !n["inertia_q"]) rd.fail(n, w + ": missing field 'inertia' (about the centre of mass)");
  Mat3 I_q;
  if (n["inertia"]) {
    const Mat3 I_c = rd.inertia(n["inertia"], w + ": inertia");
    I_q = I_c + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());  // parallel axes
  } else {
    I_q = rd.inertia(n["inertia_q"], w + ": inertia_q");
  }
  std::vector<std::pair<std::string, Vec3>> itfs;
  if (n["interfaces"]) {
    const YAML::Node im = n["interfaces"];
    if (!im.IsMap()) rd.fail(im, w + ": interfaces: expected a map name: [x, y, z], found " + Reader::found(im));
    for (auto it = im.begin(); it != im.end(); ++it) {
      const std::string in = it->first.Scalar();
      if (in == "q") rd.fail(it->first, w + ": interfaces: 'q' is the inboard node (at the origin); choose another name");
      if (std::any_of(itfs.begin(), itfs.end(), [&](const auto& i) { return i.first == in; }))
        rd.fail(it->first, w + ": interfaces: '" + in + "' given twice");
      itfs.emplace_back(in, rd.vec3(it->second, w + ": interfaces: " + in));
    }
  }
  BodySpec b;
  b.name = name;
  b.data = rigid_body_data(name, m, c, I_q, itfs);
  b.source = "rigid";
  return b;
}

// A per-mode list (its length is checked against the modes kept when the
// scene is resolved).
Located<VectorXd> per_mode(const Reader& rd, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence()) rd.fail(n, msg(what, ": expected a list of numbers, found ", Reader::found(n)));
  return {rd.vector(n, what), n.Mark().line};
}

BodySpec parse_flexible(const Reader& rd, const YAML::Node& n, const std::string& name, FlexibleRequest& r) {
  const std::string w = quoted("body", name);
  rd.only(n, w, {"name", "type", "modal_file", "modes", "cutoff_hz", "damping", "first_order", "second_order",
                 "geometric_stiffness", "eta0", "eta_dot0"});
  r.body = name;
  const YAML::Node fn = rd.required(n, "modal_file", w);
  r.modal_file = {rd.text(fn, w + ": modal_file"), fn.Mark().line};
  if (n["modes"] && n["cutoff_hz"]) rd.fail(n, w + ": give either 'modes' or 'cutoff_hz', not both");
  if (n["modes"]) {
    const long k = rd.integer(n["modes"], w + ": modes");
    if (k < 0) rd.fail(n["modes"], msg(w, ": modes: expected a count >= 0, found ", k));
    if (k > std::numeric_limits<int>::max())
      rd.fail(n["modes"], msg(w, ": modes: expected a count below 2^31, found ", k));
    r.cut = Located<modes::CutRequest>{modes::CutRequest::modes(static_cast<int>(k)), n["modes"].Mark().line};
  } else if (n["cutoff_hz"]) {
    r.cut = Located<modes::CutRequest>{modes::CutRequest::cutoff(rd.positive(n["cutoff_hz"], w + ": cutoff_hz")),
                                       n["cutoff_hz"].Mark().line};
  }
  if (n["damping"]) {
    const YAML::Node dn = n["damping"];
    const std::string what = w + ": damping (one ratio per kept mode)";
    if (dn.IsScalar()) r.damping = Located<double>{rd.number(dn, w + ": damping"), dn.Mark().line};
    else r.damping_per_mode = per_mode(rd, dn, what);
    const VectorXd z = dn.IsScalar() ? VectorXd::Constant(1, r.damping->value) : r.damping_per_mode->value;
    for (int i = 0; i < z.size(); ++i)
      if (z(i) < 0) rd.fail(dn, msg(w, ": damping: expected ratios >= 0, found ", z(i)));
  }
  if (n["eta0"]) r.eta0 = per_mode(rd, n["eta0"], w + ": eta0 (one per kept mode)");
  if (n["eta_dot0"]) r.eta_dot0 = per_mode(rd, n["eta_dot0"], w + ": eta_dot0 (one per kept mode)");
  BodySpec b;  // data, source and the per-mode vectors: resolve_scene
  b.name = name;
  if (n["first_order"]) b.first_order = rd.term(n["first_order"], w + ": first_order");
  if (n["second_order"]) b.second_order = rd.term(n["second_order"], w + ": second_order");
  if (n["geometric_stiffness"]) b.geometric_stiffness = rd.term(n["geometric_stiffness"], w + ": geometric_stiffness");
  return b;
}

// -------------------------------------------------------------------- joints

// A prescribed DOF: {coordinate: PROFILE} or {rate: PROFILE}; scale = deg -> rad for rotations.
struct PrescribedDof {
  TimeProfile profile;
  bool by_rate = false;
};

PrescribedDof parse_prescribed_dof(const Reader& rd, const YAML::Node& n, const std::string& what, double scale) {
  rd.only(n, what, {"coordinate", "rate"});
  if (n["coordinate"] && n["rate"]) rd.fail(n, what + ": give either 'coordinate' or 'rate', not both");
  if (!n["coordinate"] && !n["rate"]) rd.fail(n, what + ": missing field 'coordinate' or 'rate'");
  PrescribedDof d;
  d.by_rate = !n["coordinate"];
  const std::string key = d.by_rate ? "rate" : "coordinate";
  d.profile = parse_profile(rd, n[key], what + ": " + key).scaled(scale);
  return d;
}

JointSpec parse_joint(const Reader& rd, const YAML::Node& n, int index, std::string& type_out) {
  const std::string w0 = msg("joints[", index, "]");
  if (!n.IsMap()) rd.fail(n, w0 + ": expected a map of fields, found " + Reader::found(n));
  JointSpec j;
  j.name = rd.file_name_part(rd.required(n, "name", w0), w0 + ": name");
  const std::string w = quoted("joint", j.name);
  const std::string type = rd.text(rd.required(n, "type", w), w + ": type");
  type_out = type;
  Keys common = {"name", "type", "parent", "interface", "child", "position", "frame", "child_frame"};
  std::vector<const char*> allowed(common);
  auto allow = [&](Keys more) { allowed.insert(allowed.end(), more.begin(), more.end()); };
  if (type == "revolute") allow({"axis", "q0", "u0", "prescribed"});
  else if (type == "euler") allow({"sequence", "axes", "translations", "q0", "u0", "prescribed"});
  else if (type == "translation") allow({"translations", "q0", "u0", "prescribed"});
  else if (type == "spherical") allow({"orientation0", "quaternion0", "angular_velocity0"});
  else if (type == "free") allow({"position0", "orientation0", "quaternion0", "velocity0", "angular_velocity0"});
  else if (type != "locked")
    rd.fail(n["type"], msg(w, ": type: expected one of locked, revolute, euler, translation, spherical, free, found '",
                           type, "'"));
  // unknown fields first, so that a mistyped name is reported as such
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
      rd.fail(it->first, msg(w, ": unknown field '", key, "' for a ", type, " joint (expected one of: ",
                             join_names(allowed), ")"));
  }
  if (type == "locked") {
    j.type = JointType::Locked;
  } else if (type == "revolute") {
    j.rotation_axes = {rd.axis(rd.required(n, "axis", w), w + ": axis")};
  } else if (type == "euler") {
    if (n["sequence"] && n["axes"]) rd.fail(n, w + ": give either 'sequence' or 'axes', not both");
    if (n["sequence"]) {
      j.rotation_axes = core::euler_sequence_axes(rd.text(n["sequence"], w + ": sequence"), rd.at(n["sequence"]) + ": " + w + ": sequence");
    } else {
      j.rotation_axes = rd.axes(rd.required(n, "axes", w), w + ": axes");
    }
  } else if (type == "translation") {
    rd.required(n, "translations", w);
  } else if (type == "spherical") {
    j.type = JointType::Spherical;
  } else if (type == "free") {
    j.type = JointType::Free;
  }
  if (n["translations"]) j.translation_axes = rd.axes(n["translations"], w + ": translations");
  const int nt = static_cast<int>(j.translation_axes.size()), nr = static_cast<int>(j.rotation_axes.size());

  // connection
  const std::string parent = n["parent"] ? rd.text(n["parent"], w + ": parent") : "world";
  j.parent_body = parent == "world" ? "" : parent;
  if (n["interface"]) {
    if (j.parent_body.empty()) rd.fail(n["interface"], w + ": interface: the parent is world; use 'position' instead");
    j.parent_interface = rd.text(n["interface"], w + ": interface");
  } else if (!j.parent_body.empty()) {
    rd.fail(n, msg(w, ": missing field 'interface' (the node of parent body '", parent, "' that the joint acts at)"));
  }
  if (n["position"]) {
    if (!j.parent_body.empty()) rd.fail(n["position"], w + ": position: only for joints to world (a body's joint is at its interface)");
    j.p_WF = rd.vec3(n["position"], w + ": position");
  }
  if (n["frame"]) j.R_PF = rd.orientation(n["frame"], w + ": frame");
  if (n["child_frame"]) j.R_BM = rd.orientation(n["child_frame"], w + ": child_frame");
  j.child_body = rd.text(rd.required(n, "child", w), w + ": child");

  // initial values; rotations in degrees
  const int nv = nt + nr;
  auto scale_of = [&](int k) { return k < nt ? 1.0 : kDeg; };
  auto in_radians = [&](VectorXd v) {
    for (int k = 0; k < nv; ++k) v(k) *= scale_of(k);
    return v;
  };
  if (n["q0"])
    j.q0 = in_radians(rd.vector(n["q0"], msg(w, ": q0 (", nt, " translations then ", nr, " angles in degrees)"), nv));
  if (n["u0"])
    j.u0 = in_radians(rd.vector(n["u0"], msg(w, ": u0 (", nt, " velocities then ", nr, " rates in deg/s)"), nv));
  if (j.type == JointType::Spherical || j.type == JointType::Free) {
    Eigen::Vector4d quat(1, 0, 0, 0);
    if (n["orientation0"] && n["quaternion0"]) rd.fail(n, w + ": give either 'orientation0' or 'quaternion0', not both");
    if (n["orientation0"]) {
      const Eigen::Quaterniond qq(rd.orientation(n["orientation0"], w + ": orientation0"));
      quat << qq.w(), qq.x(), qq.y(), qq.z();
    }
    if (n["quaternion0"]) {
      quat = rd.vector(n["quaternion0"], w + ": quaternion0 (w, x, y, z)", 4);
      if (quat.norm() < 1e-12) rd.fail(n["quaternion0"], w + ": quaternion0: expected a nonzero quaternion");
      quat.normalize();
    }
    const Vec3 w0v = n["angular_velocity0"] ? Vec3(rd.vec3(n["angular_velocity0"], w + ": angular_velocity0 (deg/s, M axes)") * kDeg)
                                            : Vec3::Zero();
    if (j.type == JointType::Spherical) {
      j.q0 = quat;
      j.u0 = w0v;
    } else {
      const Vec3 p0 = n["position0"] ? rd.vec3(n["position0"], w + ": position0") : Vec3::Zero();
      const Vec3 v0 = n["velocity0"] ? rd.vec3(n["velocity0"], w + ": velocity0 (in F)") : Vec3::Zero();
      j.q0.resize(7);
      j.q0 << p0, quat;
      j.u0.resize(6);
      j.u0 << v0, w0v;
    }
  }
  if (n["prescribed"]) {
    const YAML::Node pn = n["prescribed"];
    std::vector<PrescribedDof> dofs;
    if (pn.IsMap()) {
      if (nv != 1) rd.fail(pn, msg(w, ": prescribed: the joint has ", nv, " DOFs; give a list with one entry per DOF"));
      dofs.push_back(parse_prescribed_dof(rd, pn, w + ": prescribed", scale_of(0)));
    } else if (pn.IsSequence()) {
      if (static_cast<int>(pn.size()) != nv)
        rd.fail(pn, msg(w, ": prescribed: expected ", nv, " entries (one per DOF), found ", pn.size()));
      for (int k = 0; k < nv; ++k)
        dofs.push_back(parse_prescribed_dof(rd, pn[k], msg(w, ": prescribed[", k, "]"), scale_of(k)));
    } else {
      rd.fail(pn, w + ": prescribed: expected {coordinate: PROFILE} or {rate: PROFILE}");
    }
    const VectorXd q0 = j.q0.size() ? j.q0 : VectorXd::Zero(nv);
    j.prescribed = [dofs, q0](double t) {
      JointMotion m;
      const int n = static_cast<int>(dofs.size());
      m.q.resize(n); m.v.resize(n); m.vdot.resize(n);
      for (int k = 0; k < n; ++k) {
        const TimeProfile& p = dofs[k].profile;
        if (dofs[k].by_rate) {
          m.q(k) = q0(k) + p.integral(t);
          m.v(k) = p.value(t);
          m.vdot(k) = p.rate(t);
        } else {
          m.q(k) = q0(k) + p.value(t);
          m.v(k) = p.rate(t);
          m.vdot(k) = p.accel(t);
        }
      }
      return m;
    };
  }
  return j;
}

// Checks names and the tree with the lines of the file (build_system checks them
// too, but cannot say where they are).
void check_tree(const Reader& rd, const YAML::Node& joints, const std::vector<JointSpec>& js,
                const std::map<std::string, BodyInfo>& bodies, std::vector<InterfaceUse>& uses) {
  std::map<std::string, size_t> joint_of;
  for (size_t k = 0; k < js.size(); ++k) {
    const JointSpec& j = js[k];
    const YAML::Node n = joints[k];
    const std::string w = quoted("joint", j.name);
    auto known = [&] { return join_names(bodies, [](const auto& body) { return body.first; }); };
    if (!bodies.count(j.child_body))
      rd.fail(n["child"], msg(w, ": child: unknown body '", j.child_body, "' (bodies: ", known(), ")"));
    if (joint_of.count(j.child_body))
      rd.fail(n["child"], msg(w, ": child: body '", j.child_body, "' already has inboard joint '",
                              js[joint_of[j.child_body]].name, "' (a tree has one per body)"));
    joint_of[j.child_body] = k;
    if (!j.parent_body.empty()) {
      auto it = bodies.find(j.parent_body);
      if (it == bodies.end())
        rd.fail(n["parent"], msg(w, ": parent: unknown body '", j.parent_body, "' (bodies: ", known(), ", or world)"));
      uses.push_back({"joint", j.name, w + ": interface", j.parent_body, j.parent_interface, n["interface"].Mark().line});
    }
    for (size_t m = 0; m < k; ++m)
      if (js[m].name == j.name) rd.fail(n["name"], msg(w, ": a joint of this name is defined above"));
  }
  for (const auto& [name, info] : bodies)
    if (!joint_of.count(name))
      throw InputError(msg(rd.file(), ":", info.line, ": body '", name, "': no joint has it as child (every body needs an inboard joint)"));
  // Loops: follow parents from each body; a chain longer than the body count never reaches world.
  for (size_t k = 0; k < js.size(); ++k) {
    std::string b = js[k].child_body;
    std::vector<std::string> chain = {b};
    for (size_t steps = 0; steps <= js.size(); ++steps) {
      const std::string& p = js[joint_of[b]].parent_body;
      if (p.empty()) break;
      if (std::count(chain.begin(), chain.end(), p)) {
        std::string loop;
        for (const auto& c : chain) loop += c + " -> ";
        rd.fail(joints[k], msg(quoted("joint", js[k].name), ": loop in the tree: ", loop, p,
                               " never reaches world"));
      }
      chain.push_back(p);
      b = p;
    }
  }
}

// --------------------------------------------------------------------- loads

void parse_load(const Reader& rd, const YAML::Node& n, int index, Scene& sc, const std::map<std::string, BodyInfo>& bodies) {
  SystemSpec& spec = sc.spec;
  const std::vector<JointSpec>& joints = spec.joints;
  const std::string w0 = msg("loads[", index, "]");
  if (!n.IsMap()) rd.fail(n, w0 + ": expected a map of fields, found " + Reader::found(n));
  const std::string name = rd.text(rd.required(n, "name", w0), w0 + ": name");
  const std::string w = quoted("load", name);
  auto profile = [&]() { return n["profile"] ? parse_profile(rd, n["profile"], w + ": profile") : TimeProfile{}; };
  if (n["joint"]) {
    rd.only(n, w, {"name", "joint", "direction", "profile"});
    const TimeProfile prof = profile();
    JointLoadSpec l;
    l.name = name;
    l.joint = rd.text(n["joint"], w + ": joint");
    auto it = std::find_if(joints.begin(), joints.end(), [&](const JointSpec& j) { return j.name == l.joint; });
    if (it == joints.end()) rd.fail(n["joint"], msg(w, ": joint: unknown joint '", l.joint, "'"));
    const int nv = it->type == JointType::Axes ? static_cast<int>(it->translation_axes.size() + it->rotation_axes.size())
                   : it->type == JointType::Spherical ? 3
                   : it->type == JointType::Free     ? 6
                                                     : 0;
    if (nv == 0) rd.fail(n["joint"], msg(w, ": joint '", l.joint, "' is locked (no DOF to load)"));
    if (n["direction"]) {
      l.direction = rd.vector(n["direction"], msg(w, ": direction (one per DOF of joint '", l.joint, "')"), nv);
    } else {
      if (nv != 1) rd.fail(n, msg(w, ": missing field 'direction' (joint '", l.joint, "' has ", nv, " DOFs)"));
      l.direction = VectorXd::Ones(1);
    }
    l.profile = as_function(prof);
    spec.joint_loads.push_back(l);
  } else if (n["body"]) {
    rd.only(n, w, {"name", "body", "interface", "force", "torque", "frame", "profile"});
    const TimeProfile prof = profile();
    NodeLoadSpec l;
    l.name = name;
    l.body = rd.text(n["body"], w + ": body");
    auto it = bodies.find(l.body);
    if (it == bodies.end()) rd.fail(n["body"], msg(w, ": body: unknown body '", l.body, "'"));
    l.interface = rd.text(rd.required(n, "interface", w), w + ": interface");
    sc.interface_uses.push_back({"load", name, w + ": interface", l.body, l.interface, n["interface"].Mark().line});
    if (!n["force"] && !n["torque"]) rd.fail(n, w + ": expected 'force' and/or 'torque'");
    if (n["force"]) l.force = rd.vec3(n["force"], w + ": force");
    if (n["torque"]) l.torque = rd.vec3(n["torque"], w + ": torque");
    const std::string fr = n["frame"] ? rd.text(n["frame"], w + ": frame") : "world";
    if (fr == "world") l.frame = LoadFrame::World;
    else if (fr == "body") l.frame = LoadFrame::Body;
    else rd.fail(n["frame"], msg(w, ": frame: expected world or body, found '", fr, "'"));
    l.profile = as_function(prof);
    spec.node_loads.push_back(l);
  } else {
    rd.fail(n, w + ": expected a field 'joint' (joint load) or 'body' (node load)");
  }
}

// ------------------------------------------------------------------- outputs

void parse_output(const Reader& rd, const YAML::Node& n, Scene& sc, const std::map<std::string, BodyInfo>& bodies) {
  rd.only(n, "output", {"interval", "euler", "signals"});
  if (n["interval"]) sc.output.interval = rd.positive(n["interval"], "output: interval");
  if (n["euler"]) {
    sc.output.euler = rd.text(n["euler"], "output: euler");
    core::euler_sequence_axes(sc.output.euler, rd.at(n["euler"]) + ": output: euler");
  }
  if (!n["signals"]) return;
  const YAML::Node s = n["signals"];
  if (!s.IsSequence()) rd.fail(s, "output: signals: expected a list");
  auto body_known = [&](const YAML::Node& v, const std::string& what) {
    const std::string b = rd.text(v, what);
    if (!bodies.count(b)) rd.fail(v, msg(what, ": unknown body '", b, "'"));
    return b;
  };
  for (size_t k = 0; k < s.size(); ++k) {
    const YAML::Node e = s[k];
    const std::string w = msg("output: signals[", k, "]");
    const int line = e.Mark().line + 1;
    auto push = [&](SignalSpec::Kind kind, const std::string& body = "", const std::string& itf = "",
                    const std::string& joint = "", const std::string& euler = "") {
      SignalSpec sp;
      sp.kind = kind; sp.body = body; sp.interface = itf; sp.joint = joint;
      sp.euler = euler.empty() ? sc.output.euler : euler;
      sp.line = line;
      sc.output.signals.push_back(sp);
    };
    if (e.IsScalar()) {
      const std::string v = e.Scalar();
      if (v == "joints") {
        for (const auto& j : sc.spec.joints) push(SignalSpec::Kind::Joint, "", "", j.name);
      } else if (v == "modal") {
        for (const auto& b : sc.spec.bodies)
          if (bodies.at(b.name).flexible) push(SignalSpec::Kind::Modal, b.name);
      } else if (v == "bodies") {
        for (const auto& b : sc.spec.bodies) push(SignalSpec::Kind::Body, b.name);
      } else if (v == "nodes") {  // every interface: resolve_scene expands an empty one
        for (const auto& b : sc.spec.bodies) push(SignalSpec::Kind::Node, b.name);
      } else if (v == "energy") {
        push(SignalSpec::Kind::Energy);
      } else if (v == "momentum") {
        push(SignalSpec::Kind::Momentum);
      } else {
        rd.fail(e, msg(w, ": expected joints, modal, bodies, nodes, energy, momentum or a map, found '", v, "'"));
      }
      continue;
    }
    rd.only(e, w, {"joint", "body", "interface", "modal", "euler"});
    std::string euler;
    if (e["euler"]) {
      euler = rd.text(e["euler"], w + ": euler");
      core::euler_sequence_axes(euler, rd.at(e["euler"]) + ": " + w + ": euler");
    }
    if (e["joint"]) {
      const std::string j = rd.text(e["joint"], w + ": joint");
      if (std::none_of(sc.spec.joints.begin(), sc.spec.joints.end(), [&](const JointSpec& x) { return x.name == j; }))
        rd.fail(e["joint"], msg(w, ": joint: unknown joint '", j, "'"));
      push(SignalSpec::Kind::Joint, "", "", j);
    } else if (e["modal"]) {
      const std::string b = body_known(e["modal"], w + ": modal");
      if (!bodies.at(b).flexible) rd.fail(e["modal"], msg(w, ": modal: body '", b, "' is rigid (no modal coordinates)"));
      push(SignalSpec::Kind::Modal, b);
    } else if (e["body"]) {
      const std::string b = body_known(e["body"], w + ": body");
      if (e["interface"]) {
        const std::string i = rd.text(e["interface"], w + ": interface");
        sc.interface_uses.push_back({"signal", w, w + ": interface", b, i, e["interface"].Mark().line});
        push(SignalSpec::Kind::Node, b, i, "", euler);
      } else {
        push(SignalSpec::Kind::Body, b, "", "", euler);
      }
    } else {
      rd.fail(e, w + ": expected a field joint, body (with interface for a node) or modal");
    }
  }
}

}  // namespace

// ------------------------------------------------------------------- the scene

Scene parse_scene_text(const std::string& text, const std::string& name) {
  Reader rd{name};
  const YAML::Node root = rd.load(text);
  if (!root.IsMap()) throw InputError(msg(name, ": expected a map of scene fields at the top"));
  rd.only(root, "scene", {"description", "units", "gravity", "terms", "bodies", "joints", "loads", "integrator", "t_end",
                          "output", "linearize", "dynamics"});
  Scene sc;
  sc.path = name;
  sc.units = rd.text(rd.required(root, "units", "scene"), "units");
  rd.check(root["units"], [&] { return core::require_known_units(sc.units, "units"); });
  sc.spec.units = sc.units;
  if (root["gravity"]) sc.spec.gravity_W = rd.vec3(root["gravity"], "gravity");
  if (root["terms"]) {
    rd.only(root["terms"], "terms", {"first_order", "second_order", "geometric_stiffness"});
    if (root["terms"]["geometric_stiffness"])
      sc.spec.geometric_stiffness = rd.term(root["terms"]["geometric_stiffness"], "terms: geometric_stiffness");
    if (root["terms"]["first_order"]) sc.spec.first_order = rd.term(root["terms"]["first_order"], "terms: first_order");
    if (root["terms"]["second_order"]) sc.spec.second_order = rd.term(root["terms"]["second_order"], "terms: second_order");
  }

  if (root["dynamics"]) {
    const YAML::Node dn = root["dynamics"];
    if (!dn.IsMap()) rd.fail(dn, "dynamics: expected a map with the field algorithm, found " + Reader::found(dn));
    rd.only(dn, "dynamics", {"algorithm"});
    if (dn["algorithm"]) {
      const std::string a = rd.text(dn["algorithm"], "dynamics: algorithm");
      if (a == "articulated") sc.spec.dynamics = DynamicsAlgorithm::Articulated;
      else if (a == "composite") sc.spec.dynamics = DynamicsAlgorithm::Composite;
      else rd.fail(dn["algorithm"], msg("dynamics: algorithm: expected articulated or composite, found '", a, "'"));
    }
  }

  // bodies
  const YAML::Node bn = rd.required(root, "bodies", "scene");
  if (!bn.IsSequence() || bn.size() == 0) rd.fail(bn, "bodies: expected a list of bodies");
  std::map<std::string, BodyInfo> bodies;
  for (size_t k = 0; k < bn.size(); ++k) {
    const YAML::Node n = bn[k];
    const std::string w0 = msg("bodies[", k, "]");
    if (!n.IsMap()) rd.fail(n, w0 + ": expected a map of fields, found " + Reader::found(n));
    // Names become dataset names of the history ("<body>.position").
    const std::string bname = rd.file_name_part(rd.required(n, "name", w0), w0 + ": name");
    if (bname == "world") rd.fail(n["name"], w0 + ": name: 'world' is the inertial frame; choose another name");
    if (bodies.count(bname)) rd.fail(n["name"], msg("body '", bname, "': defined twice (first at line ", bodies[bname].line, ")"));
    const std::string type = rd.text(rd.required(n, "type", quoted("body", bname)), quoted("body", bname) + ": type");
    BodyInfo info;
    info.line = n.Mark().line + 1;
    info.flexible = type == "flexible";
    if (type == "rigid") {
      sc.spec.bodies.push_back(parse_rigid(rd, n, bname));
    } else if (type == "flexible") {
      sc.flexible.emplace_back();
      sc.spec.bodies.push_back(parse_flexible(rd, n, bname, sc.flexible.back()));
    } else {
      rd.fail(n["type"], msg("body '", bname, "': type: expected rigid or flexible, found '", type, "'"));
    }
    bodies[bname] = info;
    sc.body_line[bname] = info.line;
  }

  // joints
  const YAML::Node jn = rd.required(root, "joints", "scene");
  if (!jn.IsSequence()) rd.fail(jn, "joints: expected a list of joints");
  for (size_t k = 0; k < jn.size(); ++k) {
    std::string type;
    sc.spec.joints.push_back(parse_joint(rd, jn[k], static_cast<int>(k), type));
    sc.joint_line[sc.spec.joints.back().name] = jn[k].Mark().line + 1;
  }
  check_tree(rd, jn, sc.spec.joints, bodies, sc.interface_uses);

  // loads
  if (root["loads"]) {
    const YAML::Node ln = root["loads"];
    if (!ln.IsSequence()) rd.fail(ln, "loads: expected a list of loads");
    std::set<std::string> names;
    for (size_t k = 0; k < ln.size(); ++k) {
      parse_load(rd, ln[k], static_cast<int>(k), sc, bodies);
      const std::string ln_name = ln[k]["name"].Scalar();
      if (!names.insert(ln_name).second) rd.fail(ln[k]["name"], msg("load '", ln_name, "': defined twice"));
      sc.load_line[ln_name] = ln[k].Mark().line + 1;
    }
  }

  // integrator
  if (root["integrator"]) {
    const YAML::Node in = root["integrator"];
    rd.only(in, "integrator",
            {"method", "rtol", "atol", "step", "max_step", "order", "max_steps", "jacobian", "rho_inf"});
    if (in["method"])
      sc.integrator.method =
          rd.check(in["method"], [&] { return method_from_name(rd.text(in["method"], "integrator: method")); });
    if (in["rtol"]) {
      sc.integrator.rtol = rd.positive(in["rtol"], "integrator: rtol");
      rd.check(in["rtol"], [&] {
        return core::require_in_range(sc.integrator.rtol, 0, 0.5, "integrator: rtol",
                                      "a relative tolerance in (0, 0.5] (e.g. 1e-6)");
      });
    }
    if (in["atol"]) sc.integrator.atol = rd.positive(in["atol"], "integrator: atol");
    if (in["step"]) sc.integrator.step = rd.positive(in["step"], "integrator: step");
    if (in["max_step"]) sc.integrator.max_step = rd.positive(in["max_step"], "integrator: max_step");
    if (in["order"]) {
      // The orders SUNDIALS provides: CVODE BDF 1..5, ARKODE ERK tables 2..8, DIRK 2..5; generalized-alpha is 2.
      const long order = rd.integer(in["order"], "integrator: order");
      const Method m = sc.integrator.method;
      const long lo = m == Method::CvodeBdf ? 1 : 2,
                 hi = m == Method::GeneralizedAlpha ? 2 : m == Method::CvodeBdf || m == Method::FixedDirk ? 5 : 8;
      if (order < lo || order > hi)
        rd.fail(in["order"], msg("integrator: order: ", method_name(m), " takes an order from ", lo, " to ", hi,
                                 ", found ", order));
      sc.integrator.order = static_cast<int>(order);
    }
    if (in["jacobian"]) {
      sc.integrator.jacobian =
          rd.check(in["jacobian"], [&] { return jacobian_from_name(rd.text(in["jacobian"], "integrator: jacobian")); });
      const Method m = sc.integrator.method;
      if (m != Method::CvodeBdf && m != Method::FixedDirk && m != Method::GeneralizedAlpha)
        rd.fail(in["jacobian"], msg("integrator: jacobian: ", method_name(m),
                                    " is explicit and uses no Jacobian (only cvode-bdf, fixed-dirk and "
                                    "generalized-alpha do)"));
    }
    if (in["rho_inf"]) {
      if (sc.integrator.method != Method::GeneralizedAlpha)
        rd.fail(in["rho_inf"], msg("integrator: rho_inf: only generalized-alpha takes rho_inf (method is ",
                                   method_name(sc.integrator.method), ")"));
      sc.integrator.rho_inf = rd.number(in["rho_inf"], "integrator: rho_inf");
      rd.check(in["rho_inf"], [&] { return generalized_alpha_parameters(sc.integrator.rho_inf); });
    }
    if (in["max_steps"])
      sc.integrator.max_steps = rd.check(in["max_steps"], [&] {
        return core::require_count(rd.number(in["max_steps"], "integrator: max_steps"), 1,
                                   static_cast<long>(core::kMaxSteps.value()), "integrator: max_steps");
      });
    if (sc.integrator.max_steps <= 0) rd.fail(in["max_steps"], "integrator: max_steps: expected a positive count");
  }
  if (root["t_end"]) sc.t_end = rd.positive(root["t_end"], "t_end");

  if (root["output"]) parse_output(rd, root["output"], sc, bodies);
  if (sc.output.signals.empty()) {
    // default: joints, modal coordinates, energy, momentum
    YAML::Node d = YAML::Load("{signals: [joints, modal, energy, momentum]}");
    const double interval = sc.output.interval;
    const std::string euler = sc.output.euler;
    parse_output(rd, d, sc, bodies);
    sc.output.interval = interval;
    sc.output.euler = euler;
  }
  if (root["output"] && root["output"]["interval"])
    rd.check(root["output"]["interval"], [&] { check_scene_limits(sc); });
  else
    rd.check(root["t_end"] ? root["t_end"] : root, [&] { check_scene_limits(sc); });
  if (root["linearize"]) {
    const YAML::Node l = root["linearize"];
    rd.only(l, "linearize", {"inputs"});
    if (l["inputs"]) {
      if (!l["inputs"].IsSequence()) rd.fail(l["inputs"], "linearize: inputs: expected a list of load names");
      for (size_t k = 0; k < l["inputs"].size(); ++k) {
        const std::string in = rd.text(l["inputs"][k], "linearize: inputs");
        if (!sc.load_line.count(in)) rd.fail(l["inputs"][k], msg("linearize: inputs: unknown load '", in, "'"));
        sc.linearize_inputs.push_back(in);
      }
    }
  }
  return sc;
}

}  // namespace fmbd::multibody
