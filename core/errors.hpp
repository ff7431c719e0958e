#pragma once
// Errors and always-on invariant checks shared by every library (core is the
// base layer: fem, modes, multibody and the tools include this header).
//
// InputError: bad user input (file, field, value). The message names where the
// problem is, what was expected and what was found; the tools print it on one
// line and exit nonzero.
// NumericalError: the numbers went wrong (non-convergence, singular or
// ill-conditioned matrices); the message names the likely cause.
// FMBD_CHECK: an internal invariant; failing it is a bug, not a user error.
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace fmbd {

/// The named part of a model an error is about ("body", "joint" or "load" and
/// its name; empty when none), so that the layer that knows where that part
/// was written (the scene's source map) can point at its line.
struct ErrorSubject {
  std::string kind;
  std::string name;
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what, ErrorSubject subject = {})
      : std::runtime_error(what), subject_(std::move(subject)) {}
  /// "<kind> '<name>': <what>", with the subject kept.
  static InputError about(const std::string& kind, const std::string& name, const std::string& what) {
    return InputError(kind + " '" + name + "': " + what, {kind, name});
  }
  const ErrorSubject& subject() const { return subject_; }

 private:
  ErrorSubject subject_;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Builds a message from streamable parts: fmbd::msg("expected ", 3, " got ", n).
template <class... Parts>
std::string msg(const Parts&... parts) {
  std::ostringstream os;
  os.precision(10);
  (os << ... << parts);
  return os.str();
}

/// "a, b, c": a list for an error message, each item through name_of
/// (default: the item itself); "" for an empty list.
template <class Range, class NameOf>
std::string join_names(const Range& items, NameOf name_of) {
  std::string list;
  for (const auto& item : items) list += (list.empty() ? "" : ", ") + std::string(name_of(item));
  return list;
}
template <class Range>
std::string join_names(const Range& items) {
  return join_names(items, [](const auto& item) -> decltype(auto) { return item; });
}

}  // namespace fmbd

#define FMBD_CHECK(cond, ...)                                                        \
  do {                                                                               \
    if (!(cond))                                                                     \
      throw ::fmbd::InternalError(::fmbd::msg(__FILE__, ":", __LINE__,               \
                                              ": check failed: " #cond " ", ##__VA_ARGS__)); \
  } while (0)
