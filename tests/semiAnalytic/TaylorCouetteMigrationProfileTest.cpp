// The steady Taylor-Couette migration state (src/semiAnalytic/Profiles.hpp,
// TaylorCouetteMigrationProfile) checked by the law run forwards and by
// finite differences of its own profiles: the radial balance of the
// particle stress, the torque balance, the mean, the inner rotation and the
// rest beyond the band edge. None of these uses the P ~ r^beta the class
// solves with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "Profiles.hpp"
#include "TutorialMaterial.hpp"

using namespace suspension;

namespace {

const double Ri = 0.01, Ro = 0.03;

/// the law with constant ratios lambda2 (and lambda3 0.5)
NessSunLaw withLambda2(const NessSunLaw& law, double lambda2) {
  NessSunCoefficients c = law.coefficients();
  c.normalStress = NormalStressRatios{};
  c.normalStress.lambda2 = lambda2;
  return NessSunLaw(c, law.material());
}

}  // namespace

TEST(TaylorCouetteMigrationProfile, TheParticleStressIsInRadialBalance) {
  const NessSunLaw law = tutorialMaterial();
  for (double lambda2 : {0.8, 0.5, 1.0})
    for (double phiMean : {0.45, 0.55}) {
      const NessSunLaw withRatio = withLambda2(law, lambda2);
      const TaylorCouetteMigrationProfile p(withRatio, phiMean, Ri, Ro, 1.0);
      // Sigma_rr = -lambda2 Pi, Sigma_tt = -Pi with Pi = 3P/(1 + lambda2 +
      // lambda3): d Sigma_rr/dr + (Sigma_rr - Sigma_tt)/r = 0, with P from
      // the law at the profile's own (phi, gammaDot), times the migration's
      // dilute step t^2 (6 - 8t + 3t^2), t = phi/0.25, below phi 0.25 (the
      // inner wall of the mean-0.45 cell is there)
      auto P = [&](double r) {
        const double phi = p.solidFraction(r), t = phi / 0.25;
        return (phi < 0.25 ? t * t * (6 - 8 * t + 3 * t * t) : 1.0) * law.pressure(phi, p.shearRateAt(r));
      };
      const double edge = p.bandEdge();
      for (int k = 1; k < 20; ++k) {
        const double r = Ri + (Ro - Ri) * k / 20.0;
        if (std::fabs(r - edge) < 1.5e-3) continue;  // the kink at the band edge
        // in the band, P is accurate to ~1e-15; at rest PQS ~ x^(2/3) with x =
        // phi - phiC (1e-10 here) gives P only to 1e-15/x: a wider
        // difference and a tolerance to match
        const double x = p.solidFraction(r) - law.coefficients().phiC;
        const bool atRest = r > edge;
        const double dr = atRest ? 1e-4 : 1e-5, tol = atRest ? 1e-5 + 1e-15 / x * r / dr : 1e-5;
        const double dSrr = -lambda2 * (P(r + dr) - P(r - dr)) / (2 * dr);
        const double hoop = (-lambda2 * P(r) + P(r)) / r;
        EXPECT_NEAR((dSrr + hoop) / (P(r) / r), 0.0, tol)
            << "lambda2 " << lambda2 << " phi " << phiMean << " r " << r << (atRest ? " at rest" : "");
      }
    }
}

TEST(TaylorCouetteMigrationProfile, TorqueMeanAndRotation) {
  const NessSunLaw law = tutorialMaterial();
  for (double omega : {1.0, 30.0})
    for (double phiMean : {0.45, 0.55}) {
      const TaylorCouetteMigrationProfile p(law, phiMean, Ri, Ro, omega);
      const double edge = p.bandEdge();
      // sigma_rtheta r^2 uniform in the band, from the law forwards
      const double T = p.innerWallShearStress() * Ri * Ri;
      for (int k = 0; k <= 20; ++k) {
        const double r = Ri + (Ro - Ri) * k / 20.0;
        const double phi = p.solidFraction(r), gd = p.shearRateAt(r);
        if (!(edge < Ro && r > edge)) {
          EXPECT_NEAR(law.shearStress(phi, gd) * r * r / T, 1.0, 1e-7) << "r " << r;
        } else {
          // at rest, held by the yield stress: PQS(phi) = P(r)
          EXPECT_EQ(gd, 0.0) << "r " << r;
          EXPECT_GE(phi, law.coefficients().phiC);
          EXPECT_LE(T / (r * r), law.yieldStress(phi) * (1 + 1e-9)) << "r " << r;
        }
      }
      // the mean over the annulus' area, by a trapezoidal rule of its own
      const int n = 20000;
      double sum = 0.0, area = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double r = Ri + (Ro - Ri) * k / n, w = (k == 0 || k == n ? 0.5 : 1.0) * r;
        sum += w * p.solidFraction(r), area += w;
      }
      EXPECT_NEAR(sum / area, phiMean, 2e-6) << "omega " << omega << " phi " << phiMean;
      // the inner wall turns at omega, the outer is at rest, and
      // d omega/dr = -gammaDot/r
      EXPECT_NEAR(p.omega(Ri) / omega, 1.0, 1e-9);
      EXPECT_EQ(p.omega(Ro), 0.0);
      for (double r : {0.012, 0.016}) {
        if (r >= edge) continue;
        const double dr = 1e-7;
        const double slope = (p.omega(r + dr) - p.omega(r - dr)) / (2 * dr);
        EXPECT_NEAR(-slope * r / p.shearRateAt(r), 1.0, 1e-5) << "r " << r;
      }
    }
}

TEST(TaylorCouetteMigrationProfile, ParticlesLeaveTheInnerCylinder) {
  // migration runs down the shear-rate gradient: phi rises outwards
  const NessSunLaw law = tutorialMaterial();
  const TaylorCouetteMigrationProfile p(law, 0.5, Ri, Ro, 1.0);
  EXPECT_LT(p.solidFraction(Ri), 0.5);
  EXPECT_GT(p.solidFraction(Ro), 0.5);
  for (int k = 0; k < 20; ++k) {
    const double r = Ri + (Ro - Ri) * k / 20.0;
    EXPECT_LE(p.solidFraction(r), p.solidFraction(r + (Ro - Ri) / 20.0) + 1e-12) << "r " << r;
  }
}

// Ratios that vary with phi: S = -Sigma_rr = A_gg P with A_gg = 3 lambda2/(1
// + lambda2 + lambda3) and Sigma_thetatheta = -S/lambda2 (the ratios at the
// profile's own phi, from the calibration's lines written out here) satisfy
// dS/dr + (S - S/lambda2)/r = 0 in the band, by central differences of the
// law's P at the profile's state; the mean is the one asked for.
TEST(TaylorCouetteMigrationProfile, WithRatiosVaryingInPhiTheStressIsInRadialBalance) {
  const NessSunLaw law = calibratedRatiosMaterial();
  const double phiC = 0.585;
  auto ratios = [&](double phi, double& l2, double& l3) {
    const double x = std::min(std::max(phi, 0.47), 0.65) - phiC;
    l2 = x < 0 ? 1.05 + 2.34 * x : 1.05 + 1.14 * x;
    l3 = x < 0 ? 0.906 + 3.77 * x : 0.906 - 0.067 * x;
  };
  const TaylorCouetteMigrationProfile p(law, 0.5, Ri, Ro, 1.0);
  auto S = [&](double r) {
    const double phi = p.solidFraction(r), t = phi / 0.25;
    double l2, l3;
    ratios(phi, l2, l3);
    const double P = (phi < 0.25 ? t * t * (6 - 8 * t + 3 * t * t) : 1.0) * law.pressure(phi, p.shearRateAt(r));
    return 3 * l2 / (1 + l2 + l3) * P;
  };
  ASSERT_GE(p.bandEdge(), Ro);  // sheared across the gap at this rotation
  for (int k = 1; k < 20; ++k) {
    const double r = Ri + (Ro - Ri) * k / 20.0, dr = 1e-5;
    double l2, l3;
    ratios(p.solidFraction(r), l2, l3);
    const double balance = (S(r + dr) - S(r - dr)) / (2 * dr) + (S(r) - S(r) / l2) / r;
    EXPECT_NEAR(balance / (S(r) / r), 0.0, 1e-5) << "r " << r << " phi " << p.solidFraction(r);
  }
  const int n = 4000;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = Ri + (Ro - Ri) * k / n;
    sum += (k == 0 || k == n ? 0.5 : 1.0) * r * p.solidFraction(r);
  }
  EXPECT_NEAR(2 * sum * (Ro - Ri) / n / (Ro * Ro - Ri * Ri), 0.5, 1e-5);
  // the rotation of the inner cylinder
  EXPECT_NEAR(p.omega(Ri), 1.0, 1e-9);
}
