#pragma once
// Typed reading of YAML fields, the one way every input file (component spec,
// scene, sweep) is read: each value is checked for its type and range, and
// every message starts "FILE:LINE: field: expected ..., found ...". A map
// holds only the fields the reader names (a mistyped field is an error, never
// ignored).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/errors.hpp"

namespace fmbd::core {

class YamlFields {
 public:
  explicit YamlFields(std::string file) : file_(std::move(file)) {}
  /// The document is an included file's text (its first `lines` lines)
  /// followed by `file`'s: lines are reported in the file they came from.
  YamlFields(std::string file, std::string included, int lines)
      : file_(std::move(file)), included_(std::move(included)), included_lines_(lines) {}

  const std::string& file() const { return file_; }
  /// Loads the document's text: a repeated key (core/validate.hpp) or a syntax
  /// error is an InputError "FILE:LINE: ...".
  YAML::Node load(const std::string& text) const;
  /// "FILE:LINE" of the node (or FILE when it has no mark).
  std::string at(const YAML::Node& n) const { return at_line(n.Mark().line); }
  std::string at_line(int line0) const;
  bool from_included(const YAML::Node& n) const { return n.Mark().line >= 0 && n.Mark().line < included_lines_; }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const { throw InputError(at(n) + ": " + what); }
  /// How a found value reads in a message: 'text', a list of N, a map, nothing.
  static std::string found(const YAML::Node& n);
  /// The node as YAML flow text ("[0, 0, 0]"), for messages that quote it.
  static std::string dump(const YAML::Node& n);

  /// A map whose keys are all names in `allowed`.
  void only(const YAML::Node& map, const std::string& what, std::initializer_list<const char*> allowed) const;
  YAML::Node required(const YAML::Node& map, const char* key, const std::string& what) const;

  double number(const YAML::Node& n, const std::string& what) const;  ///< finite
  double positive(const YAML::Node& n, const std::string& what) const;
  long integer(const YAML::Node& n, const std::string& what) const;   ///< |v| <= 1e15
  bool flag(const YAML::Node& n, const std::string& what) const;      ///< true/false (yes/no, on/off)
  std::string text(const YAML::Node& n, const std::string& what) const;  ///< a nonempty scalar
  std::string key(const YAML::Node& k, const std::string& what) const;   ///< a map key that is a name
  /// A name that becomes part of an output file or dataset name (require_file_name_safe).
  std::string file_name_part(const YAML::Node& n, const std::string& what) const;
  /// A list of numbers (exactly `expected` when >= 0; a bare number when expected < 0).
  std::vector<double> numbers(const YAML::Node& n, const std::string& what, int expected = -1) const;
  Eigen::VectorXd vector(const YAML::Node& n, const std::string& what, int expected = -1) const;
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) const;
  Eigen::Vector3d axis(const YAML::Node& n, const std::string& what) const;  ///< a nonzero vec3
  /// A nonempty list of nonzero [x, y, z] axes.
  std::vector<Eigen::Vector3d> axes(const YAML::Node& n, const std::string& what) const;
  Eigen::Matrix3d mat3(const YAML::Node& n, const std::string& what) const;  ///< 3 rows of 3
  /// A rigid inertia dyadic: [Ixx, Iyy, Izz] (a diagonal) or 3 rows of 3,
  /// checked by require_physical_inertia (core/validate.hpp).
  Eigen::Matrix3d inertia(const YAML::Node& n, const std::string& what, bool definite = false) const;
  /// A scalar or a nonempty list of scalars.
  std::vector<YAML::Node> scalars(const YAML::Node& n, const std::string& what) const;

  /// Runs a check (e.g. of core/validate.hpp); its InputError is located at n.
  template <class F>
  auto check(const YAML::Node& n, F&& f) const {
    try {
      return f();
    } catch (const InputError& e) {
      fail(n, e.what());
    }
  }

 private:
  std::string file_;
  std::string included_;
  int included_lines_ = 0;
};

}  // namespace fmbd::core
