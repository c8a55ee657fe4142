// The fit recovers known coefficients from data generated with them.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "NessSunSchema.hpp"
#include "calibration/Fit.hpp"

using namespace demShear;

namespace {
std::vector<FlowPoint> synthetic(const suspension::NessSunCoefficients& truth) {
  std::vector<FlowPoint> d;
  for (double phi : {0.48, 0.52, 0.56, 0.60, 0.63})
    for (double g : {1e-5, 1e-4, 1e-3, 1e-2})
      for (double eta : {1e-3, 1e-2}) {
        const auto s = suspension::evaluateNessSun(truth, phi, g, eta);
        d.push_back({phi, g, eta, s.sigmaHat, 0.0, s.PHat, 0.0, s.fluidFraction(),
                     s.mu * s.contributions.contact(), s.mu * s.contributions.fluid()});
      }
  return d;
}
}  // namespace

TEST(Fit, RecoversKnownCoefficientsFromExactData) {
  suspension::NessSunCoefficients truth;
  truth.alphaHardC = 0.03;
  truth.alphaHardF = 0.015;
  truth.alphaQS = 0.3;
  truth.phiC = 0.58;
  const auto data = synthetic(truth);
  suspension::NessSunCoefficients start;  // Table I, phiC 0.585
  const FitResult r = fitLaw(data, start, {"alphaHardC", "alphaHardF", "alphaQS", "phiC"});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.coeffs.alphaHardC / 0.03, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaHardF / 0.015, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaQS / 0.3, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.phiC, 0.58, 1e-6);
  EXPECT_LT(r.rms, 1e-6);
  // held coefficients stay where they were
  EXPECT_EQ(r.coeffs.alphaSoftC, start.alphaSoftC);
}

TEST(Fit, SplitResidualsRecoverTheFluidAndContactPrefactors) {
  suspension::NessSunCoefficients truth;
  truth.alphaHardF = 0.035;
  truth.alphaSoftF = 0.4;
  truth.alphaHardC = 0.015;
  const auto data = synthetic(truth);
  const FitResult r = fitLaw(data, suspension::NessSunCoefficients{},
                             {"alphaHardC", "alphaHardF", "alphaSoftF"}, 200, Residuals::Split);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.coeffs.alphaHardF / 0.035, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaSoftF / 0.4, 1.0, 1e-5);
  EXPECT_NEAR(r.coeffs.alphaHardC / 0.015, 1.0, 1e-5);
}

TEST(Fit, UnknownCoefficientIsNamed) {
  suspension::NessSunCoefficients c;
  EXPECT_THROW(coefficientRef(c, "alphaHard"), std::runtime_error);
}

// A fitted coefficient stays in its range: phiC is fitted through a logit,
// so data whose best phiC would lie outside (0, 1) cannot drag it there, and
// the start must lie inside
TEST(Fit, FittedCoefficientsStayInTheirRange) {
  suspension::NessSunCoefficients truth;
  truth.phiC = 0.58;
  const auto data = synthetic(truth);
  suspension::NessSunCoefficients start;
  start.phiC = 0.95;  // far off, inside (0, 1)
  const FitResult r = fitLaw(data, start, {"phiC"});
  EXPECT_GT(r.coeffs.phiC, 0.0);
  EXPECT_LT(r.coeffs.phiC, 1.0);
  EXPECT_NEAR(r.coeffs.phiC, 0.58, 1e-6);
  start.phiC = 1.0;
  EXPECT_THROW(fitLaw(data, start, {"phiC"}), std::runtime_error);
}

TEST(Fit, ACoefficientNamedTwiceIsRefused) {
  const auto data = synthetic(suspension::NessSunCoefficients{});
  try {
    fitLaw(data, suspension::NessSunCoefficients{}, {"phiC", "phiC"});
    FAIL() << "--fit phiC,phiC was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--fit names phiC twice"), std::string::npos) << e.what();
  }
}

// every coefficient of the schema can be fitted, the Trulsson ones included
TEST(Fit, EveryCoefficientOfTheLawIsFittable) {
  suspension::NessSunCoefficients c;
  for (const char* k : {"muT1", "muT2", "KT0", "phiC", "alphaK"}) EXPECT_NO_THROW(coefficientRef(c, k)) << k;
  // the law's 18 (Table I's 10, phiC, mu(K)'s 7); the ratios are fitted apart
  EXPECT_EQ(fittableCoefficients().size(), 18u);
  std::size_t law = 0;
  for (const suspension::CoefficientSpec& s : suspension::nessSunSchema())
    law += s.part == suspension::CoefficientPart::Law;
  EXPECT_EQ(fittableCoefficients().size(), law);
}
