#pragma once
// The kinematic primitives over a scalar T (double, or Dual for the bias
// accelerations): exp and the left Jacobian of SO(3), joint
// transforms and motion subspaces. Internal header of kinematics.cpp and
// hinge_kinematics.cpp, so that both passes use one copy of each formula.
#include <array>
#include <cmath>

#include "core/so3.hpp"
#include "multibody/dual.hpp"
#include "multibody/system.hpp"

namespace fmbd::multibody::kin {

using std::cos;
using std::sin;
using std::sqrt;

template <class T> using M3 = Eigen::Matrix<T, 3, 3>;
template <class T> using V3 = Eigen::Matrix<T, 3, 1>;
template <class T> using MX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T> using VX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

using core::skew;

// sin(a)/a, (1-cos a)/a^2 and (a - sin a)/a^3 of a = |theta|, by their series below a = 1e-4.
template <class T>
std::array<T, 3> so3_coefficients(const V3<T>& th) {
  const T a2 = th.squaredNorm();
  if (value(a2) < 1e-8)
    return {T(1) - a2 / T(6) + a2 * a2 / T(120), T(0.5) - a2 / T(24) + a2 * a2 / T(720),
            T(1.0 / 6.0) - a2 / T(120) + a2 * a2 / T(5040)};
  const T a = sqrt(a2);
  return {sin(a) / a, (T(1) - cos(a)) / a2, (a - sin(a)) / (a2 * a)};
}

// exp([theta]) = I + sin(a)/a K + (1-cos a)/a^2 K^2.
template <class T>
M3<T> exp_so3(const V3<T>& th) {
  const std::array<T, 3> c = so3_coefficients(th);
  const M3<T> K = skew(th);
  return M3<T>::Identity() + c[0] * K + c[1] * (K * K);
}

// J_l = I + (1-cos a)/a^2 K + (a - sin a)/a^3 K^2: angular velocity of exp([theta]) in the fixed frame.
template <class T>
M3<T> jl_so3(const V3<T>& th) {
  const std::array<T, 3> c = so3_coefficients(th);
  const M3<T> K = skew(th);
  return M3<T>::Identity() + c[1] * K + c[2] * (K * K);
}

template <class T>
M3<T> axis_rotation(const Vec3& l, const T& angle) {
  const M3<T> K = skew<T>(l.template cast<T>());
  return M3<T>::Identity() + sin(angle) * K + (T(1) - cos(angle)) * (K * K);
}

template <class T>
M3<T> quat_rotation(const T& w0, const T& x0, const T& y0, const T& z0) {
  const T n = sqrt(w0 * w0 + x0 * x0 + y0 * y0 + z0 * z0);
  const T w = w0 / n, x = x0 / n, y = y0 / n, z = z0 / n;
  M3<T> R;
  R << T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y),
      T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x),
      T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y);
  return R;
}

/// Motion subspace of a joint: at most 6 columns, on the stack.
template <class T> using S6 = Eigen::Matrix<T, 6, Eigen::Dynamic, 0, 6, 6>;

// X_FM of a joint and its motion subspace S [6, nv]: rows 0-2 w_FM_F, rows 3-5 d/dt p_FM_F.
template <class T>
void joint_transform(const JointModel& j, const T* qj, M3<T>& R, V3<T>& p, S6<T>& S) {
  S.setZero(6, j.nv);
  R = M3<T>::Identity();
  p = V3<T>::Zero();
  switch (j.type) {
    case JointType::Locked:
      break;
    case JointType::Axes: {
      const int nt = static_cast<int>(j.translation_axes.size());
      for (int i = 0; i < nt; ++i) {
        p += j.translation_axes[i].template cast<T>() * qj[i];
        S.template block<3, 1>(3, i) = j.translation_axes[i].template cast<T>();
      }
      for (int k = 0; k < static_cast<int>(j.rotation_axes.size()); ++k) {
        S.template block<3, 1>(0, nt + k) = R * j.rotation_axes[k].template cast<T>();
        R = R * axis_rotation<T>(j.rotation_axes[k], qj[nt + k]);
      }
      break;
    }
    case JointType::Spherical:
      R = quat_rotation(qj[0], qj[1], qj[2], qj[3]);
      S.template block<3, 3>(0, 0) = R;
      break;
    case JointType::Free:
      p = V3<T>(qj[0], qj[1], qj[2]);
      R = quat_rotation(qj[3], qj[4], qj[5], qj[6]);
      S.template block<3, 3>(3, 0).setIdentity();
      S.template block<3, 3>(0, 3) = R;
      break;
  }
}

}  // namespace fmbd::multibody::kin
