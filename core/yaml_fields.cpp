#include "core/yaml_fields.hpp"

#include <cmath>

#include "core/validate.hpp"

namespace fmbd::core {

std::string YamlFields::at_line(int line0) const {
  if (line0 < 0) return file_;
  if (line0 < included_lines_) return msg(included_, ":", line0 + 1);
  return msg(file_, ":", line0 - included_lines_ + 1);
}

YAML::Node YamlFields::load(const std::string& text) const {
  refuse_duplicate_keys(text, [&](int line0) { return at_line(line0); });
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(msg(at_line(e.mark.line), ": not valid YAML: ", e.msg));
  }
}

std::string YamlFields::found(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return msg("a list of ", n.size());
  if (n.IsMap()) return "a map";
  return "nothing";
}

std::string YamlFields::dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void YamlFields::only(const YAML::Node& map, const std::string& what, std::initializer_list<const char*> allowed) const {
  if (!map.IsMap()) fail(map, msg(what, ": expected a map of fields, found ", found(map)));
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, msg(what, ": expected a field name as key, found ", found(it->first)));
    const std::string& name = it->first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || name == a;
    if (!ok) fail(it->first, msg(what, ": unknown field '", name, "' (expected one of: ", join_names(allowed), ")"));
  }
}

YAML::Node YamlFields::required(const YAML::Node& map, const char* name, const std::string& what) const {
  if (!map[name]) fail(map, msg(what, ": missing field '", name, "'"));
  return map[name];
}

double YamlFields::number(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, msg(what, ": expected a number, found ", found(n)));
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, msg(what, ": expected a number, found ", found(n)));
  }
  if (!std::isfinite(v)) fail(n, msg(what, ": expected a finite number, found ", found(n)));
  return v;
}

double YamlFields::positive(const YAML::Node& n, const std::string& what) const {
  const double v = number(n, what);
  if (!(v > 0)) fail(n, msg(what, ": expected a positive number, found ", found(n)));
  return v;
}

long YamlFields::integer(const YAML::Node& n, const std::string& what) const {
  double v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, msg(what, ": expected an integer, found ", found(n)));
  }
  if (v != std::floor(v)) fail(n, msg(what, ": expected an integer, found ", found(n)));
  if (std::abs(v) > 1e15) fail(n, msg(what, ": expected an integer of magnitude at most 1e15, found ", found(n)));
  return static_cast<long>(v);
}

bool YamlFields::flag(const YAML::Node& n, const std::string& what) const {
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(n, msg(what, ": expected true or false, found ", found(n)));
}

std::string YamlFields::text(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, msg(what, ": expected a name, found ", found(n)));
  return n.Scalar();
}

std::string YamlFields::key(const YAML::Node& k, const std::string& what) const {
  if (!k.IsScalar() || k.Scalar().empty()) fail(k, msg(what, ": expected a name as key, found ", found(k)));
  return k.Scalar();
}

std::string YamlFields::file_name_part(const YAML::Node& n, const std::string& what) const {
  const std::string v = text(n, what);
  check(n, [&] { require_file_name_safe(v, what); });
  return v;
}

std::vector<double> YamlFields::numbers(const YAML::Node& n, const std::string& what, int expected) const {
  if (n.IsScalar() && expected < 0) return {number(n, what)};
  if (!n.IsSequence()) fail(n, msg(what, ": expected a list of numbers, found ", found(n)));
  if (expected >= 0 && static_cast<int>(n.size()) != expected)
    fail(n, msg(what, ": expected ", expected, " numbers, found ", found(n)));
  std::vector<double> v;
  for (size_t k = 0; k < n.size(); ++k) v.push_back(number(n[k], msg(what, "[", k, "]")));
  return v;
}

Eigen::VectorXd YamlFields::vector(const YAML::Node& n, const std::string& what, int expected) const {
  const auto v = numbers(n, what, expected);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Vector3d YamlFields::vec3(const YAML::Node& n, const std::string& what) const { return vector(n, what, 3); }

Eigen::Vector3d YamlFields::axis(const YAML::Node& n, const std::string& what) const {
  const Eigen::Vector3d a = vec3(n, what);
  if (!(a.norm() > 0)) fail(n, msg(what, ": expected a nonzero axis, got '", dump(n), "'"));
  return a;
}

std::vector<Eigen::Vector3d> YamlFields::axes(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence() || n.size() == 0) fail(n, what + ": expected a list of [x, y, z] axes");
  std::vector<Eigen::Vector3d> out;
  for (size_t k = 0; k < n.size(); ++k) out.push_back(vec3(n[k], msg(what, "[", k, "]")));
  for (size_t k = 0; k < out.size(); ++k)
    if (!(out[k].norm() > 0)) fail(n, msg(what, "[", k, "]: expected a nonzero axis"));
  return out;
}

Eigen::Matrix3d YamlFields::mat3(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence() || n.size() != 3) fail(n, msg(what, ": expected 3 rows of 3 numbers, found ", found(n)));
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) m.row(r) = vec3(n[r], msg(what, " row ", r + 1)).transpose();
  return m;
}

Eigen::Matrix3d YamlFields::inertia(const YAML::Node& n, const std::string& what, bool definite) const {
  const bool diagonal = n.IsSequence() && n.size() == 3 && n[0].IsScalar();
  const Eigen::Matrix3d I = diagonal ? Eigen::Matrix3d(vec3(n, what).asDiagonal()) : mat3(n, what);
  check(n, [&] { require_physical_inertia(I, what, definite); });
  return I;
}

std::vector<YAML::Node> YamlFields::scalars(const YAML::Node& n, const std::string& what) const {
  std::vector<YAML::Node> out;
  if (n.IsScalar()) out.push_back(n);
  else if (n.IsSequence())
    for (const auto& e : n) {
      if (!e.IsScalar()) fail(e, msg(what, ": expected a value, found ", found(e)));
      out.push_back(e);
    }
  else fail(n, msg(what, ": expected a value or a list of values, found ", found(n)));
  if (out.empty()) fail(n, msg(what, ": expected at least one value, found an empty list"));
  return out;
}

}  // namespace fmbd::core
