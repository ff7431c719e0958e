#pragma once
// The basis limits the two non-restarted Lanczos solvers share
// (fem/cutoff_lanczos.cpp, fem/block_lanczos.cpp).
namespace fmbd::fem::lanczos_basis {

/// Vectors per pair still wanted plus kSlack (about 2.1 per pair was enough
/// for the SRMS tube on the cutoff path).
constexpr double kPerPair = 3.0;
constexpr int kSlack = 60;
/// The basis V and M V together at most this much memory.
constexpr double kMaxBytes = 4.0 * (1 << 30);

}  // namespace fmbd::fem::lanczos_basis
