// The bulk stress (eqs. 3a-3c) of hand-built configurations, the block
// average of a synthetic series, and the radial (xy-plane) bins of Fig. 4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/BlockAverage.hpp"
#include "analysis/Stress.hpp"
#include "physics/ForceField.hpp"
#include "state/NeighbourList.hpp"

using namespace demShear;

TEST(Stress, HandBuiltContactConfiguration) {
  // two spheres overlapping by 0.02 along a known direction, at rest
  Particles p;
  p.resize(2);
  p.setRadius(0, 0.5);
  p.setRadius(1, 0.5);
  LeesEdwardsBox box;
  box.L = Vec3(20, 20, 20);
  const Vec3 n = Vec3(1, 2, 2) / 3.0;
  const double r = 0.98;
  p.x[1] = 10; p.y[1] = 10; p.z[1] = 10;
  p.x[0] = 10 + r * n.x(); p.y[0] = 10 + r * n.y(); p.z[0] = 10 + r * n.z();
  ForceField ff;
  ff.lubrication.etaF = 0.1;  // no relative motion: no lubrication force
  NeighbourList list;
  list.cutoff = 1.5;
  list.gapFactor = ff.gapFactor();
  list.build(p, box);
  const PairSums s = ff.compute(p, box, list, 0.0);
  const StressSample st = stressSample(s, p, box);
  // sigma = -(1/V) r_ij F_ij with F_ij = kn * 0.02 * n
  const Mat3 expected = -(r * n) * (0.02 * n).transpose() / 8000.0;
  EXPECT_NEAR((st.contact - expected).norm(), 0.0, 1e-18);
  EXPECT_NEAR(StressSample::pressure(st.contact), r * 0.02 / (3 * 8000.0), 1e-18);
  EXPECT_NEAR(st.fluid.norm(), 0.0, 1e-18);
  // fabric of one contact: n n - I/3
  EXPECT_NEAR((fabric(s.contactFabric, s.contacts) - (n * n.transpose() - Mat3::Identity() / 3)).norm(),
              0.0, 1e-15);
  EXPECT_EQ(s.contacts, 1);
  EXPECT_EQ(s.lubricated, 0);
}

TEST(Stress, KineticStressRemovesTheStreamingVelocity) {
  Particles p;
  p.resize(2);
  p.setRadius(0, 0.5);
  p.setRadius(1, 0.7);
  LeesEdwardsBox box;
  box.L = Vec3(10, 10, 10);
  box.gammaDot = 0.2;
  p.y[0] = 2.0;
  p.y[1] = 9.0;
  // streaming plus known fluctuations
  p.vx[0] = box.streaming(2.0) + 0.01;
  p.vy[0] = -0.02;
  p.vx[1] = box.streaming(9.0);
  p.vz[1] = 0.03;
  const Mat3 k = kineticStress(p, box);
  EXPECT_NEAR(k(0, 0), -p.mass[0] * 1e-4 / 1000.0, 1e-18);
  EXPECT_NEAR(k(0, 1), -p.mass[0] * 0.01 * -0.02 / 1000.0, 1e-18);
  EXPECT_NEAR(k(2, 2), -p.mass[1] * 9e-4 / 1000.0, 1e-18);
}

TEST(BlockAverage, SyntheticSeries) {
  // independent samples: the block error matches sigma/sqrt(n)
  std::mt19937_64 g(7);
  std::normal_distribution<double> d(3.0, 0.5);
  std::vector<double> x(100000);
  for (double& v : x) v = d(g);
  const MeanError m = blockAverage(x, 20);
  EXPECT_NEAR(m.mean, 3.0, 5 * 0.5 / std::sqrt(1e5));
  EXPECT_NEAR(m.error / (0.5 / std::sqrt(1e5)), 1.0, 0.5);
  EXPECT_TRUE(std::isnan(blockAverage({1.0, 2.0}, 10).error));
}

TEST(RadialDistribution, AnglesFoldIntoHalfACircle) {
  EXPECT_EQ(angleBin(1.0, 0.0), 0);
  EXPECT_EQ(angleBin(0.0, 1.0), kAngleBins / 2);
  // n and -n are the same pair direction: 225 deg folds onto 45 deg
  EXPECT_EQ(angleBin(-1.0, -1.0), angleBin(1.0, 1.0));
  EXPECT_EQ(angleBin(1.0, 1.0), kAngleBins / 4);
  // the compressive axis of u = gammaDot y x is at 135 deg
  EXPECT_EQ(angleBin(-1.0, 1.0), 3 * kAngleBins / 4);
}

// The normal stress ratios of stress tensors given by hand: Morris &
// Boulay's diag(1, 0.8, 0.5) times a compressive -P' that fluctuates (the
// ratio stays exact, with no error), an isotropic stress (both 1), and the
// sign convention (tension positive: a compressive stress has positive
// ratios; N1 = sigma_xx - sigma_yy = -P'(1 - lambda2) < 0 here)
TEST(NormalStressRatio, TensorsGivenByHand) {
  std::vector<Mat3> mb, iso;
  for (int i = 0; i < 100; ++i) {
    const double p = 2.0 + std::sin(0.37 * i);  // fluctuating, always compressive
    Mat3 m = Mat3::Zero();
    m(0, 0) = -p, m(1, 1) = -0.8 * p, m(2, 2) = -0.5 * p, m(0, 1) = m(1, 0) = 0.3 * p;
    mb.push_back(m);
    iso.push_back(-p * Mat3::Identity());
  }
  EXPECT_NEAR(normalStressRatio(mb, 1).mean, 0.8, 1e-14);
  EXPECT_NEAR(normalStressRatio(mb, 2).mean, 0.5, 1e-14);
  EXPECT_NEAR(normalStressRatio(mb, 1).error, 0.0, 1e-14);
  EXPECT_NEAR(normalStressRatio(iso, 1).mean, 1.0, 1e-14);
  EXPECT_NEAR(normalStressRatio(iso, 2).mean, 1.0, 1e-14);
  EXPECT_LT(mb[0](0, 0) - mb[0](1, 1), 0.0);  // N1 < 0 for lambda2 < 1
  // uncorrelated noise on sigma_yy: the ratio of the means, with an error
  std::vector<Mat3> noisy = mb;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i](1, 1) += (i % 2 ? 0.1 : -0.1);
  const MeanError r = normalStressRatio(noisy, 1);
  double xx = 0, yy = 0;
  for (const Mat3& m : noisy) xx += m(0, 0), yy += m(1, 1);
  EXPECT_NEAR(r.mean, yy / xx, 1e-14);
  EXPECT_GT(r.error, 0.0);
}
