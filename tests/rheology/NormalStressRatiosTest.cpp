// lambda2(phi), lambda3(phi) against values worked out by hand from the form
// in NormalStressRatios.hpp, and the schema's checks of their coefficients.
#include <gtest/gtest.h>

#include "NessSunSchema.hpp"
#include "NormalStressRatios.hpp"

namespace {

suspension::NormalStressRatios example() {
  suspension::NormalStressRatios r;
  r.lambda2 = 1.0, r.lambda3 = 0.9;
  r.lambda2SlopeBelow = 2.0, r.lambda3SlopeBelow = 4.0;
  r.lambda2SlopeAbove = 1.0, r.lambda3SlopeAbove = 0.5;
  r.lambdaPhiMin = 0.45, r.lambdaPhiMax = 0.65;
  return r;
}

}  // namespace

TEST(NormalStressRatios, DefaultsAreMorrisBoulaysConstants) {
  const suspension::NormalStressRatios r;
  EXPECT_TRUE(r.constant());
  for (double phi : {0.0, 0.3, 0.585, 0.7}) {
    const suspension::RatiosAt a = suspension::normalStressRatios(r, 0.585, phi);
    EXPECT_EQ(a.lambda2, 0.8);
    EXPECT_EQ(a.lambda3, 0.5);
    EXPECT_EQ(a.dLambda2, 0.0);
    EXPECT_EQ(a.dLambda3, 0.0);
  }
}

TEST(NormalStressRatios, LinesOnEachSideOfPhiCHeldOutsideTheirRange) {
  const suspension::NormalStressRatios r = example();
  const double phiC = 0.58;
  EXPECT_FALSE(r.constant());
  // below phiC: x = 0.50 - 0.58 = -0.08: 1 - 2(0.08), 0.9 - 4(0.08)
  suspension::RatiosAt a = suspension::normalStressRatios(r, phiC, 0.50);
  EXPECT_NEAR(a.lambda2, 0.84, 1e-14);
  EXPECT_NEAR(a.lambda3, 0.58, 1e-14);
  EXPECT_EQ(a.dLambda2, 2.0);
  EXPECT_EQ(a.dLambda3, 4.0);
  // below lambdaPhiMin: held at x = 0.45 - 0.58 = -0.13
  a = suspension::normalStressRatios(r, phiC, 0.40);
  EXPECT_NEAR(a.lambda2, 0.74, 1e-14);
  EXPECT_NEAR(a.lambda3, 0.38, 1e-14);
  EXPECT_EQ(a.dLambda2, 0.0);
  EXPECT_EQ(a.dLambda3, 0.0);
  // above phiC: x = 0.04: 1 + 0.04, 0.9 + 0.5(0.04)
  a = suspension::normalStressRatios(r, phiC, 0.62);
  EXPECT_NEAR(a.lambda2, 1.04, 1e-14);
  EXPECT_NEAR(a.lambda3, 0.92, 1e-14);
  EXPECT_EQ(a.dLambda2, 1.0);
  EXPECT_EQ(a.dLambda3, 0.5);
  // above lambdaPhiMax: held at x = 0.07
  a = suspension::normalStressRatios(r, phiC, 0.70);
  EXPECT_NEAR(a.lambda2, 1.07, 1e-14);
  EXPECT_NEAR(a.lambda3, 0.935, 1e-14);
  EXPECT_EQ(a.dLambda2, 0.0);
  // continuous at phiC
  EXPECT_NEAR(suspension::normalStressRatios(r, phiC, phiC - 1e-12).lambda2,
              suspension::normalStressRatios(r, phiC, phiC + 1e-12).lambda2, 1e-11);
}

TEST(NormalStressRatios, SchemaRefusesRatiosThatLeaveTheirRange) {
  suspension::NessSunCoefficients c;
  c.phiC = 0.58;
  c.normalStress = example();
  EXPECT_EQ(suspension::coefficientRelations(c), "");
  // lambda3 at lambdaPhiMin: 0.9 - 4 (0.58 - 0.30) = -0.22
  c.normalStress.lambdaPhiMin = 0.30;
  const std::string why = suspension::coefficientRelations(c);
  EXPECT_NE(why.find("lambda3 is -0.22"), std::string::npos) << why;
  EXPECT_NE(why.find("at phi = 0.3"), std::string::npos) << why;
  c.normalStress = example();
  c.normalStress.lambdaPhiMax = 0.40;  // below lambdaPhiMin
  EXPECT_NE(suspension::coefficientRelations(c).find("is not below lambdaPhiMax"), std::string::npos);
  // the ranges of the keys themselves
  EXPECT_FALSE(suspension::coefficientSpec("lambda2")->allows(0.0));
  EXPECT_TRUE(suspension::coefficientSpec("lambda2")->allows(1.16));
  EXPECT_FALSE(suspension::coefficientSpec("lambda3")->allows(2.5));
  EXPECT_EQ(suspension::coefficientSpec("lambda2")->part, suspension::CoefficientPart::NormalStress);
  EXPECT_EQ(suspension::coefficientSpec("phiC")->part, suspension::CoefficientPart::Law);
}
