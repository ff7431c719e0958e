#include "core/so3.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/errors.hpp"

namespace fmbd::core {

std::vector<Eigen::Vector3d> euler_sequence_axes(const std::string& seq, const std::string& where) {
  bool ok = seq.size() == 3;
  for (char c : seq) ok = ok && c >= '1' && c <= '3';
  ok = ok && seq[0] != seq[1] && seq[1] != seq[2];
  if (!ok)
    throw InputError(msg(where, ": expected an Euler sequence of three axes 1-3 with no two neighbours equal (e.g. 123, 321, 313), found '",
                         seq, "'"));
  std::vector<Eigen::Vector3d> axes;
  for (char c : seq) axes.push_back(Eigen::Vector3d::Unit(c - '1'));
  return axes;
}

Eigen::Matrix3d euler_to_rotation(const std::string& seq, const Eigen::Vector3d& a) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k) R = R * Eigen::AngleAxisd(a(k), Eigen::Vector3d::Unit(seq[k] - '1')).toRotationMatrix();
  return R;
}

Eigen::Vector3d rotation_to_euler(const std::string& seq, const Eigen::Matrix3d& R) {
  const int i = seq[0] - '1', j = seq[1] - '1';
  const int k = 3 - i - j;  // the third axis (Tait-Bryan) or the one not used (proper Euler)
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;  // parity of (i, j, k)
  Eigen::Vector3d a;
  if (seq[2] != seq[0]) {  // Tait-Bryan, R = R_i(a) R_j(b) R_k(c)
    a(1) = std::asin(std::clamp(s * R(i, k), -1.0, 1.0));
    a(0) = std::atan2(-s * R(j, k), R(k, k));
    a(2) = std::atan2(-s * R(i, j), R(i, i));
  } else {  // proper Euler, R = R_i(a) R_j(b) R_i(c)
    a(1) = std::acos(std::clamp(R(i, i), -1.0, 1.0));
    a(0) = std::atan2(R(j, i), -s * R(k, i));
    a(2) = std::atan2(R(i, j), s * R(i, k));
  }
  return a;
}

}  // namespace fmbd::core
