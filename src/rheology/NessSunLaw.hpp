// The Ness & Sun constitutive law for dense non-Brownian suspensions in
// steady simple shear, across the viscous, inertial, quasistatic,
// intermediate and soft-viscous regimes.
//
//   C. Ness and J. Sun, "Flow regime transitions in dense non-Brownian
//   suspensions: rheology, microstructural characterisation and constitutive
//   modelling", Section V, eqs. 6a-6c, 8 and 9, Table I.
//
// Scalings (Section III), with d the particle diameter, rho the (matched)
// density, kn the contact stiffness and etaF the dynamic fluid viscosity:
//   gammaDotHat = gammaDot d / sqrt(kn / (rho d)) = gammaDot sqrt(rho d^3 / kn)
//   etaHat      = etaF / sqrt(kn rho d)
//   PHat        = P d / kn,   sigmaHat = sigma_xy d / kn
//   St          = rho gammaDot d^2 / etaF = gammaDotHat / etaHat
//   I_V = etaF gammaDot / P = etaHat gammaDotHat / PHat
//   I_I = gammaDot d / sqrt(P / rho) = gammaDotHat / sqrt(PHat)
//
// Pressure branches, x = |phi - phiC|:
//   PHard = aHc x^bHc gHat^2   + aHf etaHat x^bHf gHat        (6a)
//   PQS   = aQS x^bQS                                          (6b)
//   PSoft = aSc x^bSc gHat^0.5 + aSf etaHat x^bSf gHat         (6c)
//   P = PQS + PSoft                  for phi >= phiC            (8)
//   P = (PHard^-1 + PSoft^-1)^-1     for phi <  phiC
// Shear stress sigma = mu(K) P with K = I_V + alphaK I_I^2 (StressRatio.hpp).
//
// Length unit: d is one particle diameter. For the bidisperse DEM of
// Section II the natural choice, used by demShear, is the small-particle
// diameter (the paper's snapshots and h-cut-offs are in units of d_ij); a
// user of the OpenFOAM model gives the diameter the coefficients were fitted
// with.
//
// Plain C++ (C++11 subset), no OpenFOAM types: this single copy serves the
// OpenFOAM viscosity models, demShear's fit and verify, the tutorials'
// semi-analytic solvers and the tests.
#ifndef SUSPENSION_RHEOLOGY_NESS_SUN_LAW_HPP
#define SUSPENSION_RHEOLOGY_NESS_SUN_LAW_HPP

#include <cmath>

#include "NormalStressRatios.hpp"
#include "StressRatio.hpp"

namespace suspension {

/// Coefficients of eqs. 6-8; defaults are Table I and phiC = 0.585.
struct NessSunCoefficients {
  double alphaHardC = 0.021;  ///< hard branch, contact [-]
  double alphaQS = 0.25;      ///< quasistatic branch, contact [-]
  double alphaSoftC = 0.099;  ///< soft branch, contact [-]
  double alphaHardF = 0.02;   ///< hard branch, fluid [-]
  double alphaSoftF = 0.55;   ///< soft branch, fluid [-]
  double betaHardC = -2.0;    ///< exponent of |phi - phiC|, hard contact [-]
  double betaQS = 2.0 / 3.0;  ///< exponent of |phi - phiC|, quasistatic [-]
  double betaSoftC = 0.0;     ///< exponent of |phi - phiC|, soft contact [-]
  double betaHardF = -2.0;    ///< exponent of |phi - phiC|, hard fluid [-]
  double betaSoftF = 0.0;     ///< exponent of |phi - phiC|, soft fluid [-]
  double phiC = 0.585;        ///< critical (jamming) solid fraction [-]
  StressRatioParams stressRatio;  ///< mu(K) law and its coefficients
  NormalStressRatios normalStress;  ///< lambda2(phi), lambda3(phi) of the migration
};

/// Material of a density-matched suspension, SI units.
struct SuspensionMaterial {
  double d = 1e-4;     ///< particle diameter [m]
  double rho = 1e3;    ///< particle and fluid density [kg/m^3]
  double kn = 1e3;     ///< normal contact stiffness [kg/s^2 = N/m]
  double etaF = 1e-3;  ///< dynamic fluid viscosity [Pa s]

  double timeScale() const noexcept { return std::sqrt(rho * d * d * d / kn); }  ///< [s]
  double stressScale() const noexcept { return kn / d; }                        ///< [Pa]
  double etaHat() const noexcept { return etaF / std::sqrt(kn * rho * d); }     ///< [-]
};

/// The five flow regimes of Section III, numbered as written to OpenFOAM's
/// `regime` field.
enum class Regime { Viscous = 0, Inertial = 1, Quasistatic = 2, Intermediate = 3, SoftViscous = 4 };

inline const char* name(Regime r) noexcept {
  switch (r) {
    case Regime::Viscous: return "viscous";
    case Regime::Inertial: return "inertial";
    case Regime::Quasistatic: return "quasistatic";
    case Regime::Intermediate: return "intermediate";
    case Regime::SoftViscous: return "softViscous";
  }
  return "unknown";
}

/// The five pressure terms of eqs. 6a-6c, in units of kn/d.
struct PressureTerms {
  double hardContact = 0.0;
  double hardFluid = 0.0;
  double quasistatic = 0.0;
  double softContact = 0.0;
  double softFluid = 0.0;

  double hard() const noexcept { return hardContact + hardFluid; }
  double soft() const noexcept { return softContact + softFluid; }
  double fluid() const noexcept { return hardFluid + softFluid; }
  double contact() const noexcept { return hardContact + quasistatic + softContact; }
};

/// Everything the law says about one state point, in dimensionless form.
struct NessSunState {
  double phi = 0.0;
  double gammaDotHat = 0.0;
  double etaHat = 0.0;
  double St = 0.0;  ///< Stokes number gammaDotHat/etaHat [-]

  double PHat = 0.0;      ///< pressure P d/kn [-]
  double sigmaHat = 0.0;  ///< shear stress sigma_xy d/kn [-]
  double mu = 0.0;        ///< stress ratio sigma_xy/P [-]
  double K = 0.0;         ///< I_V + alphaK I_I^2 [-]
  double IV = 0.0;        ///< viscous number [-]
  double II = 0.0;        ///< inertial number [-]

  PressureTerms terms;          ///< each term of eqs. 6a-6c as written
  PressureTerms contributions;  ///< each term's share of PHat; they sum to PHat

  double dPHat = 0.0;      ///< d PHat / d gammaDotHat [-]
  double dSigmaHat = 0.0;  ///< d sigmaHat / d gammaDotHat [-]

  Regime regime = Regime::Viscous;

  /// Fluid (lubrication) share of the pressure, and so of the shear stress
  /// since sigma = mu P with one mu [-].
  double fluidFraction() const noexcept { return PHat > 0.0 ? contributions.fluid() / PHat : 0.0; }
};

namespace detail {

/// x^b for x > 0, with the exponents of Table I done without std::pow.
inline double powPhi(double x, double b) noexcept {
  if (b == 0.0) return 1.0;
  if (b == -2.0) return 1.0 / (x * x);
  if (b == 2.0 / 3.0) return std::cbrt(x * x);
  if (b == 1.0) return x;
  if (b == -1.0) return 1.0 / x;
  return std::pow(x, b);
}

}  // namespace detail

namespace detail {

/// The law at one state point. Full = false computes only what a viscosity
/// update needs (PHat, sigmaHat, mu, K and the terms), with the same
/// arithmetic, so the two agree to the last bit; Full = true adds the
/// derivatives, the contributions, IV, II, St and the regime. A template
/// flag, not a run-time one: inlined into a cell loop, the lean variant
/// carries none of the rest.
template <bool Full>
inline NessSunState evaluate(const NessSunCoefficients& c, double phi, double gHat,
                             double etaHat) noexcept {
  NessSunState s;
  s.phi = phi;
  s.gammaDotHat = gHat;
  s.etaHat = etaHat;
  if (Full) s.St = etaHat > 0.0 ? gHat / etaHat : HUGE_VAL;

  const double x = std::fabs(phi - c.phiC);
  const bool above = phi >= c.phiC;
  const double sqrtG = std::sqrt(gHat);

  // Soft branch: present on both sides of phiC. At x = 0 the exponents
  // beta_soft = 0 of Table I give 1 (the soft branch is phi-independent).
  // One power per distinct exponent: Table I's two soft (and two hard)
  // exponents are equal.
  const double xSc = (x > 0.0 || c.betaSoftC == 0.0) ? powPhi(x, c.betaSoftC) : 0.0;
  const double xSf = c.betaSoftF == c.betaSoftC
                         ? xSc
                         : ((x > 0.0 || c.betaSoftF == 0.0) ? powPhi(x, c.betaSoftF) : 0.0);
  PressureTerms& t = s.terms;
  t.softContact = c.alphaSoftC * xSc * sqrtG;
  t.softFluid = c.alphaSoftF * etaHat * xSf * gHat;
  const double PSoft = t.soft();
  // d PSoft / d gHat
  const double dPSoft =
      !Full ? 0.0
            : (gHat > 0.0 ? 0.5 * c.alphaSoftC * xSc / sqrtG : (xSc > 0.0 ? HUGE_VAL : 0.0)) +
                  c.alphaSoftF * etaHat * xSf;

  PressureTerms& w = s.contributions;
  double P = 0.0, dP = 0.0;
  if (above) {
    t.quasistatic = (x > 0.0) ? c.alphaQS * powPhi(x, c.betaQS) : 0.0;
    P = t.quasistatic + PSoft;
    dP = dPSoft;
    if (Full) w = t;
  } else {
    const double xHc = powPhi(x, c.betaHardC);
    const double xHf = c.betaHardF == c.betaHardC ? xHc : powPhi(x, c.betaHardF);
    t.hardContact = c.alphaHardC * xHc * gHat * gHat;
    t.hardFluid = c.alphaHardF * etaHat * xHf * gHat;
    const double PHard = t.hard();
    const double dPHard = 2.0 * c.alphaHardC * xHc * gHat + c.alphaHardF * etaHat * xHf;
    if (PHard > 0.0 && PSoft > 0.0) {
      // 1/P = 1/PHard + 1/PSoft, branches in series: each branch's share of
      // P is its share of the compliance 1/P, i.e. P/branch, and its terms
      // carry that share in proportion, so term * (P/branch)^2 adds up to P.
      P = PHard * PSoft / (PHard + PSoft);
      if (Full) {
        const double wH = P / PHard, wS = P / PSoft;
        dP = wH * wH * dPHard + (std::isinf(dPSoft) ? 0.0 : wS * wS * dPSoft);
        w.hardContact = wH * wH * t.hardContact;
        w.hardFluid = wH * wH * t.hardFluid;
        w.softContact = wS * wS * t.softContact;
        w.softFluid = wS * wS * t.softFluid;
      }
    } else {
      // gHat = 0: no stress below phiC; the hard branch controls the limit
      P = 0.0;
      dP = dPHard;
    }
  }
  s.PHat = P;

  // K = I_V + alphaK I_I^2 = gHat (etaHat + alphaK gHat) / PHat: one division
  const double alphaK = c.stressRatio.alphaK;
  if (P > 0.0) s.K = gHat * (etaHat + alphaK * gHat) / P;
  const StressRatioValue m = stressRatio(c.stressRatio, s.K);
  s.mu = m.mu;
  s.sigmaHat = m.mu * P;
  if (!Full) return s;

  s.dPHat = dP;
  if (P > 0.0) {
    s.IV = etaHat * gHat / P;
    s.II = gHat / std::sqrt(P);
  }

  // d sigma/d g = P' (mu - K mu') + mu' (etaHat + 2 alphaK g); both brackets
  // are positive for both mu(K) laws, so sigma increases with the rate.
  if (P > 0.0 && s.K > 0.0) {
    s.dSigmaHat = dP * (m.mu - s.K * m.dmu_dK) + m.dmu_dK * (etaHat + 2.0 * alphaK * gHat);
  } else if (P > 0.0 || !(dP > 0.0) || std::isinf(dP)) {
    // gHat = 0 above phiC: the sqrt(gHat) and sqrt(K) terms make the slope
    // infinite (a yield stress followed by a steep rise)
    s.dSigmaHat = HUGE_VAL;
  } else {
    // gHat = 0 below phiC: sigma ~ mu(K0) P' gHat with K0 = I_V = etaHat/P'
    s.dSigmaHat = stressRatio(c.stressRatio, etaHat / dP).mu * dP;
  }

  // Regime: the branch that controls P, then its dominant term.
  if (above) {
    if (t.quasistatic >= PSoft)
      s.regime = Regime::Quasistatic;
    else
      s.regime = t.softFluid > t.softContact ? Regime::SoftViscous : Regime::Intermediate;
  } else {
    if (w.hard() >= w.soft())
      s.regime = t.hardFluid >= t.hardContact ? Regime::Viscous : Regime::Inertial;
    else
      s.regime = t.softFluid > t.softContact ? Regime::SoftViscous : Regime::Intermediate;
  }
  return s;
}

}  // namespace detail

/// Evaluate the law at solid fraction phi, gammaDotHat >= 0 and etaHat >= 0.
/// For gammaDotHat = 0 the shear stress is the yield stress mu0 PQS above
/// phiC and zero below; the derivatives there are those of the limit from
/// above where finite, and +infinity where the law's sqrt terms make them so.
inline NessSunState evaluateNessSun(const NessSunCoefficients& c, double phi, double gHat,
                                    double etaHat) noexcept {
  return detail::evaluate<true>(c, phi, gHat, etaHat);
}

/// The same law, only PHat, sigmaHat, mu, K and the terms (the rest of the
/// state is left zero): what a viscosity update calls per cell. Bit for bit
/// the values evaluateNessSun gives.
inline NessSunState evaluateNessSunStress(const NessSunCoefficients& c, double phi,
                                          double gHat, double etaHat) noexcept {
  return detail::evaluate<false>(c, phi, gHat, etaHat);
}

/// The law in SI units for one material: what the OpenFOAM models and the
/// tutorials' semi-analytic solvers call.
class NessSunLaw {
 public:
  NessSunLaw() = default;
  NessSunLaw(const NessSunCoefficients& c, const SuspensionMaterial& m) noexcept { set(c, m); }

  void set(const NessSunCoefficients& c, const SuspensionMaterial& m) noexcept {
    coeffs_ = c;
    material_ = m;
    t0_ = m.timeScale();
    stress_ = m.stressScale();
    etaHat_ = m.etaHat();
    nuScale_ = stress_ * t0_ / m.rho;
  }

  const NessSunCoefficients& coefficients() const noexcept { return coeffs_; }
  const SuspensionMaterial& material() const noexcept { return material_; }
  double etaHat() const noexcept { return etaHat_; }
  double timeScale() const noexcept { return t0_; }     ///< sqrt(rho d^3/kn) [s]
  double stressScale() const noexcept { return stress_; }  ///< kn/d [Pa]
  /// (kn/d) t0 / rho [m^2/s]: the kinematic viscosity is sigmaHat nuScale / gammaDotHat
  double nuScale() const noexcept { return nuScale_; }

  /// Full state at solid fraction phi and shear rate gammaDot [1/s].
  NessSunState state(double phi, double gammaDot) const noexcept {
    return evaluateNessSun(coeffs_, phi, gammaDot * t0_, etaHat_);
  }
  /// Shear stress sigma_xy [Pa].
  double shearStress(double phi, double gammaDot) const noexcept {
    return state(phi, gammaDot).sigmaHat * stress_;
  }
  /// Pressure P [Pa].
  double pressure(double phi, double gammaDot) const noexcept {
    return state(phi, gammaDot).PHat * stress_;
  }
  /// Yield stress [Pa]: sigma_xy at gammaDot -> 0 (zero below phiC).
  double yieldStress(double phi) const noexcept { return shearStress(phi, 0.0); }

 private:
  NessSunCoefficients coeffs_;
  SuspensionMaterial material_;
  double t0_ = 0.0;
  double stress_ = 0.0;
  double etaHat_ = 0.0;
  double nuScale_ = 0.0;
};

}  // namespace suspension

#endif
