// The pipe profile (src/semiAnalytic/Profiles.hpp, PipeProfile) checked
// independently of its own integrals: the law run forwards gives the momentum
// balance tau = rho G r / 2 at every sheared radius; the flow rate equals
// 2 pi int r U dr done here by Simpson's rule on the velocity (the class uses
// the by-parts form pi int r^2 gd dr); deep in the viscous regime it is
// Hagen-Poiseuille's pi R^4 (dp/dx) / (8 eta); above phiC the plug moves as
// one, and its edge is where the stress is the yield stress.
#include <gtest/gtest.h>

#include <cmath>

#include "Profiles.hpp"
#include "TutorialMaterial.hpp"

using namespace suspension;

namespace {

double simpsonFlowRate(const PipeProfile& p, double R, int n) {
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = R * k / n, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * 2.0 * M_PI * r * p.velocity(r);
  }
  return sum * (R / n) / 3.0;
}

}  // namespace

TEST(PipeProfile, MomentumBalanceAndFlowRateByAnIndependentQuadrature) {
  const NessSunLaw law = tutorialMaterial();
  const double R = 5e-3, rho = 1000;
  for (double phi : {0.5, 0.58, 0.6})
    for (double G : {0.05, 3.0, 60.0}) {
      const PipeProfile p(law, phi, G, R);
      EXPECT_NEAR(p.pressureGradient(), rho * G, 1e-12 * rho * G);
      EXPECT_NEAR(p.wallShearStress(), 0.5 * rho * G * R, 1e-12 * rho * G * R);
      for (int k = 1; k <= 20; ++k) {
        const double r = R * k / 20.0;
        if (r <= p.plugRadius()) continue;
        EXPECT_NEAR(law.shearStress(phi, p.shearRateAt(r)) / (0.5 * rho * G * r), 1.0, 1e-9)
            << "phi " << phi << " G " << G << " r " << r;
      }
      EXPECT_NEAR(p.velocity(R), 0.0, 1e-15);
      if (p.plugRadius() >= R) continue;  // at rest
      EXPECT_NEAR(simpsonFlowRate(p, R, 400) / p.flowRate(), 1.0, 1e-6) << phi << " " << G;
    }
}

TEST(PipeProfile, ViscousLimitIsHagenPoiseuille) {
  const NessSunLaw law = tutorialMaterial();
  const double R = 5e-3, phi = 0.5, G = 1e-6;
  const PipeProfile p(law, phi, G, R);
  // the law's viscosity at the wall rate; Newtonian to within sqrt(gHat)
  const double gd = p.shearRateAt(R), eta = law.shearStress(phi, gd) / gd;
  const double hp = M_PI * std::pow(R, 4) * p.pressureGradient() / (8.0 * eta);
  EXPECT_NEAR(p.flowRate() / hp, 1.0, 2e-3);
  EXPECT_GT(p.flowRate() / hp, 1.0);  // shear-thinning or not, never slower than the wall's eta
  EXPECT_EQ(p.plugRadius(), 0.0);
}

TEST(PipeProfile, AbovePhiCThePlugMovesAsOneAndEndsAtTheYieldStress) {
  const NessSunLaw law = tutorialMaterial();
  const double R = 5e-3, phi = 0.6, rho = 1000;
  const double tauY = law.yieldStress(phi);
  const double G = 4.0 * tauY / (rho * R);  // the plug over half the radius
  const PipeProfile p(law, phi, G, R);
  EXPECT_NEAR(p.plugRadius() / (0.5 * R), 1.0, 1e-12);
  EXPECT_NEAR(0.5 * rho * G * p.plugRadius(), tauY, 1e-9 * tauY);
  EXPECT_DOUBLE_EQ(p.velocity(0.0), p.velocity(0.3 * R));
  EXPECT_GT(p.velocity(0.0), p.velocity(0.75 * R));
  // below the yield stress at the wall: no flow
  const PipeProfile still(law, phi, 0.9 * 2.0 * tauY / (rho * R), R);
  EXPECT_EQ(still.flowRate(), 0.0);
}
