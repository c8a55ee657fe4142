// The normal stress ratios of the particle stress in steady simple shear,
// the anisotropy the suspension balance model needs (Morris & Boulay 1999):
//
//   Sigma_p = -(3 P / (1 + lambda2 + lambda3)) (e_f e_f + lambda2 e_g e_g + lambda3 e_v e_v)
//   lambda2 = Sigma_gg / Sigma_ff,   lambda3 = Sigma_vv / Sigma_ff
//
// (f flow, g gradient, v vorticity; demShear's x, y, z, so lambda2 =
// sigma_yy/sigma_xx and lambda3 = sigma_zz/sigma_xx of the whole particle
// stress: contact, lubrication and kinetic parts). They belong to the
// material, like the law's coefficients: demShear fit writes them into the
// same coefficients file, the OpenFOAM NessSun model reads them from its
// NessSunCoeffs, and the migration takes them from there.
//
// The form, chosen from what demShear's regime map shows (N 2000, St <= 0.5,
// tutorials/demShear/README.md): both ratios rise linearly with phi up to
// the jamming point phiC (lambda2 from 0.80 at phi 0.47 to 1.03 at 0.57,
// lambda3 from 0.47 to 0.87), and more slowly above it (lambda2 to 1.13 at
// 0.65, lambda3 flat at 0.90), where the contact network rather than phi
// sets the stress; so a line on each side of phiC, joined there:
//
//   x = min(max(phi, lambdaPhiMin), lambdaPhiMax) - phiC
//   lambda_i(phi) = lambda_i + lambda_iSlopeBelow min(x, 0) + lambda_iSlopeAbove max(x, 0)
//
// lambda2 and lambda3 are the values at phiC; outside [lambdaPhiMin,
// lambdaPhiMax] (the range of phi the fit saw) the ratios are held at their
// end values rather than extrapolated (the DEM says nothing there, and a
// line would turn negative at low phi). One line through all phi (no kink)
// misses lambda3's levelling off (rms 0.06 against 0.013); a constant above
// phiC misses lambda2's rise there and, fitted together, pulls the slope
// below phiC off (lambda2 0.73 at phi 0.47 for the DEM's 0.80). The
// defaults are Morris & Boulay's constants 0.8 and 0.5 (slopes 0). These are
// the ratios of the rate-independent (viscous and quasistatic) regimes: in
// the inertial regime (St above about 5) the DEM's ratios fall (to 0.5-0.8
// and 0.3-0.56 at St 93), which this form does not follow.
//
// Plain C++ (C++11 subset), no OpenFOAM types.
#ifndef SUSPENSION_RHEOLOGY_NORMAL_STRESS_RATIOS_HPP
#define SUSPENSION_RHEOLOGY_NORMAL_STRESS_RATIOS_HPP

#include <algorithm>

namespace suspension {

/// The coefficients of lambda2(phi), lambda3(phi); defaults Morris & Boulay
struct NormalStressRatios {
  double lambda2 = 0.8;             ///< gradient/flow ratio at phiC [-]
  double lambda3 = 0.5;             ///< vorticity/flow ratio at phiC [-]
  double lambda2SlopeBelow = 0.0;   ///< d lambda2/d phi below phiC [-]
  double lambda3SlopeBelow = 0.0;   ///< d lambda3/d phi below phiC [-]
  double lambda2SlopeAbove = 0.0;   ///< d lambda2/d phi above phiC [-]
  double lambda3SlopeAbove = 0.0;   ///< d lambda3/d phi above phiC [-]
  double lambdaPhiMin = 0.0;        ///< below it the ratios are held [-]
  double lambdaPhiMax = 1.0;        ///< above it the ratios are held [-]

  /// true when the ratios are the same at every phi
  bool constant() const noexcept {
    return lambda2SlopeBelow == 0.0 && lambda3SlopeBelow == 0.0 && lambda2SlopeAbove == 0.0 &&
           lambda3SlopeAbove == 0.0;
  }
};

/// The ratios at one phi, and their slopes d/dphi (zero where held)
struct RatiosAt {
  double lambda2, lambda3;
  double dLambda2, dLambda3;
};

inline RatiosAt normalStressRatios(const NormalStressRatios& r, double phiC, double phi) noexcept {
  const double x = std::min(std::max(phi, r.lambdaPhiMin), r.lambdaPhiMax) - phiC;
  const bool inside = phi > r.lambdaPhiMin && phi < r.lambdaPhiMax;
  const bool below = x < 0.0;
  RatiosAt a;
  a.lambda2 = r.lambda2 + r.lambda2SlopeBelow * std::min(x, 0.0) + r.lambda2SlopeAbove * std::max(x, 0.0);
  a.lambda3 = r.lambda3 + r.lambda3SlopeBelow * std::min(x, 0.0) + r.lambda3SlopeAbove * std::max(x, 0.0);
  a.dLambda2 = inside ? (below ? r.lambda2SlopeBelow : r.lambda2SlopeAbove) : 0.0;
  a.dLambda3 = inside ? (below ? r.lambda3SlopeBelow : r.lambda3SlopeAbove) : 0.0;
  return a;
}

/// The largest ratio allowed: both are positive (the particle stress is
/// compressive in every direction) and, at 2, about twice the largest
/// measured (DEM 0.3-1.16, experiments 0.5-1.1): a larger value is a typo
constexpr double kLargestNormalStressRatio = 2.0;

}  // namespace suspension

#endif
