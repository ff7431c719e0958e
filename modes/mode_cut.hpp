#pragma once
// Where to cut a mode set so that a degenerate multiplet is never split.
//
// A mode count or frequency cutoff that would keep some but not all modes of
// a repeated frequency (a pair of a symmetric section bending in two planes,
// a triplet of a cube, ...) keeps a basis of part of an eigenspace: which
// combination that is depends on roundoff in the eigen solver, so the model
// would depend on it (and lose the symmetry). The cut is extended to the end
// of the multiplet, and the note says so.
//
// "The same frequency": |f_a - f_b| <= kSameFrequencyTol * max(|f_a|, |f_b|)
// for neighbours in the sorted list (a multiplet is a chain of such
// neighbours). FE pairs of symmetric sections differ by roundoff, ~1e-10
// relative; distinct modes of the SRMS sets differ by more than 1e-4. 1e-7
// sits three orders of magnitude from each, so neither a solver's roundoff
// nor a real (small) splitting is misread.
#include <Eigen/Core>
#include <string>

namespace fmbd::modes {

constexpr double kSameFrequencyTol = 1e-7;

/// What to keep: the first `count` modes, or every mode with f <= cutoff_hz.
struct CutRequest {
  enum class Kind { Count, Cutoff };
  Kind kind = Kind::Count;
  int count = 0;
  double cutoff_hz = 0;
  static CutRequest modes(int n) { return {Kind::Count, n, 0.0}; }
  static CutRequest cutoff(double hz) { return {Kind::Cutoff, 0, hz}; }
};

struct ModeCut {
  int kept = 0;      ///< modes kept, the request extended to whole multiplets
  std::string note;  ///< empty when nothing was extended; else what and why
};

/// frequency_hz ascending (NM). Count requests need 0 <= count <= NM and
/// cutoffs >= 0 (checked, InputError otherwise). When the extension reaches
/// the last of the given modes, the note says that members beyond them, if
/// any, cannot be added.
ModeCut cut_modes(const Eigen::VectorXd& frequency_hz, const CutRequest& request);

/// True when f_a and f_b are the same frequency in the sense above.
bool same_frequency(double f_a, double f_b);

}  // namespace fmbd::modes
