// Closed forms of the time profiles, their derivatives and antiderivatives.
#include "multibody/profiles.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::multibody {
namespace {

constexpr double kTwoPi = 2 * M_PI;

struct ShapeName {
  ProfileShape shape;
  const char* name;
};
constexpr ShapeName kNames[] = {
    {ProfileShape::Constant, "constant"}, {ProfileShape::Step, "step"},
    {ProfileShape::Pulse, "pulse"},       {ProfileShape::Ramp, "ramp"},
    {ProfileShape::PiecewiseLinear, "piecewise_linear"}, {ProfileShape::Sine, "sine"},
    {ProfileShape::HalfSine, "half_sine"}, {ProfileShape::Versine, "versine"},
    {ProfileShape::SpinUp, "spin_up"}};

// Piecewise linear: index k of the segment [t_k, t_k+1] holding t, -1 before, n-1 after.
int segment(const std::vector<std::pair<double, double>>& pts, double t) {
  if (t < pts.front().first) return -1;
  const auto it = std::upper_bound(pts.begin(), pts.end(), t,
                                   [](double x, const std::pair<double, double>& p) { return x < p.first; });
  return static_cast<int>(it - pts.begin()) - 1;
}

// An antiderivative F of the value; integral(t) = F(t) - F(0).
double antiderivative(const TimeProfile& p, double t) {
  const double A = p.amplitude, s = p.start, d = p.duration, tau = t - s;
  switch (p.shape) {
    case ProfileShape::Constant: return A * t;
    case ProfileShape::Step: return A * std::max(0.0, tau);
    case ProfileShape::Pulse: return A * std::clamp(tau, 0.0, d);
    case ProfileShape::Ramp:
      if (tau <= 0) return 0;
      if (tau < d) return A * tau * tau / (2 * d);
      return A * (d / 2 + (tau - d));
    case ProfileShape::PiecewiseLinear: {
      // integral from t_0, constant extrapolation on both sides
      const auto& P = p.points;
      const int n = static_cast<int>(P.size());
      const int k = segment(P, t);
      if (k < 0) return P.front().second * (t - P.front().first);
      double F = 0;
      for (int i = 0; i < std::min(k, n - 1); ++i)
        F += 0.5 * (P[i].second + P[i + 1].second) * (P[i + 1].first - P[i].first);
      if (k >= n - 1) return F + P.back().second * (t - P.back().first);
      const double v = p.value(t);
      return F + 0.5 * (P[k].second + v) * (t - P[k].first);
    }
    case ProfileShape::Sine: {
      const double w = kTwoPi * p.frequency_hz;
      return p.offset * t - (w > 0 ? A / w * std::cos(w * t + p.phase) : -A * std::sin(p.phase) * t);
    }
    case ProfileShape::HalfSine:
      if (tau <= 0) return 0;
      if (tau < d) return A * d / M_PI * (1 - std::cos(M_PI * tau / d));
      return 2 * A * d / M_PI;
    case ProfileShape::Versine:
      if (tau <= 0) return 0;
      if (tau < d) return 0.5 * A * (tau - d / kTwoPi * std::sin(kTwoPi * tau / d));
      return 0.5 * A * d;
    case ProfileShape::SpinUp:
      if (tau <= 0) return 0;
      if (tau < d) {
        const double c = d / kTwoPi;
        return A / d * (tau * tau / 2 + c * c * (std::cos(kTwoPi * tau / d) - 1));
      }
      return A * (d / 2 + (tau - d));
  }
  return 0;
}

}  // namespace

ProfileShape profile_shape_from_name(const std::string& name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.shape;
  throw InputError(msg("profile type: expected one of ", join_names(kNames, [](const ShapeName& n) { return n.name; }),
                       ", found '", name, "'"));
}

const char* profile_shape_name(ProfileShape s) {
  for (const auto& n : kNames)
    if (n.shape == s) return n.name;
  return "?";
}

double TimeProfile::value(double t) const {
  const double A = amplitude, tau = t - start, d = duration;
  switch (shape) {
    case ProfileShape::Constant: return A;
    case ProfileShape::Step: return tau >= 0 ? A : 0;
    case ProfileShape::Pulse: return tau >= 0 && tau < d ? A : 0;
    case ProfileShape::Ramp: return A * std::clamp(tau / d, 0.0, 1.0);
    case ProfileShape::PiecewiseLinear: {
      const int k = segment(points, t), n = static_cast<int>(points.size());
      if (k < 0) return points.front().second;
      if (k >= n - 1) return points.back().second;
      const auto& a = points[k];
      const auto& b = points[k + 1];
      return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
    }
    case ProfileShape::Sine: return offset + A * std::sin(kTwoPi * frequency_hz * t + phase);
    case ProfileShape::HalfSine: return tau >= 0 && tau <= d ? A * std::sin(M_PI * tau / d) : 0;
    case ProfileShape::Versine: return tau >= 0 && tau <= d ? 0.5 * A * (1 - std::cos(kTwoPi * tau / d)) : 0;
    case ProfileShape::SpinUp:
      if (tau <= 0) return 0;
      if (tau < d) return A / d * (tau - d / kTwoPi * std::sin(kTwoPi * tau / d));
      return A;
  }
  return 0;
}

double TimeProfile::rate(double t) const {
  const double A = amplitude, tau = t - start, d = duration;
  switch (shape) {
    case ProfileShape::Ramp: return tau > 0 && tau < d ? A / d : 0;
    case ProfileShape::PiecewiseLinear: {
      const int k = segment(points, t), n = static_cast<int>(points.size());
      if (k < 0 || k >= n - 1) return 0;
      return (points[k + 1].second - points[k].second) / (points[k + 1].first - points[k].first);
    }
    case ProfileShape::Sine: {
      const double w = kTwoPi * frequency_hz;
      return A * w * std::cos(w * t + phase);
    }
    case ProfileShape::HalfSine: return tau >= 0 && tau <= d ? A * M_PI / d * std::cos(M_PI * tau / d) : 0;
    case ProfileShape::Versine: return tau >= 0 && tau <= d ? A * M_PI / d * std::sin(kTwoPi * tau / d) : 0;
    case ProfileShape::SpinUp: return tau > 0 && tau < d ? A / d * (1 - std::cos(kTwoPi * tau / d)) : 0;
    default: return 0;  // constant, step, pulse
  }
}

double TimeProfile::accel(double t) const {
  const double A = amplitude, tau = t - start, d = duration;
  switch (shape) {
    case ProfileShape::Sine: {
      const double w = kTwoPi * frequency_hz;
      return -A * w * w * std::sin(w * t + phase);
    }
    case ProfileShape::HalfSine:
      return tau >= 0 && tau <= d ? -A * (M_PI / d) * (M_PI / d) * std::sin(M_PI * tau / d) : 0;
    case ProfileShape::Versine:
      return tau >= 0 && tau <= d ? A * 2 * M_PI * M_PI / (d * d) * std::cos(kTwoPi * tau / d) : 0;
    case ProfileShape::SpinUp:
      return tau > 0 && tau < d ? A / d * (kTwoPi / d) * std::sin(kTwoPi * tau / d) : 0;
    default: return 0;  // piecewise linear in t (constant, step, pulse, ramp, piecewise_linear)
  }
}

double TimeProfile::integral(double t) const { return antiderivative(*this, t) - antiderivative(*this, 0.0); }

TimeProfile TimeProfile::scaled(double c) const {
  TimeProfile p = *this;
  p.amplitude *= c;
  p.offset *= c;
  for (auto& pt : p.points) pt.second *= c;
  return p;
}

std::string TimeProfile::describe() const {
  std::string s = msg(profile_shape_name(shape), "(amplitude ", amplitude);
  switch (shape) {
    case ProfileShape::Constant: break;
    case ProfileShape::Step: s += msg(", start ", start); break;
    case ProfileShape::PiecewiseLinear: s = msg(profile_shape_name(shape), "(", points.size(), " points"); break;
    case ProfileShape::Sine:
      s += msg(", frequency_hz ", frequency_hz, ", phase ", phase * 180 / M_PI, " deg, offset ", offset);
      break;
    default: s += msg(", start ", start, ", duration ", duration); break;
  }
  return s + ")";
}

void validate_profile(const TimeProfile& p, const std::string& where) {
  for (double v : {p.amplitude, p.start, p.duration, p.frequency_hz, p.phase, p.offset})
    if (!std::isfinite(v)) throw InputError(msg(where, ": expected finite parameters, found NaN or Inf"));
  switch (p.shape) {
    case ProfileShape::Pulse:
    case ProfileShape::Ramp:
    case ProfileShape::HalfSine:
    case ProfileShape::Versine:
    case ProfileShape::SpinUp:
      if (!(p.duration > 0))
        throw InputError(msg(where, ": ", profile_shape_name(p.shape), ": expected duration > 0, found ", p.duration));
      break;
    case ProfileShape::Sine:
      if (p.frequency_hz < 0) throw InputError(msg(where, ": sine: expected frequency_hz >= 0, found ", p.frequency_hz));
      break;
    case ProfileShape::PiecewiseLinear:
      if (p.points.empty()) throw InputError(msg(where, ": piecewise_linear: expected at least one point, found none"));
      for (size_t k = 0; k < p.points.size(); ++k) {
        if (!std::isfinite(p.points[k].first) || !std::isfinite(p.points[k].second))
          throw InputError(msg(where, ": piecewise_linear: point ", k, ": expected finite numbers"));
        if (k > 0 && !(p.points[k].first > p.points[k - 1].first))
          throw InputError(msg(where, ": piecewise_linear: expected strictly increasing times, found ",
                               p.points[k - 1].first, " then ", p.points[k].first, " (point ", k, ")"));
      }
      break;
    default: break;
  }
}

}  // namespace fmbd::multibody
