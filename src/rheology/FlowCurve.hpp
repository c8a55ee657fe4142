// Inversion of the Ness & Sun flow curve: the shear rate at which the law
// gives a prescribed shear stress, at fixed solid fraction. sigma_xy(gammaDot)
// increases strictly (see evaluateNessSun), so the root is unique; above phiC
// stresses at or below the yield stress give gammaDot = 0 (a plug).
//
// Used by the tutorials' semi-analytic solutions (channel, Taylor-Couette)
// and by stress-driven callers.
#ifndef SUSPENSION_RHEOLOGY_FLOW_CURVE_HPP
#define SUSPENSION_RHEOLOGY_FLOW_CURVE_HPP

#include <cmath>
#include <stdexcept>

#include "NessSunLaw.hpp"

namespace suspension {

/// gammaDot [1/s] with law.shearStress(phi, gammaDot) = sigma [Pa], to a
/// relative tolerance relTol on gammaDot. Safeguarded Newton on ln gammaDot
/// inside a bracket that is kept throughout.
inline double shearRateForStress(const NessSunLaw& law, double phi, double sigma,
                                 double relTol = 1e-13) {
  if (!(sigma >= 0.0)) throw std::invalid_argument("shearRateForStress: sigma must be >= 0");
  if (sigma == 0.0 || sigma <= law.yieldStress(phi)) return 0.0;

  // Bracket in units of 1/t0, where all regimes of interest live in
  // 1e-12 < gammaDotHat < 1e6
  const double t0 = law.timeScale();
  double lo = 1e-6 / t0, hi = 1e-6 / t0;
  while (law.shearStress(phi, hi) < sigma) {
    hi *= 10.0;
    if (hi > 1e30 / t0) throw std::runtime_error("shearRateForStress: no bracket (stress too high)");
  }
  while (law.shearStress(phi, lo) > sigma) {
    lo *= 0.1;
    if (lo < 1e-300) return 0.0;
  }

  double g = std::sqrt(lo * hi);
  for (int it = 0; it < 200; ++it) {
    const NessSunState s = law.state(phi, g);
    const double f = s.sigmaHat * law.stressScale() - sigma;
    if (f > 0.0) hi = g; else lo = g;
    // Newton step in ln g: d sigma / d ln g = g sigma'
    const double slope = g * s.dSigmaHat * law.stressScale() * t0;
    double gNew = (slope > 0.0 && std::isfinite(slope)) ? g * std::exp(-f / slope) : 0.0;
    if (!(gNew > lo && gNew < hi)) gNew = std::sqrt(lo * hi);  // bisect in log space
    if (std::fabs(gNew - g) <= relTol * g || hi - lo <= relTol * lo) return gNew;
    g = gNew;
  }
  return g;
}

}  // namespace suspension

#endif
