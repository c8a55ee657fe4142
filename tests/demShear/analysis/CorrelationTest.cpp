// The velocity correlation of eq. 5 and its exponential fit (Fig. 6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../TestSystems.hpp"
#include "analysis/Correlation.hpp"

using namespace demShear;

TEST(Correlation, ExponentialFitRecoversTheLength) {
  std::vector<double> r, c;
  for (int b = 0; b < 30; ++b) {
    r.push_back(0.125 + 0.25 * b);
    c.push_back(3.0 * std::exp(-r.back() / 1.7));
  }
  EXPECT_NEAR(correlationLength(r, c), 1.7, 1e-12);
  // noise past the decay: the fit stops at the first non-positive bin
  c[20] = -1e-3;
  EXPECT_NEAR(correlationLength(r, c), 1.7, 1e-12);
  // no decay: no length
  std::vector<double> flat(30, 1.0);
  EXPECT_TRUE(std::isnan(correlationLength(r, flat)));
}

TEST(Correlation, UniformMotionIsFullyCorrelated) {
  // every particle with the same velocity: c(r) = |v|^2 in every bin
  Particles p;
  LeesEdwardsBox box;
  box.L = Vec3(10, 10, 10);
  std::mt19937_64 g(3);
  test::scatter(p, 50, box, g);
  std::vector<double> v(150);
  for (std::size_t i = 0; i < 50; ++i) {
    v[3 * i] = 0.3;
    v[3 * i + 1] = -0.4;
  }
  const Correlation corr = velocityCorrelation(p, box, v, 0.5);
  long pairs = 0;
  for (std::size_t b = 0; b < corr.r.size(); ++b) {
    if (corr.n[b] > 0) {
      EXPECT_NEAR(corr.c[b], 0.25, 1e-15);
    }
    pairs += corr.n[b];
  }
  EXPECT_GT(pairs, 100);
}

TEST(Correlation, CellSearchFindsEveryPairOfTheShearedBox) {
  // random velocities in a sheared box with a non-trivial offset, against
  // the sum over all N(N-1)/2 pairs; rCap below half the box so that the
  // cells are smaller than the box
  Particles p;
  const std::size_t n = 400;
  LeesEdwardsBox box;
  box.L = Vec3(13, 12, 14);
  box.strain = 0.37;
  std::mt19937_64 g(5);
  test::scatter(p, n, box, g);
  std::vector<double> v(3 * n);
  for (double& vk : v) vk = uniform01(g) - 0.5;
  const double dr = 0.25, rCap = 3.0;
  const Correlation corr = velocityCorrelation(p, box, v, dr, rCap);
  std::vector<double> c(corr.r.size(), 0.0);
  std::vector<long> count(corr.r.size(), 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec3 rij;
      double dvx;
      box.minimumImage(p.position(i), p.position(j), rij, dvx);
      const std::size_t b = std::size_t(rij.norm() / dr);
      if (b >= c.size()) continue;
      c[b] += v[3 * i] * v[3 * j] + v[3 * i + 1] * v[3 * j + 1] + v[3 * i + 2] * v[3 * j + 2];
      ++count[b];
    }
  ASSERT_EQ(corr.r.size(), std::size_t(rCap / dr));
  for (std::size_t b = 0; b < c.size(); ++b) {
    EXPECT_EQ(corr.n[b], count[b]) << "bin " << b;
    if (count[b] > 0) {
      EXPECT_NEAR(corr.c[b], c[b] / double(count[b]), 1e-12) << "bin " << b;
    }
  }
}

// The fit's error: over many noisy realisations of ln C = ln k - r/xi + noise,
// the scatter of the fitted xi is what each fit reports as its error.
TEST(Correlation, FitErrorIsTheScatterOverRealisations) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> xi, err;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> r, c;
    for (int b = 0; b < 24; ++b) {
      r.push_back(1.125 + 0.25 * b);
      c.push_back(2.0 * std::exp(-r.back() / 1.3 + noise(rng)));
    }
    const Decay d = correlationFit(r, c);
    xi.push_back(d.xi);
    err.push_back(d.error);
  }
  double m = 0, e = 0, v = 0;
  for (std::size_t k = 0; k < xi.size(); ++k) {
    m += xi[k];
    e += err[k];
  }
  m /= double(xi.size());
  e /= double(xi.size());
  for (double x : xi) v += (x - m) * (x - m);
  const double scatter = std::sqrt(v / double(xi.size() - 1));
  EXPECT_NEAR(m, 1.3, 0.01);
  EXPECT_NEAR(e / scatter, 1.0, 0.1) << "reported " << e << ", scatter " << scatter;
}

// Contacts counted by hand: a chain of three overlapping spheres (two pairs,
// one of them across the periodic x boundary), a fourth apart; and the
// correlation without the particles left out drops exactly their pairs
TEST(Correlation, ContactCountsAndRattlersLeftOut) {
  Particles p;
  LeesEdwardsBox box;
  box.L = Vec3(10, 10, 10);
  const double xs[] = {0.2, 9.3, 1.15, 5.0};  // 0-1 overlap across x = 0 (0.9 apart), 0-2 (0.95), 3 alone
  p.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    p.x[i] = xs[i];
    p.y[i] = p.z[i] = 5.0;
    p.setRadius(i, 0.5);
  }
  const std::vector<int> z = contactCounts(p, box);
  EXPECT_EQ(z, (std::vector<int>{2, 1, 1, 0}));
  std::vector<double> v(12, 0.0);
  for (std::size_t i = 0; i < 4; ++i) v[3 * i] = 1.0 + double(i);
  std::vector<char> keep = {1, 0, 1, 1};
  const Correlation all = velocityCorrelation(p, box, v, 0.25, 10.0);
  const Correlation kept = velocityCorrelation(p, box, v, 0.25, 10.0, &keep);
  long nAll = 0, nKept = 0;
  for (std::size_t b = 0; b < all.n.size(); ++b) {
    nAll += all.n[b];
    nKept += kept.n[b];
  }
  EXPECT_EQ(nAll, 6);   // 4 particles, every pair within half the box
  EXPECT_EQ(nKept, 3);  // pairs of 0, 2, 3
  // the pair 0-2 (0.95 apart, bin 3) keeps its product 1 x 3
  EXPECT_EQ(kept.n[3], 1);
  EXPECT_DOUBLE_EQ(kept.c[3], 3.0);
}
