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
/// from `guess` [1/s] (a rate near the root, e.g. the flow's: then a few law
/// evaluations suffice; 0: 1e-6/t0): the bracket [lo, hi] it keeps grows by
/// factors of 10 until it holds the root, then Newton steps that leave it
/// are replaced by bisection in log space.
inline double shearRateForStress(const NessSunLaw& law, double phi, double sigma,
                                 double relTol = 1e-13, double guess = 0.0) {
  if (!(sigma >= 0.0)) throw std::invalid_argument("shearRateForStress: sigma must be >= 0");
  if (sigma == 0.0 || sigma <= law.yieldStress(phi)) return 0.0;

  // All regimes of interest live in 1e-12 < gammaDot t0 < 1e6
  const double t0 = law.timeScale();
  double lo = 0.0, hi = HUGE_VAL;
  double g = guess > 0.0 && std::isfinite(guess) ? guess : 1e-6 / t0;
  for (int it = 0; it < 400; ++it) {
    const NessSunState s = law.state(phi, g);
    const double f = s.sigmaHat * law.stressScale() - sigma;
    if (f > 0.0) hi = g; else lo = g;
    if (hi < 1e-300) return 0.0;
    if (lo > 1e30 / t0) throw std::runtime_error("shearRateForStress: no bracket (stress too high)");
    // Newton step in ln g: d sigma / d ln g = g sigma'
    const double slope = g * s.dSigmaHat * law.stressScale() * t0;
    // (a step of at most e^10 either way: far from the root f/slope can
    // be huge, and exp would overflow)
    double gNew = (slope > 0.0 && std::isfinite(slope))
                      ? g * std::exp(std::max(-10.0, std::min(10.0, -f / slope)))
                      : 0.0;
    if (!(gNew > lo && gNew < hi)) {
      if (lo == 0.0) gNew = 0.1 * hi;
      else if (hi == HUGE_VAL) gNew = 10.0 * lo;
      else gNew = std::sqrt(lo * hi);  // bisect in log space
    }
    if (std::fabs(gNew - g) <= relTol * g || (hi < HUGE_VAL && hi - lo <= relTol * lo)) return gNew;
    g = gNew;
  }
  return g;
}

}  // namespace suspension

#endif
