// Classic laws: values by hand, the Einstein limit 1 + 2.5 phi, divergence.
#include <gtest/gtest.h>

#include <cmath>

#include "ClassicLaws.hpp"

using namespace suspension;

TEST(ClassicLaws, KriegerDoughertyByHand) {
  const KriegerDoughertyParams p;  // phiMax 0.64, [eta] 2.5
  // phi = 0.32: (1 - 0.5)^(-1.6) = 2^1.6
  EXPECT_NEAR(krieger(p, 0.32), std::pow(2.0, 1.6), 1e-13);
  EXPECT_TRUE(std::isinf(krieger(p, 0.64)));
}

TEST(ClassicLaws, MaronPierceByHand) {
  const MaronPierceParams p;
  EXPECT_NEAR(maronPierce(p, 0.48), 16.0, 1e-12);  // (1 - 0.75)^-2
  EXPECT_TRUE(std::isinf(maronPierce(p, 0.7)));
}

TEST(ClassicLaws, EilersByHand) {
  const EilersParams p;
  // phi = 0.32: (1 + 1.25*0.32/0.5)^2 = 1.8^2
  EXPECT_NEAR(eilers(p, 0.32), 3.24, 1e-13);
}

TEST(ClassicLaws, MorrisBoulayByHand) {
  const MorrisBoulayParams p;  // phiMax 0.68, Ks 0.1
  // phi = 0.34: 1 + 2.5*0.34/0.5 + 0.1*0.25/0.25 = 1 + 1.7 + 0.1
  EXPECT_NEAR(morrisBoulay(p, 0.34), 2.8, 1e-13);
}

TEST(ClassicLaws, BoyerByHand) {
  const BoyerGuazzelliPouliquenParams p;
  // phi = 0.39: J^(1/2) = 0.585/0.39 - 1 = 0.5, J = 0.25
  const double J = 0.25;
  const double mu = 0.32 + 0.38 / (1.0 + 0.005 / J) + J + 2.5 * 0.585 * 0.5;
  EXPECT_NEAR(boyerGuazzelliPouliquen(p, 0.39), mu / J, 1e-12);
  // eta_r diverges as (phiMax - phi)^-2 with prefactor mu1 phiMax^2
  const double x = 1e-4;
  EXPECT_NEAR(boyerGuazzelliPouliquen(p, 0.585 - x) * x * x / (0.32 * 0.585 * 0.585), 1.0, 1e-2);
}

TEST(ClassicLaws, AllReduceToEinsteinWhenDilute) {
  const double phi = 1e-5;
  EXPECT_NEAR((krieger({}, phi) - 1.0) / phi, 2.5, 1e-3);
  EXPECT_NEAR((eilers({}, phi) - 1.0) / phi, 2.5, 1e-3);
  EXPECT_NEAR((morrisBoulay({}, phi) - 1.0) / phi, 2.5, 1e-3);
  EXPECT_NEAR((boyerGuazzelliPouliquen({}, phi) - 1.0) / phi, 2.5, 1e-2);
  // Maron-Pierce gives 2/phiMax instead of 2.5 (3.125 for 0.64)
  EXPECT_NEAR((maronPierce({}, phi) - 1.0) / phi, 2.0 / 0.64, 1e-3);
}
