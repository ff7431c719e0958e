#pragma once
// Scalar time profiles for loads and prescribed joint motion (issue 5 item 1).
//
// Each shape is given in closed form with its first and second time
// derivatives and its integral from t = 0, so that a prescribed motion can be
// specified by its coordinate (q = q0 + f, v = f', v_dot = f'') or by its rate
// (q = q0 + int_0^t f, v = f, v_dot = f') and stay exactly consistent.
// Shapes (A = amplitude, s = start, d = duration; zero outside the window
// unless stated):
//   constant          A
//   step              A for t >= s
//   pulse             A for s <= t < s + d
//   ramp              A (t - s)/d on [s, s + d], A after
//   piecewise_linear  through points (t_k, v_k), constant outside
//   sine              offset + A sin(2 pi f t + phase), for all t
//   half_sine         A sin(pi (t - s)/d) on [s, s + d]
//   versine           A (1 - cos(2 pi (t - s)/d))/2 on [s, s + d] (a smooth bump)
//   spin_up           a rate profile: with tau = t - s, T = d, Omega = A,
//                     (Omega/T) [tau - (T/2pi) sin(2 pi tau/T)] for tau < T, Omega after
// The derivatives of the piecewise shapes are those of the piece containing t
// (the impulses at the jumps of step and pulse are not represented).
#include <string>
#include <utility>
#include <vector>

namespace fmbd::multibody {

enum class ProfileShape { Constant, Step, Pulse, Ramp, PiecewiseLinear, Sine, HalfSine, Versine, SpinUp };

struct TimeProfile {
  ProfileShape shape = ProfileShape::Constant;
  double amplitude = 1;
  double start = 0;
  double duration = 0;       ///< > 0 for pulse, ramp, half_sine, versine, spin_up
  double frequency_hz = 0;   ///< sine
  double phase = 0;          ///< sine, radians
  double offset = 0;         ///< sine
  std::vector<std::pair<double, double>> points;  ///< piecewise_linear, t strictly increasing

  double value(double t) const;
  double rate(double t) const;      ///< d value / dt
  double accel(double t) const;     ///< d2 value / dt2
  double integral(double t) const;  ///< int_0^t value
  /// Scales the values (amplitude, offset, point values) by c.
  TimeProfile scaled(double c) const;
  /// "pulse(amplitude 1, start 0, duration 0.1)".
  std::string describe() const;
};

/// "constant", "step", ... as written in a scene; throws InputError on an
/// unknown name, listing the known ones.
ProfileShape profile_shape_from_name(const std::string& name);
const char* profile_shape_name(ProfileShape s);

/// Checks the parameters of p (durations > 0, points increasing, finite);
/// throws InputError starting with `where`.
void validate_profile(const TimeProfile& p, const std::string& where);

}  // namespace fmbd::multibody
