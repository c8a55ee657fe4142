// Stress, fabric, streaming, restarts and thread-count invariance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "Simulation.hpp"
#include "analysis/BlockAverage.hpp"
#include "analysis/Correlation.hpp"
#include "state/Initialise.hpp"
#include "analysis/Stress.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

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
  NeighbourList list;
  list.cutoff = 1.5;
  list.build(p, box);
  ForceField ff;
  ff.lubrication.etaF = 0.1;  // no relative motion: no lubrication force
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

namespace {

RunConfig small(const std::string& out) {
  RunConfig c;
  c.particles = 300;
  c.phi = 0.55;
  c.gammaDotHat = 0.02;
  c.etaHat = 2.15e-3;
  c.strain = 0.1;
  c.transientStrain = 0.0;
  c.sampleStrain = 0.01;
  c.checkpointStrain = 0.05;
  c.output = (std::filesystem::temp_directory_path() / out).string();
  return c;
}

}  // namespace

TEST(Simulation, DiluteNonInteractingSystemStreamsAffinely) {
  RunConfig c = small("demShearDilute");
  c.phi = 0.01;
  c.particles = 40;
  Simulation sim(c);
  sim.initialise();
  // far apart: no forces, so every peculiar velocity stays zero while the
  // particles cross the sheared boundaries (strain 2)
  const long steps = std::lround(2.0 / (c.gammaDotHat * sim.timeStep()));
  for (long k = 0; k < steps; ++k) sim.step();
  const Particles& p = sim.particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, std::fabs(p.vx[i] - sim.box().streaming(p.y[i])));
    worst = std::max(worst, std::fabs(p.vy[i]) + std::fabs(p.vz[i]));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(sim.box().strain, double(steps) * sim.timeStep() * c.gammaDotHat, 1e-12);
}

TEST(Simulation, RestartEqualsTheUninterruptedRun) {
  const RunConfig a = small("demShearRestartA");
  Simulation full(a);
  full.initialise();
  full.run(false);

  // the same settings, killed right after the first checkpoint ...
  const RunConfig b = small("demShearRestartB");
  Simulation killed(b);
  killed.initialise();
  const long atCheckpoint = long(std::llround(b.checkpointStrain / (b.gammaDotHat * killed.timeStep())));
  killed.run(false, atCheckpoint);
  ASSERT_TRUE(std::filesystem::exists(b.output + "/checkpoint.bin"));
  // ... and continued
  Simulation resumed(b);
  resumed.restart(b.output + "/checkpoint.bin");
  EXPECT_EQ(resumed.steps(), atCheckpoint);
  resumed.run(false);

  ASSERT_EQ(full.samples().size(), resumed.samples().size());
  for (std::size_t k = 0; k < full.samples().size(); ++k) {
    EXPECT_EQ(full.samples()[k].stress.total(), resumed.samples()[k].stress.total()) << k;
  }
  EXPECT_EQ(full.particles().x, resumed.particles().x);
  EXPECT_EQ(full.particles().vx, resumed.particles().vx);
  EXPECT_FALSE(std::filesystem::exists(b.output + "/checkpoint.bin"));  // finished: removed
  EXPECT_TRUE(std::filesystem::exists(b.output + "/summary.json"));
}

TEST(Simulation, RestartFromAnotherConfigurationIsRefused) {
  RunConfig b = small("demShearRestartC");
  Simulation killed(b);
  killed.initialise();
  killed.run(false, 1 + long(std::llround(b.checkpointStrain / (b.gammaDotHat * killed.timeStep()))));
  RunConfig other = b;
  other.phi = 0.5;
  Simulation s(other);
  EXPECT_THROW(s.restart(b.output + "/checkpoint.bin"), ConfigError);
}

#ifdef _OPENMP
// Per-thread buffers reduced in thread order: the thread count changes only
// the order of floating-point sums. Over a short run the states agree to
// near round-off (a dense suspension is chaotic: longer runs drift apart).
TEST(Simulation, ThreadCountChangesOnlyRoundOff) {
  auto runWith = [](int threads) {
    RunConfig c = small("demShearThreads");
    c.threads = threads;
    c.checkpointStrain = 0.0;
    Simulation s(c);
    s.initialise();
    for (int k = 0; k < 100; ++k) s.step();
    return s.particles();
  };
  const Particles one = runWith(1), two = runWith(2);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    worst = std::max(worst, std::fabs(one.x[i] - two.x[i]));
    worst = std::max(worst, std::fabs(one.vx[i] - two.vx[i]));
  }
  EXPECT_LT(worst, 1e-12);
  omp_set_num_threads(omp_get_num_procs());
}
#endif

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
  p.resize(50);
  LeesEdwardsBox box;
  box.L = Vec3(10, 10, 10);
  std::mt19937_64 g(3);
  std::vector<double> v(150);
  for (std::size_t i = 0; i < 50; ++i) {
    p.x[i] = 10 * uniform01(g);
    p.y[i] = 10 * uniform01(g);
    p.z[i] = 10 * uniform01(g);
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
  p.resize(n);
  LeesEdwardsBox box;
  box.L = Vec3(13, 12, 14);
  box.strain = 0.37;
  std::mt19937_64 g(5);
  std::vector<double> v(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = box.L.x() * uniform01(g);
    p.y[i] = box.L.y() * uniform01(g);
    p.z[i] = box.L.z() * uniform01(g);
    for (int k = 0; k < 3; ++k) v[3 * i + k] = uniform01(g) - 0.5;
  }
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

TEST(RadialDistribution, AnglesFoldIntoHalfACircle) {
  EXPECT_EQ(angleBin(1.0, 0.0), 0);
  EXPECT_EQ(angleBin(0.0, 1.0), kAngleBins / 2);
  // n and -n are the same pair direction: 225 deg folds onto 45 deg
  EXPECT_EQ(angleBin(-1.0, -1.0), angleBin(1.0, 1.0));
  EXPECT_EQ(angleBin(1.0, 1.0), kAngleBins / 4);
  // the compressive axis of u = gammaDot y x is at 135 deg
  EXPECT_EQ(angleBin(-1.0, 1.0), 3 * kAngleBins / 4);
}
