#include "core/validate.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

namespace fmbd::core {

double require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw InputError(msg(what, ": expected a finite number, found ", v));
  return v;
}

double require_in_range(double v, double lo, double hi, const std::string& what, const std::string& expected) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    throw InputError(msg(what, ": expected ", expected.empty() ? msg("a number in [", lo, ", ", hi, "]") : expected,
                         ", found ", v));
  return v;
}

double require_positive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0)) throw InputError(msg(what, ": expected a finite number > 0, found ", v));
  return v;
}

long require_count(double v, long lo, long hi, const std::string& what) {
  // Compare as doubles first: a cast of 1e30 (or NaN) to long is undefined.
  if (!(std::isfinite(v) && v == std::floor(v) && v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
    throw InputError(msg(what, ": expected a whole number from ", lo, " to ", hi, ", found ", v));
  return static_cast<long>(v);
}

void require_physical_inertia(const Eigen::Matrix3d& I, const std::string& what, bool definite) {
  if (!I.allFinite()) throw InputError(msg(what, ": expected finite numbers, found a NaN or infinite entry"));
  const double scale = I.cwiseAbs().maxCoeff();
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw InputError(msg(what, ": expected a symmetric inertia, found [", I.row(0), "; ", I.row(1), "; ", I.row(2), "]"));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (I + I.transpose()), Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = es.eigenvalues();  // ascending
  const double tol = 1e-9 * std::max(p.cwiseAbs().sum(), 1e-300);
  if (definite ? !(p(0) > 0) : p(0) < -tol)
    throw InputError(msg(what, ": expected a positive ", definite ? "definite" : "semi-definite",
                         " inertia, found principal moments ", p(0), ", ", p(1), ", ", p(2)));
  if (p(2) > p(0) + p(1) + tol)
    throw InputError(msg(what, ": principal moments ", p(0), ", ", p(1), ", ", p(2),
                         " violate the triangle inequality (expected the largest <= the sum of the other two, found ",
                         p(2), " > ", p(0) + p(1), "); no mass distribution has this inertia"));
}

const std::string& require_known_units(const std::string& units, const std::string& what) {
  static const char* const known[] = {"SI", "slug-ft-s", "slug-in-s", "lbf-in-s", "mm-t-s", "cgs", "nondimensional"};
  for (const char* k : known)
    if (units == k) return units;
  throw InputError(msg(what, ": expected one of SI, slug-ft-s, slug-in-s, lbf-in-s, mm-t-s, cgs, nondimensional, found '", units, "'"));
}

double Limit::value() const {
  if (const char* s = std::getenv(env)) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end != s && *end == '\0' && std::isfinite(v) && v > 0) return v;
  }
  return default_value;
}

void check_limit(double requested, const Limit& limit, const std::string& what) {
  const double cap = limit.value();
  if (requested <= cap) return;  // false for NaN
  throw InputError(msg(what, ": ", requested, " ", limit.unit, " exceed the limit of ", cap, " (set ", limit.env,
                       "=N in the environment to raise it)"));
}

const std::string& require_file_name_safe(const std::string& name, const std::string& what) {
  const char* problem = nullptr;
  if (name.empty()) problem = "it is empty";
  else if (name.size() > 128) problem = "it is longer than 128 characters";
  else if (name.front() == '.') problem = "it starts with '.' (a hidden file, or '.'/'..' would leave the folder)";
  else
    for (const unsigned char c : name) {
      if (c == '/' || c == '\\') {
        problem = "it contains a path separator ('/' or '\\')";
        break;
      }
      if (c < 0x20 || c == 0x7f) {
        problem = "it contains a control character";
        break;
      }
    }
  if (problem)
    throw InputError(msg(what, ": expected a name usable in a file name (letters, digits, '-', '_', '.', not ",
                         "starting with '.'), found '", name, "': ", problem));
  return name;
}

namespace {

// Walks the event stream keeping, for every open map, the keys seen so far.
class DuplicateKeys : public YAML::EventHandler {
 public:
  explicit DuplicateKeys(const std::function<std::string(int)>& where) : where_(where) {}

  void OnDocumentStart(const YAML::Mark&) override { stack_.clear(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m, "~", true); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m, "", false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string& v) override {
    node(m, v, true);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m, "", false);
    stack_.push_back(Frame{false});
  }
  void OnSequenceEnd() override { pop(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m, "", false);
    stack_.push_back(Frame{true});
  }
  void OnMapEnd() override { pop(); }

 private:
  struct Frame {
    bool map = false;
    bool expecting_key = true;
    std::map<std::string, int> keys{};  // key -> 0-based line
  };
  // A node begins; in a map it is alternately a key and a value.
  void node(const YAML::Mark& m, const std::string& text, bool scalar) {
    if (stack_.empty() || !stack_.back().map) return;
    Frame& f = stack_.back();
    if (f.expecting_key && scalar) {
      const auto [it, fresh] = f.keys.emplace(text, m.line);
      if (!fresh)
        throw InputError(msg(where_(m.line), ": duplicate key '", text, "' (first given at ", where_(it->second),
                             "): YAML keeps only one of the values; give each key once"));
    }
    f.expecting_key = !f.expecting_key;
  }
  void pop() {
    if (!stack_.empty()) stack_.pop_back();
  }
  const std::function<std::string(int)>& where_;
  std::vector<Frame> stack_;
};

}  // namespace

void refuse_duplicate_keys(const std::string& text, const std::function<std::string(int)>& where) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DuplicateKeys handler(where);
  try {
    // The first document only: the readers load one (YAML::Load), and on some
    // malformed streams yaml-cpp 0.7 keeps returning further documents forever
    // (found by scene_fuzz and component_spec_fuzz; tests/fuzz/*/timeout-*).
    parser.HandleNextDocument(handler);
  } catch (const YAML::Exception&) {
    // Syntax errors: the loader reports them with its own message.
  }
}

}  // namespace fmbd::core
