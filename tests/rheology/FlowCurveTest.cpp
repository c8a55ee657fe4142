#include <gtest/gtest.h>

#include <cmath>

#include "FlowCurve.hpp"

using namespace suspension;

namespace {
NessSunLaw makeLaw() {
  SuspensionMaterial m;
  m.d = 1e-4;
  m.rho = 1000.0;
  m.kn = 100.0;
  m.etaF = 0.01;
  return NessSunLaw(NessSunCoefficients{}, m);
}
}  // namespace

TEST(FlowCurve, InvertsTheLawInEveryRegime) {
  const NessSunLaw law = makeLaw();
  for (double phi : {0.45, 0.55, 0.58, 0.6, 0.64}) {
    for (double gd = 1e-4; gd < 1e5; gd *= 7.0) {
      const double sigma = law.shearStress(phi, gd);
      const double back = shearRateForStress(law, phi, sigma);
      EXPECT_NEAR(back / gd, 1.0, 1e-10) << "phi=" << phi << " gammaDot=" << gd;
    }
  }
}

TEST(FlowCurve, BelowYieldStressIsAPlug) {
  const NessSunLaw law = makeLaw();
  const double tauY = law.yieldStress(0.6);
  EXPECT_GT(tauY, 0.0);
  EXPECT_EQ(shearRateForStress(law, 0.6, 0.99 * tauY), 0.0);
  EXPECT_GT(shearRateForStress(law, 0.6, 1.01 * tauY), 0.0);
  EXPECT_EQ(law.yieldStress(0.5), 0.0);
}

TEST(FlowCurve, ViscousLimitIsNewtonian) {
  // Far in the viscous regime sigma = etaF eta_s gammaDot with a constant
  // eta_s, so the inverse is linear in sigma.
  const NessSunLaw law = makeLaw();
  const double g1 = shearRateForStress(law, 0.5, 1e-6);
  const double g2 = shearRateForStress(law, 0.5, 2e-6);
  EXPECT_NEAR(g2 / g1, 2.0, 1e-4);
}

TEST(FlowCurve, RejectsNegativeStress) {
  const NessSunLaw law = makeLaw();
  EXPECT_THROW(shearRateForStress(law, 0.5, -1.0), std::invalid_argument);
}

TEST(FlowCurve, TheRootDoesNotDependOnTheGuess) {
  // A guess near the root (a flow's rate) or decades away on either side,
  // below and above phiC, just above the yield stress included
  const NessSunLaw law = makeLaw();
  for (double phi : {0.5, 0.6}) {
    for (double gd : {1e-3, 10.0}) {
      const double sigma = law.shearStress(phi, gd);
      for (double guess : {gd, 1.1 * gd, 1e-20, 1e20, 1e-9 * gd, 1e9 * gd}) {
        EXPECT_NEAR(shearRateForStress(law, phi, sigma, 1e-13, guess) / gd, 1.0, 1e-10)
            << "phi=" << phi << " gammaDot=" << gd << " guess=" << guess;
      }
    }
  }
  const double tauY = law.yieldStress(0.6);
  const double near = shearRateForStress(law, 0.6, 1.0001 * tauY);
  EXPECT_GT(near, 0.0);
  EXPECT_NEAR(shearRateForStress(law, 0.6, 1.0001 * tauY, 1e-13, 1e3) / near, 1.0, 1e-9);
}
