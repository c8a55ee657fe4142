// The shapes at rest of a yield-stress material released from a cylinder
// (src/semiAnalytic/Profiles.hpp, SlumpPrediction) checked against what they
// are derived from, not against their own closed forms: the spread layer
// holds the cylinder's volume (integrated here on its own quadrature) and is
// at yield on the plate everywhere (rho g h |h'| = tau_y by finite
// differences); the slump is the height a column keeps when each yielded
// layer spreads until its axial stress is the compressive yield stress,
// integrated here layer by layer, and a value worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "Profiles.hpp"

using namespace suspension;

TEST(SlumpPrediction, SpreadLayerHoldsTheVolumeAndIsAtYieldOnThePlate) {
  const double tauY = 5.5, rho = 1000, g = 9.81, R0 = 0.025, H0 = 0.05;
  const SlumpPrediction p(tauY, rho, g, R0, H0);
  const double R = p.spreadRadius();
  // 2 pi int_0^R r h(r) dr with r = R - u^2 (smooth in u), Simpson on 2000 panels
  const int n = 2000;
  const double uMax = std::sqrt(R);
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double u = uMax * k / n, r = R - u * u, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * 2.0 * M_PI * r * p.spreadHeight(r) * 2.0 * u;
  }
  EXPECT_NEAR(sum * (uMax / n) / 3.0, M_PI * R0 * R0 * H0, 1e-9 * M_PI * R0 * R0 * H0);
  for (double f : {0.1, 0.3, 0.6, 0.9}) {
    const double r = f * R, dr = 1e-7 * R;
    const double slope = (p.spreadHeight(r + dr) - p.spreadHeight(r - dr)) / (2.0 * dr);
    EXPECT_NEAR(rho * g * p.spreadHeight(r) * std::fabs(slope), tauY, 1e-5 * tauY) << "r/R = " << f;
  }
  EXPECT_EQ(p.spreadHeight(1.01 * R), 0.0);
}

TEST(SlumpPrediction, SlumpIsTheHeightOfAColumnWhoseYieldedLayersSpreadToYield) {
  const double tauY = 120, rho = 1000, g = 9.81, R0 = 0.025, H0 = 0.1;
  const SlumpPrediction p(tauY, rho, g, R0, H0);
  for (double c : {2.0, std::sqrt(3.0)}) {
    // the top h0 = c tau_y/(rho g) stays unyielded; a layer dz0 at depth z0
    // below the top carries the weight rho g A0 z0 and spreads to the area
    // where that is c tau_y, so it ends dz0 c tau_y/(rho g z0) thick
    const double h0 = c * tauY / (rho * g);
    const int n = 20000;
    double height = h0;
    for (int k = 0; k < n; ++k) {
      const double z0 = h0 + (H0 - h0) * (k + 0.5) / n;  // midpoint rule
      height += (H0 - h0) / n * h0 / z0;
    }
    EXPECT_NEAR(p.slump(c), 1.0 - height / H0, 1e-8) << "c = " << c;
  }
  // by hand: c t = 0.3: 1 - 0.3 (1 - ln 0.3) = 1 - 0.3 x 2.2039728 = 0.3388082
  const SlumpPrediction q(0.15 * rho * g * H0, rho, g, R0, H0);
  EXPECT_NEAR(q.slump(2.0), 0.3388082, 1e-7);
  // c t >= 1: the column's weight nowhere reaches the yield stress
  const SlumpPrediction stiff(0.55 * rho * g * H0, rho, g, R0, H0);
  EXPECT_EQ(stiff.slump(2.0), 0.0);
  EXPECT_GT(stiff.slump(std::sqrt(3.0)), 0.0);
}

TEST(SlumpPrediction, RefusesANonPositiveInput) {
  EXPECT_THROW(SlumpPrediction(0.0, 1000, 9.81, 0.025, 0.05), std::invalid_argument);
  EXPECT_THROW(SlumpPrediction(5.0, 1000, 9.81, -0.025, 0.05), std::invalid_argument);
}
