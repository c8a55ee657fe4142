// The second harmonic of Fig. 4's distributions and the readings that fill them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/Microstructure.hpp"
#include "physics/ForceField.hpp"

using namespace demShear;

// a + b cos 2(theta - theta0) sampled on the bins is recovered exactly, for
// an axis on either side of 90 deg and a negative mean
TEST(Microstructure, SecondHarmonicOfABinnedCosine) {
  for (const double axis : {135.0, 40.0, 90.0}) {
    for (const double a : {2.0, -0.5}) {
      double w[kAngleBins];
      for (int k = 0; k < kAngleBins; ++k) {
        const double t = (k + 0.5) * M_PI / kAngleBins;
        w[k] = a + 0.7 * std::cos(2.0 * (t - axis * M_PI / 180.0));
      }
      const Harmonic h = harmonicOf(std::vector<Fourier2>(20, secondHarmonic(w, kAngleBins)));
      EXPECT_NEAR(h.mean.mean, a, 1e-12);
      EXPECT_NEAR(h.amplitude, 0.7, 1e-12);
      EXPECT_NEAR(h.relative, 0.7 / std::fabs(a), 1e-12);
      EXPECT_NEAR(h.axisDeg, axis, 1e-9);
    }
  }
}

// Over noisy samples the reported errors of the axis and of the relative
// amplitude are the scatter of independent estimates
TEST(Microstructure, HarmonicErrorsAreTheScatterOfIndependentRuns) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.4);
  std::vector<double> axis, axisErr, rel, relErr;
  for (int run = 0; run < 400; ++run) {
    std::vector<Fourier2> series;
    for (int s = 0; s < 200; ++s) {
      double w[kAngleBins];
      for (int k = 0; k < kAngleBins; ++k) {
        const double t = (k + 0.5) * M_PI / kAngleBins;
        w[k] = 1.0 + 0.3 * std::cos(2.0 * (t - 2.3)) + noise(rng);
      }
      series.push_back(secondHarmonic(w, kAngleBins));
    }
    const Harmonic h = harmonicOf(series);
    axis.push_back(h.axisDeg);
    axisErr.push_back(h.axisErrorDeg);
    rel.push_back(h.relative);
    relErr.push_back(h.relativeError);
  }
  auto scatterOverMeanError = [](const std::vector<double>& x, const std::vector<double>& e) {
    double m = 0, v = 0, me = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      m += x[k];
      me += e[k];
    }
    m /= double(x.size());
    me /= double(x.size());
    for (double y : x) v += (y - m) * (y - m);
    return std::sqrt(v / double(x.size() - 1)) / me;
  };
  // block errors from 10 blocks scatter themselves by ~1/sqrt(2 * 9): 25% slack
  EXPECT_NEAR(scatterOverMeanError(axis, axisErr), 1.0, 0.25);
  EXPECT_NEAR(scatterOverMeanError(rel, relErr), 1.0, 0.25);
}

// The three readings of a force: a purely tangential force on a pair along
// the compressive axis counts there by pair, along the extensional axis by
// its own direction, and not at all as a normal force; a separating pair's
// pull is negative in the signed reading
TEST(Microstructure, ReadingsOfAPairForce) {
  RadialBins bins = {};
  const Vec3 n = Vec3(-1.0, 1.0, 0.0).normalized();  // 135 deg
  const Vec3 tangential = Vec3(1.0, 1.0, 0.0).normalized() * 2.0;  // along 45 deg
  addRadial(bins, n, tangential);
  const int compressive = angleBin(n.x(), n.y()), extensional = angleBin(1.0, 1.0);
  EXPECT_NEAR(bins[kByPair][compressive], 2.0, 1e-14);
  EXPECT_NEAR(bins[kByForce][extensional], 2.0, 1e-14);
  EXPECT_NEAR(bins[kByForce][compressive], 0.0, 1e-14);
  EXPECT_NEAR(bins[kSignedNormal][compressive], 0.0, 1e-14);
  RadialBins pull = {};
  addRadial(pull, n, -0.5 * n);
  EXPECT_NEAR(pull[kSignedNormal][compressive], -0.5, 1e-14);
  EXPECT_NEAR(pull[kByPair][compressive], 0.5, 1e-14);
}
