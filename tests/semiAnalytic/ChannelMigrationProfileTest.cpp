// The steady migration profile of the channel (src/semiAnalytic/
// Profiles.hpp, ChannelMigrationProfile) checked by the law run forwards:
// at every point the state it returns must give the uniform particle
// pressure and the momentum balance's shear stress, the plug must be at
// rest with PQS = P0, the mean must be the one asked for, and U' = -gammaDot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "Profiles.hpp"
#include "TutorialMaterial.hpp"

using namespace suspension;

TEST(ChannelMigrationProfile, EveryPointHasTheUniformPressureAndTheMomentumBalance) {
  const double h = 5e-3;
  for (double kn : {1.0, 100.0})
    for (double G : {0.007, 2.0})
      for (double phiMean : {0.45, 0.55}) {
        const NessSunLaw law = tutorialMaterial(kn);
        const ChannelMigrationProfile p(law, phiMean, G, h);
        const double P0 = p.pressure(), sy = p.plugHalfWidth();
        ASSERT_GT(sy, 0.0);
        ASSERT_LT(sy, h);
        for (int k = 0; k <= 40; ++k) {
          const double s = h * k / 40.0, y = h - s;
          const double phi = p.solidFraction(y), gd = p.shearRateAt(s);
          if (s < sy) {
            EXPECT_EQ(gd, 0.0) << "plug at s " << s;
            EXPECT_GE(phi, law.coefficients().phiC);
            // PQS ~ x^(2/3) with x = phi - phiC down to 1e-11 here: phi in
            // double precision (1e-16) gives P to (2/3) 1e-16/x at best
            const double x = phi - law.coefficients().phiC;
            EXPECT_NEAR(law.pressure(phi, 0.0) / P0, 1.0, 1e-9 + 1e-15 / x) << "s " << s;
          } else {
            EXPECT_NEAR(law.pressure(phi, gd) / P0, 1.0, 1e-9) << "s " << s;
            EXPECT_NEAR(law.shearStress(phi, gd) / (law.material().rho * G * s), 1.0, 1e-7) << "s " << s;
          }
        }
        // the plug edge: the yield stress mu(0) P0 equals rho G s there
        EXPECT_NEAR(0.38 * P0 / (law.material().rho * G * sy), 1.0, 1e-12);
        // the mean, by a trapezoidal rule of its own (fine: the profile has
        // a kink at the plug edge)
        const int n = 20000;
        double sum = 0.0;
        for (int k = 0; k <= n; ++k) sum += (k == 0 || k == n ? 0.5 : 1.0) * p.solidFraction(h * k / n);
        EXPECT_NEAR(sum / n, phiMean, 2e-6) << "kn " << kn << " G " << G;
      }
}

TEST(ChannelMigrationProfile, VelocityFallsAtTheShearRate) {
  const NessSunLaw law = tutorialMaterial(1.0);
  const double h = 5e-3, G = 0.007;
  const ChannelMigrationProfile p(law, 0.5, G, h);
  EXPECT_EQ(p.velocity(0.0), 0.0);
  EXPECT_NEAR(p.velocity(2 * h), 0.0, 1e-15);
  for (double s : {0.3 * h, 0.6 * h, 0.9 * h}) {
    ASSERT_GT(s, p.plugHalfWidth());
    const double dy = 1e-7, y = h - s;
    const double slope = (p.velocity(y + dy) - p.velocity(y - dy)) / (2 * dy);
    EXPECT_NEAR(slope / p.shearRateAt(s), 1.0, 1e-5) << "s " << s;
  }
  // flat across the plug
  EXPECT_NEAR(p.velocity(h - 0.5 * p.plugHalfWidth()) / p.velocity(h), 1.0, 1e-14);
}

// A dilute channel (mean 0.2): the walls go below phiDilute, where the
// migration's P is the law's times the smooth step t^2 (6 - 8t + 3t^2), t =
// phi/phiDilute, written out here. Every sheared point must carry that P =
// P0, with phi > 0; with phiDilute 0 (the law's P, not zero at phi = 0) the
// same channel has a band at phi = 0 next to the walls, where the law's P
// already exceeds P0.
TEST(ChannelMigrationProfile, BelowPhiDiluteThePressureGoesToZeroWithPhi) {
  const NessSunLaw law = tutorialMaterial(1.0);
  const double h = 5e-3, G = 0.007, pd = 0.25;
  const ChannelMigrationProfile p(law, 0.2, G, h, pd);
  const double P0 = p.pressure();
  auto step = [pd](double phi) {
    const double t = phi / pd;
    return phi < pd ? t * t * (6 - 8 * t + 3 * t * t) : 1.0;
  };
  int below = 0;
  for (int k = 0; k <= 40; ++k) {
    const double s = h * k / 40.0;
    if (s < p.plugHalfWidth()) continue;
    const double phi = p.solidFraction(h - s), gd = p.shearRateAt(s);
    EXPECT_GT(phi, 0.0) << "s " << s;
    below += phi < pd;
    EXPECT_NEAR(step(phi) * law.pressure(phi, gd) / P0, 1.0, 1e-8) << "s " << s << " phi " << phi;
  }
  EXPECT_GT(below, 5);
  const ChannelMigrationProfile q(law, 0.2, G, h, 0.0);
  EXPECT_EQ(q.solidFraction(0.0), 0.0);
}

// Ratios that vary with phi: the steady state has a uniform gradient-direction
// particle stress -Sigma_yy = 3 lambda2 P/(1 + lambda2 + lambda3), with the
// ratios at each point's phi written out here from the calibration's lines,
// not P; P itself then varies across the gap.
TEST(ChannelMigrationProfile, WithRatiosVaryingInPhiSigmaYYIsUniform) {
  const NessSunLaw law = calibratedRatiosMaterial(1.0);
  const double h = 5e-3, G = 0.007, phiC = 0.585;
  const ChannelMigrationProfile p(law, 0.5, G, h);
  auto share = [&](double phi) {
    const double x = std::min(std::max(phi, 0.47), 0.65) - phiC;
    const double l2 = x < 0 ? 1.05 + 2.34 * x : 1.05 + 1.14 * x, l3 = x < 0 ? 0.906 + 3.77 * x : 0.906 - 0.067 * x;
    return 3 * l2 / (1 + l2 + l3);
  };
  const double Sigma = share(phiC) * p.pressure();
  double Pmin = 1e300, Pmax = 0;
  for (int k = 0; k <= 40; ++k) {
    const double s = h * k / 40.0;
    if (s <= p.plugHalfWidth()) continue;
    const double phi = p.solidFraction(h - s), gd = p.shearRateAt(s), P = law.pressure(phi, gd);
    EXPECT_NEAR(share(phi) * P / Sigma, 1.0, 1e-9) << "s " << s << " phi " << phi;
    EXPECT_NEAR(law.shearStress(phi, gd) / (law.material().rho * G * s), 1.0, 1e-7) << "s " << s;
    Pmin = std::min(Pmin, P), Pmax = std::max(Pmax, P);
  }
  EXPECT_GT(Pmax / Pmin - 1.0, 1e-3);  // not uniform
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) sum += (k == 0 || k == n ? 0.5 : 1.0) * p.solidFraction(h * k / n);
  EXPECT_NEAR(sum / n, 0.5, 2e-6);
}

// The flow rate and the means by trapezoids of the profile's own U and phi:
// the delivered (flow-weighted) phi of a developing channel's inflow; the
// plug, densest and fastest, makes it larger than what the channel holds
TEST(ChannelMigrationProfile, DeliveredMeanAndFlowRateByQuadraturesOfTheirOwn) {
  const NessSunLaw law = tutorialMaterial(1.0);
  const double h = 5e-3, G = 0.007;
  const ChannelMigrationProfile p(law, 0.45, G, h, kDefaultPhiDilute, ChannelMigrationProfile::Mean::Delivered);
  const int n = 4000;
  double q = 0, qphi = 0, area = 0;
  for (int k = 0; k <= n; ++k) {
    const double y = 2 * h * k / n, w = (k == 0 || k == n ? 0.5 : 1.0) * 2 * h / n;
    const double u = p.velocity(y), phi = p.solidFraction(y);
    q += w * u, qphi += w * u * phi, area += w * phi;
  }
  EXPECT_NEAR(q / p.flowRate(), 1.0, 2e-6);
  EXPECT_NEAR(qphi / q, 0.45, 2e-6);
  EXPECT_NEAR(p.deliveredSolidFraction(), 0.45, 1e-9);
  EXPECT_NEAR(area / (2 * h), p.areaMeanSolidFraction(), 2e-6);
  EXPECT_LT(p.areaMeanSolidFraction(), 0.45);
}
