#pragma once
// A forward-mode dual number a + b eps (eps^2 = 0) usable as an Eigen scalar.
// The kinematics is written once over a scalar T; with T = Dual and
// q -> q + eps q_dot it returns d/dt along the motion, which is how the
// velocity-product (bias) accelerations are made exact. Internal header.
#include <Eigen/Core>
#include <cmath>

namespace fmbd::multibody {

struct Dual {
  double a = 0, b = 0;
  Dual() = default;
  Dual(double v) : a(v), b(0) {}  // NOLINT: implicit from double on purpose
  Dual(double v, double d) : a(v), b(d) {}
  Dual& operator+=(const Dual& o) { a += o.a; b += o.b; return *this; }
  Dual& operator-=(const Dual& o) { a -= o.a; b -= o.b; return *this; }
  Dual& operator*=(const Dual& o) { b = a * o.b + b * o.a; a *= o.a; return *this; }
  Dual& operator/=(const Dual& o) { b = (b * o.a - a * o.b) / (o.a * o.a); a /= o.a; return *this; }
};
inline Dual operator+(Dual x, const Dual& y) { return x += y; }
inline Dual operator-(Dual x, const Dual& y) { return x -= y; }
inline Dual operator*(Dual x, const Dual& y) { return x *= y; }
inline Dual operator/(Dual x, const Dual& y) { return x /= y; }
inline Dual operator-(const Dual& x) { return {-x.a, -x.b}; }
inline bool operator<(const Dual& x, const Dual& y) { return x.a < y.a; }
inline bool operator>(const Dual& x, const Dual& y) { return x.a > y.a; }
inline bool operator<=(const Dual& x, const Dual& y) { return x.a <= y.a; }
inline bool operator>=(const Dual& x, const Dual& y) { return x.a >= y.a; }
inline bool operator==(const Dual& x, const Dual& y) { return x.a == y.a && x.b == y.b; }
inline bool operator!=(const Dual& x, const Dual& y) { return !(x == y); }
inline Dual sin(const Dual& x) { return {std::sin(x.a), x.b * std::cos(x.a)}; }
inline Dual cos(const Dual& x) { return {std::cos(x.a), -x.b * std::sin(x.a)}; }
inline Dual sqrt(const Dual& x) { double s = std::sqrt(x.a); return {s, x.b / (2 * s)}; }
inline Dual abs(const Dual& x) { return x.a < 0 ? -x : x; }
inline double value(const Dual& x) { return x.a; }
inline double value(double x) { return x; }

}  // namespace fmbd::multibody

namespace Eigen {
template <>
struct NumTraits<fmbd::multibody::Dual> : NumTraits<double> {
  using Real = fmbd::multibody::Dual;
  using NonInteger = fmbd::multibody::Dual;
  using Nested = fmbd::multibody::Dual;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 2, AddCost = 2, MulCost = 4 };
};
}  // namespace Eigen
