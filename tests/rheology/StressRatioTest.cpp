#include <gtest/gtest.h>

#include <cmath>

#include "StressRatio.hpp"

using namespace suspension;

TEST(StressRatio, NessSunEquation9ByHand) {
  const StressRatioParams p;
  // K = 0.25: 0.38 + 1.2*0.5 + 0.5*0.25 = 1.105
  EXPECT_NEAR(stressRatio(p, 0.25).mu, 1.105, 1e-15);
  // dmu/dK = 0.6/0.5 + 0.5 = 1.7
  EXPECT_NEAR(stressRatio(p, 0.25).dmu_dK, 1.7, 1e-15);
  EXPECT_DOUBLE_EQ(stressRatio(p, 0.0).mu, 0.38);
  // diverges with K (Boyer et al.'s I_V -> infinity behaviour)
  EXPECT_GT(stressRatio(p, 1e6).mu, 1e5);
}

TEST(StressRatio, TrulssonSaturates) {
  StressRatioParams p;
  p.law = StressRatioLaw::Trulsson;
  p.muT1 = 0.3;
  p.muT2 = 0.9;
  p.KT0 = 0.1;
  // K = 0.01: s = 0.1, mu = 0.3 + 0.6 * 0.1/0.2 = 0.6
  EXPECT_NEAR(stressRatio(p, 0.01).mu, 0.6, 1e-15);
  EXPECT_NEAR(stressRatio(p, 1e12).mu, 0.9, 1e-6);
  EXPECT_DOUBLE_EQ(stressRatio(p, 0.0).mu, 0.3);
  const double h = 1e-7;
  const double fd = (stressRatio(p, 0.01 + h).mu - stressRatio(p, 0.01 - h).mu) / (2 * h);
  EXPECT_NEAR(stressRatio(p, 0.01).dmu_dK / fd, 1.0, 1e-6);
}

TEST(StressRatio, ParsesNames) {
  StressRatioLaw l = StressRatioLaw::NessSun;
  EXPECT_TRUE(parseStressRatioLaw("Trulsson", l));
  EXPECT_EQ(l, StressRatioLaw::Trulsson);
  EXPECT_TRUE(parseStressRatioLaw("NessSun", l));
  EXPECT_EQ(l, StressRatioLaw::NessSun);
  EXPECT_FALSE(parseStressRatioLaw("muI", l));
}
