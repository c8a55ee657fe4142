// The fit recovers known coefficients from data generated with them.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/Fit.hpp"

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
