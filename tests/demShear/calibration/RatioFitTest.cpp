// The normal stress ratio fit recovers known lines, takes only the
// rate-independent points, weights by the errors, and says what it cannot fit.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "calibration/Fit.hpp"
#include "calibration/RatioFit.hpp"

using namespace demShear;

namespace {

FlowPoint point(double phi, double gammaDotHat, double l2, double l3, double err = 0.01) {
  FlowPoint p{phi, gammaDotHat, 0.001, 1.0, 0.0, 1.0, 0.0, 0.5, 0.5, 0.5};
  p.lambda2 = l2, p.lambda2Err = err, p.lambda3 = l3, p.lambda3Err = err;
  return p;
}

// lines through phiC = 0.58 worked by hand: lambda2 = 1 + 2 x (x < 0),
// 1 + 1 x (x > 0); lambda3 = 0.9 + 4 x, 0.9 + 0.5 x
std::vector<FlowPoint> lines() {
  std::vector<FlowPoint> d;
  for (double phi : {0.46, 0.50, 0.54, 0.58, 0.62, 0.66}) {
    const double x = phi - 0.58;
    const double l2 = x < 0 ? 1.0 + 2.0 * x : 1.0 + x, l3 = x < 0 ? 0.9 + 4.0 * x : 0.9 + 0.5 * x;
    d.push_back(point(phi, 1e-4, l2, l3));
    // an inertial point at the same phi (St 100): far off the lines, ignored
    d.push_back(point(phi, 0.1, 0.3, 0.2));
  }
  return d;
}

}  // namespace

TEST(RatioFit, LinearRecoversBothSlopesFromTheRateIndependentPoints) {
  const RatioFitResult f = fitNormalStressRatios(lines(), {}, 0.58, RatioForm::Linear);
  EXPECT_EQ(f.used.size(), 6u);
  EXPECT_NEAR(f.ratios.lambda2, 1.0, 1e-12);
  EXPECT_NEAR(f.ratios.lambda3, 0.9, 1e-12);
  EXPECT_NEAR(f.ratios.lambda2SlopeBelow, 2.0, 1e-10);
  EXPECT_NEAR(f.ratios.lambda3SlopeBelow, 4.0, 1e-10);
  EXPECT_NEAR(f.ratios.lambda2SlopeAbove, 1.0, 1e-10);
  EXPECT_NEAR(f.ratios.lambda3SlopeAbove, 0.5, 1e-10);
  EXPECT_EQ(f.ratios.lambdaPhiMin, 0.46);
  EXPECT_EQ(f.ratios.lambdaPhiMax, 0.66);
  EXPECT_LT(f.rms2, 1e-12);
  EXPECT_LT(f.rms3, 1e-12);
  EXPECT_EQ(f.errors.size(), 6u);
}

TEST(RatioFit, ConstantIsTheMeanWeightedByTheErrors) {
  // 0.8 +- 0.1 and 1.0 +- 0.2: (0.8/0.01 + 1.0/0.04)/(1/0.01 + 1/0.04) = 0.84
  const std::vector<FlowPoint> d = {point(0.50, 1e-4, 0.8, 0.5, 0.1), point(0.55, 1e-4, 1.0, 0.5, 0.2),
                                    point(0.55, 0.5, 9.0, 9.0, 0.1)};  // St 500: ignored
  const RatioFitResult f = fitNormalStressRatios(d, {}, 0.585, RatioForm::Constant);
  EXPECT_NEAR(f.ratios.lambda2, 0.84, 1e-12);
  EXPECT_NEAR(f.ratios.lambda3, 0.5, 1e-12);
  EXPECT_TRUE(f.ratios.constant());
  EXPECT_EQ(f.ratios.lambdaPhiMin, 0.0);
  EXPECT_EQ(f.ratios.lambdaPhiMax, 1.0);
}

TEST(RatioFit, HeldKeepsTheStartAndReportsTheResiduals) {
  suspension::NormalStressRatios start;
  start.lambda2 = 0.9;
  const RatioFitResult f = fitNormalStressRatios(lines(), start, 0.58, RatioForm::Held);
  EXPECT_EQ(f.ratios.lambda2, 0.9);
  EXPECT_TRUE(f.errors.empty());
  // at phi 0.46 the DEM's lambda2 is 1 - 0.24 = 0.76: 0.9 - 0.76
  EXPECT_NEAR(f.residual2.front(), 0.14, 1e-12);
}

TEST(RatioFit, WithoutPointsAbovePhiCTheSlopeAboveIsZero) {
  std::vector<FlowPoint> d;
  for (const FlowPoint& p : lines())
    if (p.phi < 0.58) d.push_back(p);
  const RatioFitResult f = fitNormalStressRatios(d, {}, 0.58, RatioForm::Linear);
  EXPECT_NEAR(f.ratios.lambda2SlopeBelow, 2.0, 1e-10);
  EXPECT_EQ(f.ratios.lambda2SlopeAbove, 0.0);
  EXPECT_EQ(f.ratios.lambdaPhiMax, 1.0);
  EXPECT_EQ(f.errors.count("lambda2SlopeAbove"), 0u);
}

TEST(RatioFit, RefusesWhatTheTableCannotConstrain) {
  // one phi below phiC: no slope
  const std::vector<FlowPoint> one = {point(0.50, 1e-4, 0.8, 0.5), point(0.50, 3e-4, 0.81, 0.5),
                                      point(0.60, 1e-4, 1.0, 0.9), point(0.62, 1e-4, 1.0, 0.9)};
  try {
    fitNormalStressRatios(one, {}, 0.58, RatioForm::Linear);
    FAIL() << "a slope from one phi";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("two or more phi below it"), std::string::npos) << e.what();
  }
  // only inertial points
  const std::vector<FlowPoint> fast = {point(0.50, 0.1, 0.8, 0.5), point(0.55, 0.1, 0.8, 0.5)};
  EXPECT_THROW(fitNormalStressRatios(fast, {}, 0.58, RatioForm::Constant), std::runtime_error);
  // a table without the columns
  std::vector<FlowPoint> none = lines();
  for (FlowPoint& p : none) p.lambda2 = NAN;
  EXPECT_TRUE(rateIndependentPoints(none, kRatioStMax).empty());
}

TEST(RatioFit, TheLawsFitRefusesARatioCoefficient) {
  try {
    fitLaw(lines(), {}, {"lambda2"});
    FAIL() << "lambda2 in --fit";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("normal stress ratio coefficient"), std::string::npos) << e.what();
  }
}
