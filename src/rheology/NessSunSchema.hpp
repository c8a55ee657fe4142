// The Ness & Sun law's coefficients, each declared once: its keyword (the
// NessSunCoeffs keyword of the OpenFOAM model, the key of demShear's
// coefficient files), where it lives in NessSunCoefficients (whose member
// initialisers are the defaults, Table I), its allowed range, whether a fit
// varies it on a log scale, and its meaning. Every reader and writer of the
// coefficients uses this table: the OpenFOAM model, demShear fit, verify and
// curve, the coefficient files, the tests (one of which checks NessSun.H's
// table against it). All coefficients are dimensionless. The normal stress
// ratios of the migration (NormalStressRatios.hpp) are the material's too and
// live in the same table and files, marked CoefficientPart::NormalStress.
#ifndef SUSPENSION_RHEOLOGY_NESS_SUN_SCHEMA_HPP
#define SUSPENSION_RHEOLOGY_NESS_SUN_SCHEMA_HPP

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "NessSunLaw.hpp"
#include "NormalStressRatios.hpp"

namespace suspension {

/// Which part of the material a coefficient belongs to: the law of sigma and
/// P (eqs. 6-9; demShear fit varies them against the flow curve) or the
/// normal stress ratios of the migration (NormalStressRatios.hpp; fitted to
/// the table's lambda2, lambda3 columns)
enum class CoefficientPart { Law, NormalStress };

struct CoefficientSpec {
  const char* key;
  double& (*ref)(NessSunCoefficients&);  ///< the member it sets
  double lo, hi;                         ///< allowed range (hi = HUGE_VAL: unbounded)
  bool loOpen, hiOpen;                   ///< open ends: lo < v rather than lo <= v
  bool logScale;                         ///< fitted as ln(v) (a positive prefactor)
  const char* help;
  CoefficientPart part;                  ///< the law's (fit to sigma and P) or the ratios'

  double get(const NessSunCoefficients& c) const { return ref(const_cast<NessSunCoefficients&>(c)); }
  double defaultValue() const {
    NessSunCoefficients c;
    return ref(c);
  }
  bool allows(double v) const {
    if (!std::isfinite(v)) return false;
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  /// "(0, 1)", "[0, inf)", ...
  std::string range() const {
    std::ostringstream s;
    s << (loOpen ? "(" : "[");
    if (std::isinf(lo)) s << "-inf"; else s << lo;
    s << ", ";
    if (std::isinf(hi)) s << "inf"; else s << hi;
    s << (hiOpen || std::isinf(hi) ? ")" : "]");
    return s.str();
  }
  bool bounded() const { return !std::isinf(lo) && !std::isinf(hi); }
};

/// Every coefficient, in the order of Table I, then phiC, then mu(K)'s,
/// then the normal stress ratios'
inline const std::vector<CoefficientSpec>& nessSunSchema() {
  using C = NessSunCoefficients;
  const double inf = HUGE_VAL;
  static const std::vector<CoefficientSpec> schema = {
      {"alphaHardC", [](C& c) -> double& { return c.alphaHardC; }, 0, inf, false, true, true,
       "hard branch, contact prefactor (eq. 6a)", CoefficientPart::Law},
      {"alphaQS", [](C& c) -> double& { return c.alphaQS; }, 0, inf, false, true, true,
       "quasistatic prefactor (eq. 6b)", CoefficientPart::Law},
      {"alphaSoftC", [](C& c) -> double& { return c.alphaSoftC; }, 0, inf, false, true, true,
       "soft branch, contact prefactor (eq. 6c)", CoefficientPart::Law},
      {"alphaHardF", [](C& c) -> double& { return c.alphaHardF; }, 0, inf, false, true, true,
       "hard branch, fluid prefactor (eq. 6a)", CoefficientPart::Law},
      {"alphaSoftF", [](C& c) -> double& { return c.alphaSoftF; }, 0, inf, false, true, true,
       "soft branch, fluid prefactor (eq. 6c)", CoefficientPart::Law},
      {"betaHardC", [](C& c) -> double& { return c.betaHardC; }, -inf, inf, true, true, false,
       "exponent of |phi - phiC|, hard contact", CoefficientPart::Law},
      {"betaQS", [](C& c) -> double& { return c.betaQS; }, -inf, inf, true, true, false,
       "exponent of |phi - phiC|, quasistatic", CoefficientPart::Law},
      {"betaSoftC", [](C& c) -> double& { return c.betaSoftC; }, -inf, inf, true, true, false,
       "exponent of |phi - phiC|, soft contact", CoefficientPart::Law},
      {"betaHardF", [](C& c) -> double& { return c.betaHardF; }, -inf, inf, true, true, false,
       "exponent of |phi - phiC|, hard fluid", CoefficientPart::Law},
      {"betaSoftF", [](C& c) -> double& { return c.betaSoftF; }, -inf, inf, true, true, false,
       "exponent of |phi - phiC|, soft fluid", CoefficientPart::Law},
      {"phiC", [](C& c) -> double& { return c.phiC; }, 0, 1, true, true, false,
       "critical (jamming) solid fraction", CoefficientPart::Law},
      {"alphaK", [](C& c) -> double& { return c.stressRatio.alphaK; }, 0, inf, false, true, true,
       "weight of I_I^2 in K = I_V + alphaK I_I^2", CoefficientPart::Law},
      {"mu0", [](C& c) -> double& { return c.stressRatio.mu0; }, 0, inf, false, true, true,
       "eq. 9: mu at K = 0", CoefficientPart::Law},
      {"mu1", [](C& c) -> double& { return c.stressRatio.mu1; }, 0, inf, false, true, true,
       "eq. 9: coefficient of K^(1/2)", CoefficientPart::Law},
      {"mu2", [](C& c) -> double& { return c.stressRatio.mu2; }, 0, inf, false, true, true,
       "eq. 9: coefficient of K", CoefficientPart::Law},
      {"muT1", [](C& c) -> double& { return c.stressRatio.muT1; }, 0, inf, false, true, true,
       "Trulsson et al.: mu at K = 0", CoefficientPart::Law},
      {"muT2", [](C& c) -> double& { return c.stressRatio.muT2; }, 0, inf, false, true, true,
       "Trulsson et al.: mu as K -> infinity (at least muT1)", CoefficientPart::Law},
      {"KT0", [](C& c) -> double& { return c.stressRatio.KT0; }, 0, inf, true, true, true,
       "Trulsson et al.: K scale", CoefficientPart::Law},
      {"lambda2", [](C& c) -> double& { return c.normalStress.lambda2; }, 0, kLargestNormalStressRatio, true,
       false, false, "normal stress ratio Sigma_gg/Sigma_ff at phiC", CoefficientPart::NormalStress},
      {"lambda3", [](C& c) -> double& { return c.normalStress.lambda3; }, 0, kLargestNormalStressRatio, true,
       false, false, "normal stress ratio Sigma_vv/Sigma_ff at phiC", CoefficientPart::NormalStress},
      {"lambda2SlopeBelow", [](C& c) -> double& { return c.normalStress.lambda2SlopeBelow; }, -inf, inf, true, true,
       false, "d lambda2/d phi below phiC", CoefficientPart::NormalStress},
      {"lambda3SlopeBelow", [](C& c) -> double& { return c.normalStress.lambda3SlopeBelow; }, -inf, inf, true, true,
       false, "d lambda3/d phi below phiC", CoefficientPart::NormalStress},
      {"lambda2SlopeAbove", [](C& c) -> double& { return c.normalStress.lambda2SlopeAbove; }, -inf, inf, true, true,
       false, "d lambda2/d phi above phiC", CoefficientPart::NormalStress},
      {"lambda3SlopeAbove", [](C& c) -> double& { return c.normalStress.lambda3SlopeAbove; }, -inf, inf, true, true,
       false, "d lambda3/d phi above phiC", CoefficientPart::NormalStress},
      {"lambdaPhiMin", [](C& c) -> double& { return c.normalStress.lambdaPhiMin; }, 0, 1, false, false, false,
       "below this phi the ratios are held at their value there", CoefficientPart::NormalStress},
      {"lambdaPhiMax", [](C& c) -> double& { return c.normalStress.lambdaPhiMax; }, 0, 1, false, false, false,
       "above this phi the ratios are held at their value there", CoefficientPart::NormalStress},
  };
  return schema;
}

/// text as one number, all of it ("0.3x" and "" are not); NaN parses
inline bool parseNumber(const std::string& text, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

/// The spec of `key`, or nullptr
inline const CoefficientSpec* coefficientSpec(const std::string& key) {
  for (const CoefficientSpec& s : nessSunSchema())
    if (key == s.key) return &s;
  return nullptr;
}

/// The keys, comma separated (for messages)
inline std::string coefficientKeys() {
  std::string all;
  for (const CoefficientSpec& s : nessSunSchema()) all += (all.empty() ? "" : ", ") + std::string(s.key);
  return all;
}

/// Rules between coefficients: "" when they hold, else what is wrong
inline std::string coefficientRelations(const NessSunCoefficients& c) {
  if (c.stressRatio.muT2 < c.stressRatio.muT1) {
    std::ostringstream s;
    s << "muT2 = " << c.stressRatio.muT2 << " is below muT1 = " << c.stressRatio.muT1
      << ": Trulsson's mu rises from muT1 to muT2";
    return s.str();
  }
  const NormalStressRatios& r = c.normalStress;
  if (!(r.lambdaPhiMin < r.lambdaPhiMax)) {
    std::ostringstream s;
    s << "lambdaPhiMin = " << r.lambdaPhiMin << " is not below lambdaPhiMax = " << r.lambdaPhiMax;
    return s.str();
  }
  // the ratios are piecewise linear in phi: their values at the range's ends
  for (double phi : {r.lambdaPhiMin, r.lambdaPhiMax}) {
    const RatiosAt at = normalStressRatios(r, c.phiC, phi);
    const double v[2] = {at.lambda2, at.lambda3};
    for (int k = 0; k < 2; ++k)
      if (!(v[k] > 0.0 && v[k] <= kLargestNormalStressRatio)) {
        std::ostringstream s;
        s << "lambda" << (k + 2) << " is " << v[k] << " at phi = " << phi
          << " (lambda" << (k + 2) << " with its slopes lambda" << (k + 2) << "SlopeBelow, lambda" << (k + 2)
          << "SlopeAbove from phiC = " << c.phiC << "): the ratio must stay in (0, " << kLargestNormalStressRatio
          << "] over [lambdaPhiMin, lambdaPhiMax] (narrow that range or lower the slopes)";
        return s.str();
      }
  }
  return "";
}

}  // namespace suspension

#endif
