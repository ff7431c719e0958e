#include "tools/study/energy_balance.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::tools::study {

namespace mb = fmbd::multibody;

double energy_balance(const std::vector<double>& t, const std::vector<double>& E, const std::vector<double>& P) {
  FMBD_CHECK(t.size() == E.size() && t.size() == P.size());
  double W = 0, worst = 0, scale = 0;
  for (size_t i = 1; i < t.size(); ++i) {
    W += 0.5 * (t[i] - t[i - 1]) * (P[i] + P[i - 1]);
    worst = std::max(worst, std::abs(E[i] - E[0] - W));
    scale = std::max(scale, std::abs(E[i] - E[0]));
  }
  return scale > 0 ? worst / scale : worst;
}

std::vector<double> joint_load_power(const mb::Scene& scene, const mb::TimeHistory& h) {
  const int nt = h.samples();
  std::vector<double> power(nt, 0.0);
  for (const auto& l : scene.spec.joint_loads) {
    int w = 0;
    const auto& u = h.values_of(l.joint + ".u", w);
    FMBD_CHECK(w >= l.direction.size());
    for (int i = 0; i < nt; ++i) {
      const double p = l.profile(h.time[i]);
      for (int c = 0; c < l.direction.size(); ++c) power[i] += p * l.direction(c) * u[i * w + c];
    }
  }
  return power;
}

double run_energy_balance(const mb::Scene& scene, const mb::TimeHistory& h) {
  int w = 0;
  const auto& e = h.values_of("energy", w);
  std::vector<double> E(h.samples());
  for (int i = 0; i < h.samples(); ++i) E[i] = e[i * w + 3];  // total: kinetic + strain + gravity
  return energy_balance(h.time, E, joint_load_power(scene, h));
}

}  // namespace fmbd::tools::study
