#pragma once
// SO(3) helpers every library shares: the cross-product matrix (over any
// scalar: double, or the engine's dual numbers) and Euler-angle sequences.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fmbd::core {

/// [a]x, the cross-product matrix: skew(a) b = a x b.
template <class T>
Eigen::Matrix<T, 3, 3> skew(const Eigen::Matrix<T, 3, 1>& a) {
  Eigen::Matrix<T, 3, 3> S;
  S << T(0), -a(2), a(1), a(2), T(0), -a(0), -a(1), a(0), T(0);
  return S;
}
/// The same for vector expressions (which template deduction does not take).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) { return skew<double>(a); }

/// Rotation axes l_1..l_3 of an Euler sequence "123", "321", "313" (digits
/// 1..3 = body x, y, z; no two neighbours equal); throws InputError naming `where`.
std::vector<Eigen::Vector3d> euler_sequence_axes(const std::string& sequence, const std::string& where);
/// R = R(l_1, a_1) R(l_2, a_2) R(l_3, a_3) (intrinsic), angles in radians.
Eigen::Matrix3d euler_to_rotation(const std::string& sequence, const Eigen::Vector3d& angles);
/// The inverse of euler_to_rotation: angles in radians, the middle one in
/// [-pi/2, pi/2] (Tait-Bryan, e.g. "123") or [0, pi] (proper Euler, e.g. "313").
Eigen::Vector3d rotation_to_euler(const std::string& sequence, const Eigen::Matrix3d& R);

}  // namespace fmbd::core
