#pragma once
// The validation layer the readers share (issue 14): each rule is written once
// here and used by the component-spec reader (modes/), the scene reader
// (multibody/) and the tools. Every check throws InputError whose message
// starts with `what` (the caller's "FILE:LINE: field" text) and says what was
// expected and what was found.
//
// - Numbers: finite, in a range, integral counts (no silent truncation of 2.5
//   or overflow of 1e30).
// - Limits on what a run may allocate (samples, elements, input file sizes):
//   each has a default and an environment variable that raises it; the message
//   names both.
// - Names that become file names (a body name in "<body>.<set>.h5"): no path
//   separators, no leading '.', nothing empty, no control characters.
// - Duplicate YAML keys: yaml-cpp keeps one value of a repeated key and drops
//   the other silently, so the text is scanned once, as a YAML event stream,
//   before it is loaded.
#include <Eigen/Core>
#include <functional>
#include <string>

#include "core/errors.hpp"

namespace fmbd::core {

// ------------------------------------------------------------------ numbers

/// Throws unless v is finite: "<what>: expected a finite number, found nan".
double require_finite(double v, const std::string& what);
/// Throws unless lo <= v <= hi (and finite); `expected` describes the range
/// for the message, e.g. "a relative tolerance in (0, 1)". Empty: "[lo, hi]".
double require_in_range(double v, double lo, double hi, const std::string& what, const std::string& expected = "");
/// Throws unless v is finite and > 0.
double require_positive(double v, const std::string& what);
/// Throws unless v is an integer (no fraction, no overflow) in [lo, hi].
long require_count(double v, long lo, long hi, const std::string& what);

/// A rigid-body inertia dyadic (about any point): finite, symmetric to 1e-9,
/// principal moments >= 0 (> 0 with `definite`) and obeying the triangle
/// inequality I_a <= I_b + I_c (to 1e-9 of the trace), which every real mass
/// distribution does.
void require_physical_inertia(const Eigen::Matrix3d& I, const std::string& what, bool definite);

/// Unit systems a file may name: SI, slug-ft-s, slug-in-s, lbf-in-s (mass in
/// lbf s^2/in), mm-t-s (mm, tonne, s, N), cgs, nondimensional. Throws listing them.
const std::string& require_known_units(const std::string& units, const std::string& what);

// ------------------------------------------------------------------- limits

/// A limit on what one run may allocate; `env` raises it (a positive number).
struct Limit {
  const char* env;         ///< environment variable, e.g. "FMBD_MAX_SAMPLES"
  double default_value;
  const char* unit;        ///< "samples", "elements", "bytes"
  double value() const;    ///< the environment's value when set and valid, else the default
};
inline constexpr Limit kMaxSamples{"FMBD_MAX_SAMPLES", 1e7, "output samples"};
inline constexpr Limit kMaxElements{"FMBD_MAX_ELEMENTS", 2e6, "mesh elements"};
inline constexpr Limit kMaxInputBytes{"FMBD_MAX_INPUT_BYTES", 64.0 * 1024 * 1024, "bytes"};
inline constexpr Limit kMaxSteps{"FMBD_MAX_STEPS", 1e10, "integrator steps"};

/// Throws when `requested` exceeds the limit: "<what>: 1.2e+12 output samples
/// exceed the limit of 1e+07 (set FMBD_MAX_SAMPLES to raise it)". NaN counts as over.
void check_limit(double requested, const Limit& limit, const std::string& what);

// -------------------------------------------------------------------- names

/// A name used inside an output file name: non-empty, at most 128 bytes, no
/// '/', '\\', NUL or control characters, not starting with '.' (hidden files,
/// "." and ".."). Throws "<what>: expected a name usable in a file name ...".
const std::string& require_file_name_safe(const std::string& name, const std::string& what);

// --------------------------------------------------------------------- YAML

/// Scans YAML text for a map that repeats a key. `where(line0)` turns a
/// 0-based line of `text` into "FILE:LINE" for the message. Throws
/// InputError "FILE:LINE: duplicate key 'E' (first given at line N): YAML keeps
/// only one of them; give each key once". Syntax errors are left to the loader
/// (nothing is thrown for them here).
void refuse_duplicate_keys(const std::string& text, const std::function<std::string(int)>& where);

}  // namespace fmbd::core
