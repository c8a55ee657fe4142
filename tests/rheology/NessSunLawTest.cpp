// Tests of the Ness & Sun law (src/rheology/NessSunLaw.hpp).
//
// Reference values come from two places independent of the code under test:
// literal numbers computed once with a separate Python transcription of
// eqs. 6, 8 and 9 (quoted below with the command's inputs), and a direct
// transcription of the same equations inside this file (referenceP), written
// from the paper with std::pow and no shortcuts.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "NessSunLaw.hpp"

using namespace suspension;

namespace {

// Straight from eqs. 6a-6c and 8 with Table I and phiC = 0.585.
double referenceP(double phi, double g, double eta) {
  const double x = std::fabs(phi - 0.585);
  const double soft = 0.099 * std::pow(x, 0.0) * std::pow(g, 0.5) + 0.55 * eta * std::pow(x, 0.0) * g;
  if (phi >= 0.585) return 0.25 * std::pow(x, 2.0 / 3.0) + soft;
  const double hard = 0.021 * std::pow(x, -2.0) * g * g + 0.02 * eta * std::pow(x, -2.0) * g;
  return 1.0 / (1.0 / hard + 1.0 / soft);
}
double referenceSigma(double phi, double g, double eta) {
  const double P = referenceP(phi, g, eta);
  const double K = eta * g / P + 0.3 * g * g / P;
  return (0.38 + 1.2 * std::sqrt(K) + 0.5 * K) * P;
}

double slope(const NessSunCoefficients& c, double phi, double g, double eta) {
  const double f = 1.0001;
  const double s1 = evaluateNessSun(c, phi, g / f, eta).sigmaHat;
  const double s2 = evaluateNessSun(c, phi, g * f, eta).sigmaHat;
  return std::log(s2 / s1) / std::log(f * f);
}
double slopeP(const NessSunCoefficients& c, double phi, double g, double eta) {
  const double f = 1.0001;
  const double p1 = evaluateNessSun(c, phi, g / f, eta).PHat;
  const double p2 = evaluateNessSun(c, phi, g * f, eta).PHat;
  return std::log(p2 / p1) / std::log(f * f);
}

struct Literal {
  double phi, g, eta, P, sigma, mu, K, IV, II;
};

}  // namespace

// Values from a separate Python transcription of eqs. 6, 8, 9 (Table I).
TEST(NessSunLaw, MatchesIndependentLiteralValues) {
  const std::vector<Literal> pts = {
      // hard branch, viscous (St << 1)
      {0.50, 1e-6, 2.15e-3, 5.954105555883312e-09, 7.631482691917462e-09, 1.281717735819567e+00,
       3.611457640140872e-01, 3.610953786124203e-01, 1.295960411777682e-02},
      // hard branch, inertial (St >> 1)
      {0.50, 1e-2, 2.15e-5, 2.829290756337744e-04, 2.335715780699724e-04, 8.255481609543350e-01,
       1.067935486387074e-01, 7.599077596333637e-04, 5.945128001960205e-01},
      // quasistatic
      {0.62, 1e-6, 2.15e-3, 2.684868819662701e-02, 1.021162043705332e-02, 3.803396412617359e-01,
       8.008957399528151e-08, 8.007840026501197e-08, 6.102931063441718e-06},
      // below phiC, soft-controlled (intermediate) at high rate
      {0.55, 1e-1, 5e-5, 2.647607432085882e-02, 2.226701832456765e-02, 8.410241659967268e-01,
       1.134986993760080e-01, 1.888497493777171e-04, 6.145726147132121e-01},
      // above phiC, soft viscous
      {0.60, 1e-1, 10.0, 5.965120538246005e-01, 1.656374068483775e+00, 2.776765461592531e+00,
       1.681441294554165e+00, 1.676412058379028e+00, 1.294763321375389e-01},
      // exactly at phiC: soft branch only
      {0.585, 1e-3, 1e-3, 3.131204883566696e-03, 1.267069043977817e-03, 4.046586189960596e-01,
       4.151756427127166e-04, 3.193658790097820e-04, 1.787081081008307e-02},
  };
  const NessSunCoefficients c;
  for (const Literal& p : pts) {
    const NessSunState s = evaluateNessSun(c, p.phi, p.g, p.eta);
    SCOPED_TRACE(testing::Message() << "phi=" << p.phi << " g=" << p.g << " eta=" << p.eta);
    EXPECT_NEAR(s.PHat / p.P, 1.0, 1e-12);
    EXPECT_NEAR(s.sigmaHat / p.sigma, 1.0, 1e-12);
    EXPECT_NEAR(s.mu / p.mu, 1.0, 1e-12);
    EXPECT_NEAR(s.K / p.K, 1.0, 1e-12);
    EXPECT_NEAR(s.IV / p.IV, 1.0, 1e-12);
    EXPECT_NEAR(s.II / p.II, 1.0, 1e-12);
    EXPECT_NEAR(s.St, p.g / p.eta, 1e-12 * s.St);
  }
}

TEST(NessSunLaw, MatchesTranscriptionOverAGrid) {
  const NessSunCoefficients c;
  for (double phi : {0.45, 0.52, 0.57, 0.584, 0.586, 0.6, 0.65}) {
    for (double g = 1e-7; g < 2.0; g *= 3.7) {
      for (double eta : {1e-5, 2.15e-3, 0.1, 3.0}) {
        const NessSunState s = evaluateNessSun(c, phi, g, eta);
        EXPECT_NEAR(s.PHat / referenceP(phi, g, eta), 1.0, 1e-12);
        EXPECT_NEAR(s.sigmaHat / referenceSigma(phi, g, eta), 1.0, 1e-12);
      }
    }
  }
}

TEST(NessSunLaw, ContributionsAddUpToPressure) {
  const NessSunCoefficients c;
  for (double phi : {0.5, 0.58, 0.59, 0.64}) {
    for (double g : {1e-6, 1e-3, 0.3}) {
      const NessSunState s = evaluateNessSun(c, phi, g, 2.15e-3);
      const PressureTerms& w = s.contributions;
      const double sum = w.hardContact + w.hardFluid + w.quasistatic + w.softContact + w.softFluid;
      EXPECT_NEAR(sum / s.PHat, 1.0, 1e-13);
      EXPECT_GE(s.fluidFraction(), 0.0);
      EXPECT_LE(s.fluidFraction(), 1.0);
    }
  }
}

// Asymptotic slopes d ln sigma / d ln gammaDot of Section III.
TEST(NessSunLaw, ViscousSlopeIsOne) {
  const NessSunCoefficients c;
  // St = 1e-4, gHat << 1, phi < phiC
  EXPECT_NEAR(slope(c, 0.50, 1e-7, 1e-3), 1.0, 0.01);
  EXPECT_EQ(evaluateNessSun(c, 0.50, 1e-7, 1e-3).regime, Regime::Viscous);
}

TEST(NessSunLaw, InertialSlopeIsTwo) {
  const NessSunCoefficients c;
  // St = 1e4, gHat = 1e-5 << 1: Bagnold
  EXPECT_NEAR(slope(c, 0.50, 1e-5, 1e-9), 2.0, 0.01);
  EXPECT_EQ(evaluateNessSun(c, 0.50, 1e-5, 1e-9).regime, Regime::Inertial);
}

TEST(NessSunLaw, QuasistaticSlopeIsZero) {
  const NessSunCoefficients c;
  EXPECT_NEAR(slope(c, 0.62, 1e-9, 2.15e-3), 0.0, 0.01);
  EXPECT_EQ(evaluateNessSun(c, 0.62, 1e-9, 2.15e-3).regime, Regime::Quasistatic);
}

TEST(NessSunLaw, IntermediateSlopeIsOneHalf) {
  const NessSunCoefficients c;
  // small etaHat, gHat towards 1 at phi = phiC: P ~ gHat^0.5 exactly;
  // sigma picks up mu(K), whose sqrt(K) term adds a few hundredths here.
  EXPECT_NEAR(slopeP(c, 0.585, 1e-2, 1e-5), 0.5, 1e-3);
  EXPECT_NEAR(slope(c, 0.585, 1e-4, 1e-5), 0.5, 0.02);
  EXPECT_EQ(evaluateNessSun(c, 0.585, 1e-2, 1e-5).regime, Regime::Intermediate);
  // above phiC once the rate is high enough for PSoft to beat PQS
  EXPECT_EQ(evaluateNessSun(c, 0.60, 0.5, 1e-5).regime, Regime::Intermediate);
}

TEST(NessSunLaw, SoftViscousSlopeIsOne) {
  const NessSunCoefficients c;
  // large etaHat: the soft fluid term dominates; K ~ I_V is constant
  EXPECT_NEAR(slopeP(c, 0.60, 0.5, 30.0), 1.0, 0.01);
  EXPECT_NEAR(slope(c, 0.60, 0.5, 30.0), 1.0, 0.01);
  EXPECT_EQ(evaluateNessSun(c, 0.60, 0.5, 30.0).regime, Regime::SoftViscous);
}

TEST(NessSunLaw, PressureContinuousAcrossPhiC) {
  const NessSunCoefficients c;
  for (double g : {1e-6, 1e-3, 0.1}) {
    const double at = evaluateNessSun(c, c.phiC, g, 2.15e-3).PHat;
    const double below = evaluateNessSun(c, c.phiC - 1e-9, g, 2.15e-3).PHat;
    const double above = evaluateNessSun(c, c.phiC + 1e-9, g, 2.15e-3).PHat;
    EXPECT_NEAR(below / at, 1.0, 1e-4) << g;
    // PQS ~ x^(2/3): 0.25 (1e-9)^(2/3) = 2.5e-7 above
    EXPECT_NEAR(above - at, 0.25 * std::pow(1e-9, 2.0 / 3.0), 1e-12) << g;
  }
}

// eta_s = sigma/(etaF gammaDot) diverges as |phi - phiC|^-2 below phiC in the
// viscous and inertial regimes (Section V).
TEST(NessSunLaw, RelativeViscosityDivergesWithExponentMinusTwo) {
  const NessSunCoefficients c;
  // viscous and gHat -> 0, so that the soft branch (which caps the
  // divergence at finite rate) stays out of the way
  const double g = 1e-15, eta = 1e-3;
  // The pressure diverges exactly as x^-2; eta_s too, up to mu(K), whose
  // K = I_V = x^2/aHf falls to zero as x -> 0 (a 1% drift at these x).
  const double x1 = 1e-3, x2 = 5e-4;
  const double p1 = evaluateNessSun(c, c.phiC - x1, g, eta).PHat;
  const double p2 = evaluateNessSun(c, c.phiC - x2, g, eta).PHat;
  EXPECT_NEAR(std::log(p2 / p1) / std::log(x2 / x1), -2.0, 1e-3);
  const double e1 = evaluateNessSun(c, c.phiC - x1, g, eta).sigmaHat / (eta * g);
  const double e2 = evaluateNessSun(c, c.phiC - x2, g, eta).sigmaHat / (eta * g);
  EXPECT_NEAR(std::log(e2 / e1) / std::log(x2 / x1), -2.0, 0.03);
  // in the viscous limit, eta_s -> mu(K = 1/(aHf x^-2)) aHf x^-2, by hand:
  const double Ph = 0.02 * std::pow(x2, -2.0);  // P/(etaF gammaDot)
  const double K = 1.0 / Ph;
  EXPECT_NEAR(e2 / ((0.38 + 1.2 * std::sqrt(K) + 0.5 * K) * Ph), 1.0, 1e-3);
}

TEST(NessSunLaw, ShearStressIncreasesWithRateEverywhere) {
  for (StressRatioLaw law : {StressRatioLaw::NessSun, StressRatioLaw::Trulsson}) {
    NessSunCoefficients c;
    c.stressRatio.law = law;
    for (double phi = 0.40; phi < 0.70; phi += 0.0123) {
      for (double eta : {1e-6, 2.15e-3, 1.0}) {
        double prev = evaluateNessSun(c, phi, 0.0, eta).sigmaHat;
        for (double g = 1e-10; g < 10.0; g *= 1.3) {
          const NessSunState s = evaluateNessSun(c, phi, g, eta);
          EXPECT_GT(s.sigmaHat, prev) << name(law) << " phi=" << phi << " g=" << g;
          EXPECT_GT(s.dSigmaHat, 0.0);
          prev = s.sigmaHat;
        }
      }
    }
  }
}

TEST(NessSunLaw, DerivativeMatchesCentralDifference) {
  for (StressRatioLaw law : {StressRatioLaw::NessSun, StressRatioLaw::Trulsson}) {
    NessSunCoefficients c;
    c.stressRatio.law = law;
    for (double phi : {0.5, 0.58, 0.6}) {
      for (double g : {1e-7, 1e-4, 1e-2, 0.5}) {
        for (double eta : {1e-5, 2.15e-3, 1.0}) {
          const double h = 1e-5 * g;
          const double fd = (evaluateNessSun(c, phi, g + h, eta).sigmaHat -
                             evaluateNessSun(c, phi, g - h, eta).sigmaHat) /
                            (2 * h);
          const NessSunState s = evaluateNessSun(c, phi, g, eta);
          EXPECT_NEAR(s.dSigmaHat / fd, 1.0, 1e-6) << phi << " " << g << " " << eta;
          const double fdP = (evaluateNessSun(c, phi, g + h, eta).PHat -
                              evaluateNessSun(c, phi, g - h, eta).PHat) /
                             (2 * h);
          EXPECT_NEAR(s.dPHat / fdP, 1.0, 1e-6);
        }
      }
    }
  }
}

TEST(NessSunLaw, ZeroRateGivesYieldStressAboveAndNothingBelow) {
  const NessSunCoefficients c;
  const NessSunState above = evaluateNessSun(c, 0.62, 0.0, 2.15e-3);
  EXPECT_NEAR(above.sigmaHat, 0.38 * 0.25 * std::pow(0.035, 2.0 / 3.0), 1e-15);
  EXPECT_EQ(above.regime, Regime::Quasistatic);
  const NessSunState below = evaluateNessSun(c, 0.5, 0.0, 2.15e-3);
  EXPECT_EQ(below.sigmaHat, 0.0);
  EXPECT_TRUE(std::isfinite(below.dSigmaHat));
  EXPECT_GT(below.dSigmaHat, 0.0);
}

TEST(NessSunLaw, CoefficientsAreOverridable) {
  NessSunCoefficients c;
  c.phiC = 0.6;
  c.alphaQS = 0.5;
  c.betaQS = 1.0;
  c.stressRatio.mu0 = 0.3;
  const NessSunState s = evaluateNessSun(c, 0.65, 0.0, 1e-3);
  EXPECT_NEAR(s.PHat, 0.5 * 0.05, 1e-15);
  EXPECT_NEAR(s.sigmaHat, 0.3 * 0.5 * 0.05, 1e-15);
}

// SI wrapper: scalings of Section III by hand.
TEST(NessSunLaw, SIUnitsFollowTheScalings) {
  SuspensionMaterial m;
  m.d = 2e-4;
  m.rho = 1200.0;
  m.kn = 50.0;
  m.etaF = 0.05;
  const NessSunLaw law(NessSunCoefficients{}, m);
  const double t0 = std::sqrt(1200.0 * 8e-12 / 50.0);
  const double etaHat = 0.05 / std::sqrt(50.0 * 1200.0 * 2e-4);
  EXPECT_NEAR(law.timeScale() / t0, 1.0, 1e-14);
  EXPECT_NEAR(law.etaHat() / etaHat, 1.0, 1e-14);
  const double gammaDot = 3.0;
  const NessSunState s = law.state(0.55, gammaDot);
  EXPECT_NEAR(s.gammaDotHat / (gammaDot * t0), 1.0, 1e-14);
  // St = rho gammaDot d^2 / etaF
  EXPECT_NEAR(s.St / (1200.0 * 3.0 * 4e-8 / 0.05), 1.0, 1e-12);
  EXPECT_NEAR(law.shearStress(0.55, gammaDot) / (referenceSigma(0.55, gammaDot * t0, etaHat) * 50.0 / 2e-4),
              1.0, 1e-12);
  // nu = sigma / (rho gammaDot) = sigmaHat nuScale / gammaDotHat
  EXPECT_NEAR(law.nuScale() / ((50.0 / 2e-4) * t0 / 1200.0), 1.0, 1e-14);
  // I_V = etaF gammaDot / P in SI
  EXPECT_NEAR(s.IV / (0.05 * gammaDot / law.pressure(0.55, gammaDot)), 1.0, 1e-12);
  // I_I = gammaDot d / sqrt(P/rho) in SI
  EXPECT_NEAR(s.II / (gammaDot * 2e-4 / std::sqrt(law.pressure(0.55, gammaDot) / 1200.0)), 1.0, 1e-12);
}

// The lean variant a viscosity update calls gives the full one's values to
// the last bit, with Table I and with coefficients whose four soft and hard
// exponents all differ (so no power is shared) and the Trulsson mu(K).
TEST(NessSunLaw, StressOnlyVariantAgreesBitForBit) {
  NessSunCoefficients table;
  NessSunCoefficients other;
  other.betaHardC = -1.7;
  other.betaHardF = -2.3;
  other.betaSoftC = 0.4;
  other.betaSoftF = 0.1;
  other.betaQS = 0.8;
  other.stressRatio.law = StressRatioLaw::Trulsson;
  for (const NessSunCoefficients& c : {table, other}) {
    for (double phi : {0.3, 0.55, 0.584, 0.585, 0.59, 0.66}) {
      for (double g : {0.0, 1e-9, 1e-5, 1e-2, 0.7}) {
        for (double eta : {0.0, 2.15e-3, 0.4}) {
          const NessSunState full = evaluateNessSun(c, phi, g, eta);
          const NessSunState lean = evaluateNessSunStress(c, phi, g, eta);
          EXPECT_EQ(lean.PHat, full.PHat) << phi << " " << g << " " << eta;
          EXPECT_EQ(lean.sigmaHat, full.sigmaHat) << phi << " " << g << " " << eta;
          EXPECT_EQ(lean.mu, full.mu);
          EXPECT_EQ(lean.K, full.K);
        }
      }
    }
  }
}

// Distinct exponents are each applied to their own term: eqs. 6a and 6c by
// hand with std::pow, below and above phiC.
TEST(NessSunLaw, DistinctExponentsEachApplyToTheirOwnTerm) {
  NessSunCoefficients c;
  c.betaHardC = -1.7;
  c.betaHardF = -2.3;
  c.betaSoftC = 0.4;
  c.betaSoftF = 0.1;
  const double g = 3e-3, eta = 2e-2;
  for (double phi : {0.5, 0.62}) {
    const double x = std::fabs(phi - 0.585);
    const double soft = 0.099 * std::pow(x, 0.4) * std::sqrt(g) + 0.55 * eta * std::pow(x, 0.1) * g;
    const double hard = 0.021 * std::pow(x, -1.7) * g * g + 0.02 * eta * std::pow(x, -2.3) * g;
    const double P = phi > 0.585 ? 0.25 * std::pow(x, 2.0 / 3.0) + soft : hard * soft / (hard + soft);
    EXPECT_NEAR(evaluateNessSunStress(c, phi, g, eta).PHat / P, 1.0, 1e-13) << phi;
  }
}
