// Stress-ratio laws mu(K) = sigma_xy / P with K = I_V + alphaK I_I^2.
//
// Plain C++ (C++11 subset, so that OpenFOAM's -std=c++11 compiles it too),
// no OpenFOAM types. Used by NessSunLaw.hpp.
//
//  - NessSun (eq. 9 of Ness & Sun, the default):
//        mu(K) = mu0 + mu1 K^(1/2) + mu2 K,   mu0 = 0.38, mu1 = 1.2, mu2 = 0.5
//    It diverges as K -> infinity, as Boyer et al. (PRL 107, 2011) observed
//    for I_V -> infinity.
//  - Trulsson (Trulsson, Andreotti & Claudin, PRL 109, 118305, 2012, the
//    dashed line of Fig. 8):
//        mu(K) = mu1 + (mu2 - mu1) / (1 + K0 / K^(1/2))
//    It saturates at mu2 (the "maximum in mu" Ness & Sun criticise). The
//    coefficients are overridable; the defaults below (mu1 = 0.38, shared with
//    eq. 9 so that both laws agree in the quasistatic limit, mu2 = 1.0,
//    K0 = 0.3) are this project's choice, not values quoted by Ness & Sun.
#ifndef SUSPENSION_RHEOLOGY_STRESS_RATIO_HPP
#define SUSPENSION_RHEOLOGY_STRESS_RATIO_HPP

#include <cmath>
#include <string>

namespace suspension {

enum class StressRatioLaw { NessSun, Trulsson };

inline const char* name(StressRatioLaw law) noexcept {
  return law == StressRatioLaw::NessSun ? "NessSun" : "Trulsson";
}

/// Parse a law name ("NessSun" or "Trulsson"); returns false if unknown.
inline bool parseStressRatioLaw(const std::string& s, StressRatioLaw& out) noexcept {
  if (s == "NessSun") {
    out = StressRatioLaw::NessSun;
    return true;
  }
  if (s == "Trulsson") {
    out = StressRatioLaw::Trulsson;
    return true;
  }
  return false;
}

struct StressRatioParams {
  StressRatioLaw law = StressRatioLaw::NessSun;
  double alphaK = 0.3;  ///< weight of I_I^2 in K [-]; 0.3 fits K < 1 (Section V)
  // eq. 9
  double mu0 = 0.38;  ///< quasistatic stress ratio [-]
  double mu1 = 1.2;   ///< coefficient of K^(1/2) [-]
  double mu2 = 0.5;   ///< coefficient of K [-]
  // Trulsson et al.
  double muT1 = 0.38;  ///< mu at K -> 0 [-]
  double muT2 = 1.0;   ///< mu at K -> infinity [-]
  double KT0 = 0.3;    ///< crossover K0 [-]
};

struct StressRatioValue {
  double mu;      ///< stress ratio [-]
  double dmu_dK;  ///< derivative with respect to K [-]
};

/// mu(K) and dmu/dK for K >= 0. At K = 0 the derivative is infinite for both
/// laws (K^(1/2) terms); it is returned as +infinity.
inline StressRatioValue stressRatio(const StressRatioParams& p, double K) noexcept {
  const double s = std::sqrt(K);
  if (p.law == StressRatioLaw::NessSun) {
    const double dmu = (s > 0.0) ? 0.5 * p.mu1 / s + p.mu2 : HUGE_VAL;
    return {p.mu0 + p.mu1 * s + p.mu2 * K, dmu};
  }
  // mu = muT1 + (muT2 - muT1) s / (s + K0)
  const double den = s + p.KT0;
  const double mu = p.muT1 + (p.muT2 - p.muT1) * s / den;
  const double dmu_ds = (p.muT2 - p.muT1) * p.KT0 / (den * den);
  const double dmu = (s > 0.0) ? dmu_ds * 0.5 / s : HUGE_VAL;
  return {mu, dmu};
}

}  // namespace suspension

#endif
