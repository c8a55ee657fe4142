// The steady migration state of the pipe (src/semiAnalytic/Profiles.hpp,
// PipeMigrationProfile) checked by the law run forwards and by quadratures
// of its own: the radial balance of the particle stress, d ln S/d ln r =
// -(lambda2 - lambda3)/lambda2 with S = 3 lambda2 P/(1 + lambda2 + lambda3)
// (ratios written out here), the momentum balance tau = rho G r/2, the
// plug at rest with an isotropic P = S(r_p), the means and the flow rate.
// None of these uses the power law or the RK4 table the class solves with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "Profiles.hpp"
#include "TutorialMaterial.hpp"

using namespace suspension;

namespace {

const double R = 5e-3, phiC = 0.585;

// the ratios of the two materials, by hand: constant 0.8/0.5, or the
// calibration's lines (TutorialMaterial.hpp)
void ratios(bool calibrated, double phi, double& l2, double& l3) {
  if (!calibrated) {
    l2 = 0.8, l3 = 0.5;
    return;
  }
  const double x = std::min(std::max(phi, 0.47), 0.65) - phiC;
  l2 = x < 0 ? 1.05 + 2.34 * x : 1.05 + 1.14 * x;
  l3 = x < 0 ? 0.906 + 3.77 * x : 0.906 - 0.067 * x;
}

double dilute(double phi) {
  const double t = phi / 0.25;
  return phi < 0.25 ? t * t * (6 - 8 * t + 3 * t * t) : 1.0;
}

}  // namespace

TEST(PipeMigrationProfile, RadialAndMomentumBalanceAndTheRestingPlug) {
  for (bool calibrated : {false, true})
    for (double phiMean : {0.45, 0.55}) {
      const NessSunLaw law = calibrated ? calibratedRatiosMaterial(1.0) : tutorialMaterial(1.0);
      const double G = 1.0, rho = law.material().rho;
      const PipeMigrationProfile p(law, phiMean, G, R);
      const double rp = p.plugRadius();
      ASSERT_GT(rp, 0.0);
      ASSERT_LT(rp, 0.5 * R);
      auto S = [&](double r) {
        const double phi = p.solidFraction(r);
        double l2, l3;
        ratios(calibrated, phi, l2, l3);
        return 3 * l2 / (1 + l2 + l3) * dilute(phi) * law.pressure(phi, p.shearRateAt(r));
      };
      for (int k = 1; k < 20; ++k) {
        const double r = rp + (R - rp) * k / 20.0, dr = 1e-6 * R;
        if (r - dr <= rp) continue;
        const double phi = p.solidFraction(r), gd = p.shearRateAt(r);
        double l2, l3;
        ratios(calibrated, phi, l2, l3);
        const double slope = (std::log(S(r + dr)) - std::log(S(r - dr))) / (std::log(r + dr) - std::log(r - dr));
        EXPECT_NEAR(slope, -(l2 - l3) / l2, 2e-5) << "r " << r << (calibrated ? " calibrated" : "");
        EXPECT_NEAR(law.shearStress(phi, gd) / (0.5 * rho * G * r), 1.0, 1e-7) << "r " << r;
      }
      // the plug edge: tau = mu(0) P0; inside, at rest with P_QS(phi) = S(r_p)
      EXPECT_NEAR(0.5 * rho * G * rp / (0.38 * p.edgePressure()), 1.0, 1e-12);
      double l2, l3;
      ratios(calibrated, phiC, l2, l3);
      const double Sp = 3 * l2 / (1 + l2 + l3) * p.edgePressure();
      for (double r : {0.0, 0.3 * rp, 0.9 * rp}) {
        EXPECT_EQ(p.shearRateAt(r), 0.0);
        const double phi = p.solidFraction(r);
        EXPECT_GE(phi, phiC);
        EXPECT_NEAR(law.pressure(phi, 0.0) / Sp, 1.0, 1e-9 + 1e-15 / (phi - phiC)) << "plug r " << r;
      }
      EXPECT_NEAR(p.velocity(0.0), p.velocity(0.5 * rp), 1e-15);
      EXPECT_EQ(p.velocity(R), 0.0);
    }
}

TEST(PipeMigrationProfile, MeansAndFlowRateByQuadraturesOfTheirOwn) {
  const NessSunLaw law = tutorialMaterial(1.0);
  const double G = 1.0;
  for (auto mean : {PipeMigrationProfile::Mean::Area, PipeMigrationProfile::Mean::Delivered}) {
    const PipeMigrationProfile p(law, 0.5, G, R, mean);
    // trapezoids on a fine grid (the profile has a kink at the plug edge)
    const int n = 4000;
    double area = 0, q = 0, qphi = 0;
    for (int k = 0; k <= n; ++k) {
      const double r = R * k / n, w = (k == 0 || k == n ? 0.5 : 1.0) * R / n;
      const double u = p.velocity(r), phi = p.solidFraction(r);
      area += w * r * phi, q += w * r * u, qphi += w * r * u * phi;
    }
    EXPECT_NEAR(2 * area / (R * R), p.areaMeanSolidFraction(), 2e-6);
    EXPECT_NEAR(2 * M_PI * q / p.flowRate(), 1.0, 2e-6);
    EXPECT_NEAR(qphi / q, p.deliveredSolidFraction(), 2e-6);
    const double asked = mean == PipeMigrationProfile::Mean::Area ? p.areaMeanSolidFraction() : p.deliveredSolidFraction();
    EXPECT_NEAR(asked, 0.5, 1e-9);
  }
  // the densest material, the plug, moves fastest: the pipe delivers more
  // solid than it holds (the Faehraeus effect of blood in capillaries)
  const PipeMigrationProfile d(law, 0.5, G, R, PipeMigrationProfile::Mean::Delivered);
  EXPECT_LT(d.areaMeanSolidFraction(), 0.5);
  EXPECT_LT(d.solidFraction(R), 0.5);
}
