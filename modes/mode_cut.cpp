#include "modes/mode_cut.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::modes {

bool same_frequency(double f_a, double f_b) {
  return std::abs(f_a - f_b) <= kSameFrequencyTol * std::max(std::abs(f_a), std::abs(f_b));
}

ModeCut cut_modes(const Eigen::VectorXd& f, const CutRequest& request) {
  const int n = static_cast<int>(f.size());
  for (int i = 1; i < n; ++i)
    FMBD_CHECK(f(i) >= f(i - 1) || same_frequency(f(i), f(i - 1)), "frequencies must be ascending");
  int k = 0;
  std::string how;
  if (request.kind == CutRequest::Kind::Count) {
    if (request.count < 0 || request.count > n)
      throw InputError(msg("mode cut: expected a count in [0, ", n, "], got ", request.count));
    k = request.count;
    how = msg("modes: ", request.count);
  } else {
    if (!(request.cutoff_hz >= 0))
      throw InputError(msg("mode cut: expected a cutoff >= 0 Hz, got ", request.cutoff_hz));
    while (k < n && f(k) <= request.cutoff_hz) ++k;
    how = msg("cutoff_hz: ", request.cutoff_hz);
  }
  ModeCut cut{k, ""};
  if (k == 0 || k == n || !same_frequency(f(k - 1), f(k))) return cut;
  int first = k - 1;
  while (first > 0 && same_frequency(f(first - 1), f(first))) --first;
  while (cut.kept < n && same_frequency(f(cut.kept - 1), f(cut.kept))) ++cut.kept;
  const int size = cut.kept - first;
  const std::string what = size == 2 ? "pair" : size == 3 ? "triplet" : msg("multiplet of ", size);
  const double spread = (f(cut.kept - 1) - f(first)) / std::max(std::abs(f(cut.kept - 1)), 1e-300);
  cut.note =
      msg(how, " would split the degenerate ", what, " at ", f(first), " Hz (modes ", first + 1, "-", cut.kept,
          ", relative spread ", spread, " <= ", kSameFrequencyTol, "): kept ", cut.kept, " modes instead of ", k);
  if (cut.kept == n)
    cut.note += msg("; it ends at the last of the ", n,
                    " modes available, so further members, if any, cannot be added (generate more modes)");
  return cut;
}

}  // namespace fmbd::modes
