#pragma once
// The scene file (YAML) -> a SystemSpec plus the run options (issue 5 item 1).
// The format is documented, every field with its units and default, in
// docs/scene.md (tests/scene/scene_doc_test.cpp parses its examples); in short:
//
//   units: SI                       # every modal file must say the same
//   gravity: [0, -9.81, 0]          # in W (length/s^2), default 0
//   terms: {first_order: auto, second_order: auto, geometric_stiffness: auto}   # also per body
//   bodies:
//     - {name: link, type: rigid, mass: 1, centre: [0.5, 0, 0], inertia: [..],
//        interfaces: {tip: [1, 0, 0]}}                    # the inboard node is "q"
//     - {name: beam, type: flexible, modal_file: beam.pinned.h5, modes: 4,
//        damping: 0.01, eta0: [...], eta_dot0: [...]}
//   joints:
//     - {name: pin, type: revolute, parent: world, child: link, axis: [0, 0, 1],
//        q0: [10], u0: [0]}                              # degrees, deg/s
//   loads:
//     - {name: tau, joint: pin, profile: {type: pulse, amplitude: 1, start: 0, duration: 0.1}}
//     - {name: push, body: link, interface: tip, force: [0, 1, 0], frame: world}
//   integrator: {method: cvode-bdf, rtol: 1e-8, atol: 1e-10}   # also step, max_step, order,
//                                   # max_steps, jacobian: modal | difference-quotient (integrate.hpp)
//   t_end: 10
//   output: {interval: 0.01, euler: "123", signals: [joints, modal, energy, momentum]}
//
// Angles in the file are degrees (rates deg/s), converted to radians here.
// Every error is an InputError "SCENE:LINE: <what>" naming the field.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "modes/mode_cut.hpp"
#include "multibody/integrate.hpp"
#include "multibody/profiles.hpp"
#include "multibody/system.hpp"

namespace fmbd::multibody {

/// One requested output signal group (expanded into datasets by output.hpp).
struct SignalSpec {
  enum class Kind { Joint, Body, Node, Modal, Energy, Momentum };
  Kind kind = Kind::Joint;
  std::string joint;      ///< Joint
  std::string body;       ///< Body, Node, Modal
  std::string interface;  ///< Node ("" until resolve_scene: every interface of the body)
  std::string euler;      ///< Body, Node: Euler sequence of the angle signal ("123", "321", "313", ...)
  int line = 0;           ///< in the scene file (1-based), for messages
};

struct OutputSpec {
  double interval = 0;             ///< sampling interval; 0 = t_end / 1000
  std::string euler = "123";       ///< default Euler sequence
  std::vector<SignalSpec> signals; ///< empty in the file = joints, modal, energy, momentum
};

/// A value of the scene file with the (0-based) line it was read from.
template <class T>
struct Located {
  T value{};
  int line0 = -1;
};

/// A flexible body as the scene file asks for it, before its modal file is
/// read: the resolve step reads the file, applies the cut and sizes the
/// per-mode vectors to the modes kept.
struct FlexibleRequest {
  std::string body;
  Located<std::string> modal_file;               ///< as written in the scene
  std::optional<Located<modes::CutRequest>> cut;  ///< modes: or cutoff_hz:; none = every mode
  std::optional<Located<double>> damping;        ///< one ratio for every kept mode
  std::optional<Located<VectorXd>> damping_per_mode, eta0, eta_dot0;  ///< one value per kept mode
};

/// A body's interface named by a joint, load or output signal; checked when
/// the bodies' interfaces are known (a flexible body's are in its modal file).
struct InterfaceUse {
  std::string owner_kind, owner;  ///< "joint", "load" or "signal", and its name
  std::string what;               ///< the field, for the message ("joint 'pin': interface")
  std::string body, interface;
  int line0 = -1;
};

struct Scene {
  std::string path;                ///< the scene file as given
  std::string units;
  SystemSpec spec;
  IntegratorOptions integrator;
  double t_end = 1;
  OutputSpec output;
  std::vector<std::string> linearize_inputs;  ///< empty = every load
  /// Lines (1-based) of the named bodies, joints and loads, for messages.
  std::map<std::string, int> body_line, joint_line, load_line;
  /// "  body beam: beam.pinned.h5 (12 modes in the file, 4 kept: modes: 4)" etc.
  std::vector<std::string> notes;

  /// Parsed but not yet resolved (parse_scene_text): the flexible bodies'
  /// BodySpec::data is null until resolve_scene reads their modal files.
  std::vector<FlexibleRequest> flexible;
  std::vector<InterfaceUse> interface_uses;
  bool resolved = false;
};

/// Parse, then resolve. Parsing reads the scene's text only: every field is
/// checked for type and range, the tree for names and loops; it reads no
/// modal file. Resolving reads the flexible bodies' modal files, applies
/// their cuts, sizes the per-mode vectors and checks the interfaces named.

/// Parses a scene's text (`name` is used in messages).
Scene parse_scene_text(const std::string& yaml_text, const std::string& name);
/// Resolves a parsed scene; relative modal-file names are read from `modal_dir`.
void resolve_scene(Scene& scene, const std::string& modal_dir);

/// Where a scene's relative modal-file names are read: `modal_dir` when given
/// (mbrun --modal-dir), else the folder of the scene file `path` (".": none).
std::string modal_folder(const std::string& path, const std::string& modal_dir);
/// Reads, parses and resolves a scene file, its modal files from modal_folder.
Scene read_scene(const std::string& path, const std::string& modal_dir = "");
/// parse_scene_text then resolve_scene(base_dir).
Scene parse_scene(const std::string& yaml_text, const std::string& name, const std::string& base_dir);

/// The limits on what a run of the scene may allocate (core/validate.hpp):
/// t_end finite and > 0, t_end / output interval within FMBD_MAX_SAMPLES.
/// read_scene checks them; call again after overriding t_end or the interval.
void check_scene_limits(const Scene& scene);

/// build_system(scene.spec), with an engine InputError that names a body,
/// joint or load prefixed by "SCENE:LINE: ".
System build_scene_system(const Scene& scene);

}  // namespace fmbd::multibody
