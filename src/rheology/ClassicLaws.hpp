// Classic rate-independent relative-viscosity laws eta_r(phi) = eta_s/eta_f
// for suspensions, each with its own maximum packing fraction phiMax.
//
//   Krieger & Dougherty (Trans. Soc. Rheol. 3, 1959):
//       eta_r = (1 - phi/phiMax)^(-[eta] phiMax),        [eta] = 2.5, phiMax = 0.64
//   Maron & Pierce (J. Colloid Sci. 11, 1956), Quemada (Rheol. Acta 16, 1977):
//       eta_r = (1 - phi/phiMax)^-2,                                  phiMax = 0.64
//   Eilers (Kolloid-Z. 97, 1941):
//       eta_r = (1 + B phi / (1 - phi/phiMax))^2,        B = 1.25,    phiMax = 0.64
//   Morris & Boulay (J. Rheol. 43, 1999), shear viscosity:
//       eta_r = 1 + 2.5 phi/(1 - phi/phiMax) + Ks (phi/phiMax)^2/(1 - phi/phiMax)^2,
//                                                        Ks = 0.1,    phiMax = 0.68
//   Boyer, Guazzelli & Pouliquen (PRL 107, 2011), mu(J) viscous rheology at
//   fixed phi: J = (phiMax/phi - 1)^2 and eta_r = mu(J)/J with
//       mu(J) = mu1 + (mu2 - mu1)/(1 + J0/J) + J + 2.5 phiMax J^(1/2),
//                   mu1 = 0.32, mu2 = 0.7, J0 = 0.005,             phiMax = 0.585
//
// All diverge at phiMax; for phi >= phiMax they return +infinity and the
// caller decides (the OpenFOAM models stop with an error or cap at nuMax).
#ifndef SUSPENSION_RHEOLOGY_CLASSIC_LAWS_HPP
#define SUSPENSION_RHEOLOGY_CLASSIC_LAWS_HPP

#include <cmath>

namespace suspension {

struct KriegerDoughertyParams {
  double phiMax = 0.64;              ///< maximum packing fraction [-]
  double intrinsicViscosity = 2.5;   ///< [eta], Einstein's 2.5 for spheres [-]
};
struct MaronPierceParams {
  double phiMax = 0.64;  ///< maximum packing fraction [-]
};
struct EilersParams {
  double phiMax = 0.64;  ///< maximum packing fraction [-]
  double B = 1.25;       ///< Eilers' constant, 2.5/2 for the Einstein limit [-]
};
struct MorrisBoulayParams {
  double phiMax = 0.68;  ///< maximum packing fraction [-]
  double Ks = 0.1;       ///< contact contribution to the shear viscosity [-]
};
struct BoyerGuazzelliPouliquenParams {
  double phiMax = 0.585;  ///< jamming fraction phi_c of Boyer et al. [-]
  double mu1 = 0.32;      ///< static friction coefficient [-]
  double mu2 = 0.7;       ///< limiting friction coefficient [-]
  double J0 = 0.005;      ///< crossover viscous number [-]
};

inline double krieger(const KriegerDoughertyParams& p, double phi) noexcept {
  const double r = 1.0 - phi / p.phiMax;
  return r > 0.0 ? std::pow(r, -p.intrinsicViscosity * p.phiMax) : HUGE_VAL;
}

inline double maronPierce(const MaronPierceParams& p, double phi) noexcept {
  const double r = 1.0 - phi / p.phiMax;
  return r > 0.0 ? 1.0 / (r * r) : HUGE_VAL;
}

inline double eilers(const EilersParams& p, double phi) noexcept {
  const double r = 1.0 - phi / p.phiMax;
  if (!(r > 0.0)) return HUGE_VAL;
  const double f = 1.0 + p.B * phi / r;
  return f * f;
}

inline double morrisBoulay(const MorrisBoulayParams& p, double phi) noexcept {
  const double r = 1.0 - phi / p.phiMax;
  if (!(r > 0.0)) return HUGE_VAL;
  const double q = phi / p.phiMax;
  return 1.0 + 2.5 * phi / r + p.Ks * q * q / (r * r);
}

/// mu(J) of Boyer et al.
inline double boyerMu(const BoyerGuazzelliPouliquenParams& p, double J) noexcept {
  return p.mu1 + (p.mu2 - p.mu1) / (1.0 + p.J0 / J) + J + 2.5 * p.phiMax * std::sqrt(J);
}

inline double boyerGuazzelliPouliquen(const BoyerGuazzelliPouliquenParams& p,
                                      double phi) noexcept {
  if (!(phi < p.phiMax)) return HUGE_VAL;
  if (phi <= 0.0) return 1.0;
  const double s = p.phiMax / phi - 1.0;  // J^(1/2)
  const double J = s * s;
  return boyerMu(p, J) / J;
}

}  // namespace suspension

#endif
